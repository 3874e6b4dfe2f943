# Install rules and the package configuration that make
# `find_package(kinsynth)` + `kinsynth_add_model()` work from an install
# prefix, and the same function usable inside this build tree. The targets
# are exported through one export set, kinsynthTargets: the kinsynth
# executable (here) and the header-only kinsynth::runtime and
# kinsynth::generated_support (runtime/CMakeLists.txt).
include(CMakePackageConfigHelpers)

set(KINSYNTH_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/kinsynth")
set(KINSYNTH_INSTALL_TEMPLATEDIR "${CMAKE_INSTALL_DATADIR}/kinsynth/templates")
set(KINSYNTH_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")

# In-tree use of kinsynth_add_model(): the same target name as the installed
# package's imported executable.
add_executable(kinsynth::kinsynth ALIAS kinsynth)
include(KinsynthAddModel)

install(TARGETS kinsynth EXPORT kinsynthTargets RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(EXPORT kinsynthTargets NAMESPACE kinsynth:: DESTINATION "${KINSYNTH_INSTALL_CMAKEDIR}")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/templates/" DESTINATION "${KINSYNTH_INSTALL_TEMPLATEDIR}")

configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/kinsynthConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/kinsynthConfig.cmake"
  INSTALL_DESTINATION "${KINSYNTH_INSTALL_CMAKEDIR}"
  PATH_VARS KINSYNTH_INSTALL_TEMPLATEDIR KINSYNTH_INSTALL_INCLUDEDIR)
# 0.x: minor versions may break the generated interface.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/kinsynthConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/kinsynthConfig.cmake"
  "${PROJECT_BINARY_DIR}/kinsynthConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/KinsynthAddModel.cmake"
  DESTINATION "${KINSYNTH_INSTALL_CMAKEDIR}")
