add_library(kinsynth_model STATIC model.cpp model_builder.cpp notation.cpp)
target_include_directories(kinsynth_model PUBLIC ${PROJECT_SOURCE_DIR}/generator)
target_link_libraries(kinsynth_model PUBLIC kinsynth_error Eigen3::Eigen)
kinsynth_warnings(kinsynth_model)
