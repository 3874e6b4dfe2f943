# Install rules and the package configuration that make
# `find_package(kinsynth)` + `kinsynth_add_model()` work from an install
# prefix, and the same function usable inside this build tree.
include(GNUInstallDirs)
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

# Installs a source directory, or an empty one when a checkout lacks it (git
# keeps no empty directories), so the package layout is always the same.
function(kinsynth_install_directory source_dir destination)
  if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/${source_dir}")
    install(DIRECTORY "${PROJECT_SOURCE_DIR}/${source_dir}/" DESTINATION "${destination}"
            PATTERN CMakeLists.txt EXCLUDE)
  else()
    install(DIRECTORY DESTINATION "${destination}")
  endif()
endfunction()
kinsynth_install_directory(templates "${KINSYNTH_INSTALL_TEMPLATEDIR}")
# Runtime headers keep their "kinsynth/runtime/..." include path, as in this tree.
kinsynth_install_directory(runtime/include "${KINSYNTH_INSTALL_INCLUDEDIR}")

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
