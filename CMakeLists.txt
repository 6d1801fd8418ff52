cmake_minimum_required(VERSION 3.16)
project(FeatureLines VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
# A ParaView plugin must be a shared library (see docs/building.md).
set(BUILD_SHARED_LIBS ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# ParaView's vendored VTK names MPI::MPI_C in its targets.
find_package(MPI REQUIRED COMPONENTS C)
find_package(ParaView 5.11 REQUIRED
  COMPONENTS RemotingServerManager RemotingCore VTKExtensionsCore)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)
add_library(FeatureLines_libsvm INTERFACE)
target_include_directories(FeatureLines_libsvm INTERFACE "${LIBSVM_INCLUDE_DIR}")
target_link_libraries(FeatureLines_libsvm INTERFACE "${LIBSVM_LIBRARY}")
add_library(FeatureLines::libsvm ALIAS FeatureLines_libsvm)

option(FEATURELINES_BUILD_TESTING "Build the tests" ON)

# Install layout (docs/building.md): the plugin and the module library in
# FEATURELINES_INSTALL_PLUGIN_DIR (ParaView's plugin folder,
# PARAVIEW_PLUGIN_SUBDIR of the library folder), the headers in
# include/FeatureLines, the CMake package (find_package(FeatureLines)) in
# lib/cmake/FeatureLines.
set(FEATURELINES_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/FeatureLines")
set(FEATURELINES_INSTALL_INCLUDE_DIR "${CMAKE_INSTALL_INCLUDEDIR}/FeatureLines")
set(FEATURELINES_INSTALL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/FeatureLines")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${plugins}
  AUTOLOAD ${plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}")

# Where the plugin library lands in the build tree (tests load it from there).
set(FEATURELINES_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${FEATURELINES_INSTALL_PLUGIN_DIR}")

add_subdirectory(CLI)
add_subdirectory(CMake)

if (FEATURELINES_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
  add_subdirectory(Testing/Benchmarks)
endif ()
