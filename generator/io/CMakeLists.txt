# kinsynth_io: the file formats at the edges of the tool: the model
# language's printer and the measurement files. The algorithm stages never
# include it; the command-line front end wires them to it.
add_library(kinsynth_io STATIC printer.cpp measurement_file.cpp)
target_link_libraries(kinsynth_io PUBLIC kinsynth_model kinsynth_estimation PRIVATE kinsynth_parse fmt::fmt)
kinsynth_warnings(kinsynth_io)
