add_library(kinsynth_parse STATIC parse_error.cpp units.cpp lexer.cpp parser.cpp dh_table.cpp text_file.cpp utf8.cpp)
target_link_libraries(kinsynth_parse PUBLIC kinsynth_model PRIVATE fmt::fmt)
kinsynth_warnings(kinsynth_parse)
