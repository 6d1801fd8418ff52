# The installed CMake package: find_package(FeatureLines) gives
# FeatureLines::Filters (see FeatureLinesConfig.cmake.in and
# docs/building.md). The module's targets and properties files are written
# by vtk_module_build (MODULE_ARGS in Plugin/CMakeLists.txt) into the same
# folder.
include(CMakePackageConfigHelpers)

set(FEATURELINES_INSTALL_PLUGIN_DIR "${FEATURELINES_INSTALL_PLUGIN_DIR}")
set(FEATURELINES_INSTALL_MODEL_DIR "${CMAKE_INSTALL_DATADIR}/featurelines")
# ParaView's VTK: the folder of its vtk-config.cmake and its version.
set(FEATURELINES_VTK_DIR "${VTK_DIR}")
if (NOT FEATURELINES_VTK_DIR)
  set(FEATURELINES_VTK_DIR "${ParaView_DIR}/vtk")
endif ()
set(FEATURELINES_VTK_VERSION "${VTK_VERSION}")
# Every VTK module the library links (public and private), so that the
# imported target's dependencies exist.
get_property(_fl_depends GLOBAL PROPERTY "_vtk_module_FeatureLines::Filters_depends")
get_property(_fl_private GLOBAL PROPERTY "_vtk_module_FeatureLines::Filters_private_depends")
set(FEATURELINES_VTK_COMPONENTS)
foreach (_fl_dep IN LISTS _fl_depends _fl_private)
  if (_fl_dep MATCHES "^VTK::(.+)$")
    list(APPEND FEATURELINES_VTK_COMPONENTS "${CMAKE_MATCH_1}")
  endif ()
endforeach ()
list(REMOVE_DUPLICATES FEATURELINES_VTK_COMPONENTS)
if (NOT FEATURELINES_VTK_COMPONENTS)
  message(FATAL_ERROR "FeatureLines package: no VTK dependency found for FeatureLines::Filters")
endif ()

configure_package_config_file(FeatureLinesConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/FeatureLinesConfig.cmake"
  INSTALL_DESTINATION "${FEATURELINES_INSTALL_CMAKE_DIR}"
  PATH_VARS FEATURELINES_INSTALL_PLUGIN_DIR FEATURELINES_INSTALL_MODEL_DIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/FeatureLinesConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/FeatureLinesConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/FeatureLinesConfigVersion.cmake"
  DESTINATION "${FEATURELINES_INSTALL_CMAKE_DIR}")
