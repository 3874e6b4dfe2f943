# The model language: parse -> print -> parse round trips, the notation's
# meaning, DH tables as input, and the error for every kind of bad input.
kinsynth_test(test_model_language
  main.cpp
  round_trip_test.cpp
  notation_test.cpp
  chain_labels_test.cpp
  dh_input_test.cpp
  reference_robots_test.cpp
  parse_errors_test.cpp
  documentation_examples_test.cpp
  malformed_soup_test.cpp
  ../support/random_model.cpp)
target_include_directories(test_model_language PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_model_language PRIVATE kinsynth_parse kinsynth_io)
