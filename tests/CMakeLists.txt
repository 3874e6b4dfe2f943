find_package(doctest REQUIRED)

# One doctest executable per stage, each registered with CTest.
function(kinsynth_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE doctest::doctest)
  target_compile_definitions(${name} PRIVATE
    KINSYNTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KINSYNTH_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/examples/robots")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  kinsynth_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

add_subdirectory(model)
add_subdirectory(kinematics)
add_subdirectory(cli)
add_subdirectory(symbolic)
add_subdirectory(analysis)
add_subdirectory(synthesis)
add_subdirectory(codegen)
add_subdirectory(runtime)
add_subdirectory(package)
add_subdirectory(generated)
add_subdirectory(estimation)
add_subdirectory(io)
add_subdirectory(report)
