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
# Every VTK module the library links (public and private: the target's
# LINK_LIBRARIES, a plain CMake property), so that the imported target's
# dependencies exist.
get_target_property(_fl_target FeatureLines::Filters ALIASED_TARGET)
if (NOT _fl_target)
  set(_fl_target FeatureLines::Filters)
endif ()
get_target_property(_fl_links "${_fl_target}" LINK_LIBRARIES)
set(FEATURELINES_VTK_COMPONENTS)
foreach (_fl_dep IN LISTS _fl_links)
  # Plain names or inside generator expressions ($<LINK_ONLY:VTK::...>).
  string(REGEX MATCHALL "VTK::[A-Za-z0-9_]+" _fl_modules "${_fl_dep}")
  foreach (_fl_module IN LISTS _fl_modules)
    string(REPLACE "VTK::" "" _fl_module "${_fl_module}")
    list(APPEND FEATURELINES_VTK_COMPONENTS "${_fl_module}")
  endforeach ()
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
