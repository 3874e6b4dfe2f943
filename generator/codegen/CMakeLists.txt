# kinsynth_codegen: straight-line C++ from the symbolic model, through the
# template files of templates/ (compiled in, so the generator needs no data
# files at run time).
add_library(kinsynth_codegen STATIC
  template_engine.cpp
  cpp_printer.cpp
  cpp_text.cpp
  straight_line_code.cpp
  braced_list.cpp
  kinematics_code.cpp
  frame_chain_code.cpp
  choose_evaluation.cpp
  generate_code.cpp)
file(GLOB KINSYNTH_TEMPLATE_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/templates/*.in")
kinsynth_embed_text_files(kinsynth_codegen embedded_templates.cpp.in ks_template NAME ${KINSYNTH_TEMPLATE_FILES})
target_include_directories(kinsynth_codegen PUBLIC ${PROJECT_SOURCE_DIR}/generator)
target_compile_definitions(kinsynth_codegen PRIVATE KINSYNTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(kinsynth_codegen PUBLIC kinsynth_symbolic kinsynth_kinematics)
kinsynth_warnings(kinsynth_codegen)
