# kinsynth_text_entries(<out_var> <delimiter> <name> <file> [<name> <file> ...])
#
# C++ initialiser lines `{"name", R"delimiter(contents)delimiter"},`, one per
# file, for compiling text files (templates, reference robots) into the tool
# so that it needs no data files at run time. The files become configure
# dependencies; a file that contains the closing delimiter is an error.
function(kinsynth_text_entries out_var delimiter)
  set(entries "")
  set(pairs ${ARGN})
  while(pairs)
    list(POP_FRONT pairs name file)
    file(READ "${file}" body)
    string(FIND "${body}" ")${delimiter}\"" clash)
    if(NOT clash EQUAL -1)
      message(FATAL_ERROR "${file} contains the raw-string delimiter )${delimiter}\"")
    endif()
    string(APPEND entries "    {\"${name}\", R\"${delimiter}(${body})${delimiter}\"},\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
  endwhile()
  set(${out_var} "${entries}" PARENT_SCOPE)
endfunction()
