# kinsynth_embed_text_files(<target> <source.cpp.in> <delimiter> <NAME|NAME_WE> <file>...)
#
# Compiles text files (templates, reference robots) into <target>, so that
# the tool needs no data files at run time: <source.cpp.in> is configured
# with @text_entries@ replaced by one C++ initialiser line
# `{"name", R"delimiter(contents)delimiter"},` per file, and the result is
# added to the target's sources. Each entry is named by its file's name
# (NAME) or by that name without its extension (NAME_WE). The files become
# configure dependencies; a file that contains the closing delimiter is an
# error.
function(kinsynth_embed_text_files target source_template delimiter name_component)
  set(text_entries "")
  foreach(file IN LISTS ARGN)
    get_filename_component(name "${file}" ${name_component})
    file(READ "${file}" body)
    string(FIND "${body}" ")${delimiter}\"" clash)
    if(NOT clash EQUAL -1)
      message(FATAL_ERROR "${file} contains the raw-string delimiter )${delimiter}\"")
    endif()
    string(APPEND text_entries "    {\"${name}\", R\"${delimiter}(${body})${delimiter}\"},\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  endforeach()
  get_filename_component(source_name "${source_template}" NAME_WLE)
  configure_file("${source_template}" "${CMAKE_CURRENT_BINARY_DIR}/${source_name}" @ONLY)
  target_sources(${target} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/${source_name}")
endfunction()
