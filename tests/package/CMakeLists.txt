# The CMake package: kinsynth_add_model() inside this build tree, and an
# outside project consuming an installed kinsynth through find_package().
kinsynth_add_model(package_planar2r_model
  MODEL ${PROJECT_SOURCE_DIR}/examples/robots/planar2r.kin MEASURE position NAME planar2r)
kinsynth_add_model(package_planar2r_bjl_model
  MODEL ${PROJECT_SOURCE_DIR}/examples/robots/planar2r.kin MEASURE pose STRATEGY BJL NAME planar2r_bjl)
kinsynth_add_model(package_planar2r_as_written_model
  MODEL ${PROJECT_SOURCE_DIR}/examples/robots/planar2r.kin MEASURE position AS_WRITTEN NAME planar2r_as_written)
kinsynth_test(in_tree_model_test in_tree_model_test.cpp)
target_link_libraries(in_tree_model_test PRIVATE
  package_planar2r_model package_planar2r_bjl_model package_planar2r_as_written_model)

# The example is also built with Clang when it is installed (empty otherwise).
find_program(KINSYNTH_CLANG_COMPILER NAMES clang++ DOC "Clang, for a second build of the example project")
if(NOT KINSYNTH_CLANG_COMPILER)
  set(KINSYNTH_CLANG_COMPILER "")
endif()
kinsynth_test(consumer_project_test
  consumer_project_test.cpp
  puma560_closed_form.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(consumer_project_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(consumer_project_test PRIVATE Eigen3::Eigen)
target_compile_definitions(consumer_project_test PRIVATE
  KINSYNTH_CMAKE_COMMAND="${CMAKE_COMMAND}"
  KINSYNTH_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  KINSYNTH_CLANG_COMPILER="${KINSYNTH_CLANG_COMPILER}"
  KINSYNTH_BUILD_DIR="${PROJECT_BINARY_DIR}"
  KINSYNTH_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/consumer")
add_dependencies(consumer_project_test kinsynth)
# Installs, configures and builds a whole project: minutes on a loaded machine.
set_tests_properties(consumer_project_test PROPERTIES TIMEOUT 600)

kinsynth_test(add_model_errors_test
  add_model_errors_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(add_model_errors_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(add_model_errors_test PRIVATE
  KINSYNTH_CMAKE_COMMAND="${CMAKE_COMMAND}"
  KINSYNTH_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/misuse")

kinsynth_test(runtime_package_test
  runtime_package_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shell_command.cpp)
target_include_directories(runtime_package_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(runtime_package_test PRIVATE
  KINSYNTH_CMAKE_COMMAND="${CMAKE_COMMAND}"
  KINSYNTH_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  KINSYNTH_BUILD_DIR="${PROJECT_BINARY_DIR}"
  KINSYNTH_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
  KINSYNTH_MAKE_PROGRAM="${CMAKE_MAKE_PROGRAM}"
  KINSYNTH_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/runtime_consumer")
# Installs the build tree, so everything installed must be built first.
add_dependencies(runtime_package_test kinsynth)
set_tests_properties(runtime_package_test PROPERTIES TIMEOUT 600)
