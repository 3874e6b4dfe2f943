# kinsynth_codegen: straight-line C++ from the symbolic model, through the
# template files of templates/ (compiled in, so the generator needs no data
# files at run time).
file(GLOB KINSYNTH_TEMPLATE_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/templates/*.in")
set(named_templates "")
foreach(template_file IN LISTS KINSYNTH_TEMPLATE_FILES)
  get_filename_component(template_name "${template_file}" NAME)
  list(APPEND named_templates "${template_name}" "${template_file}")
endforeach()
kinsynth_text_entries(template_entries ks_template ${named_templates})
configure_file(embedded_templates.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp @ONLY)

add_library(kinsynth_codegen STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp
  template_engine.cpp
  cpp_printer.cpp
  cpp_text.cpp
  straight_line_code.cpp
  braced_list.cpp
  kinematics_code.cpp
  generate_code.cpp)
target_include_directories(kinsynth_codegen PUBLIC ${PROJECT_SOURCE_DIR}/generator)
target_compile_definitions(kinsynth_codegen PRIVATE KINSYNTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(kinsynth_codegen PUBLIC kinsynth_symbolic kinsynth_kinematics)
kinsynth_warnings(kinsynth_codegen)
