# The error hierarchy every stage throws from (kinsynth::Error and its user
# error InputError, InternalError and KINSYNTH_ASSERT_INVARIANT); below the
# model, so every library may link it.
add_library(kinsynth_error STATIC error.cpp internal_error.cpp)
target_include_directories(kinsynth_error PUBLIC ${PROJECT_SOURCE_DIR}/generator)
kinsynth_warnings(kinsynth_error)
