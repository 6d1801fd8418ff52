find_package(GTest REQUIRED)
# Meshes of the integration tests (install, GUI, pvbatch): Data/ by default.
set(FEATURELINES_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/Data" CACHE PATH
  "Folder of the meshes (.off) and ground truths (.edges) the integration tests use")
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Install)
add_subdirectory(ParaView)
include("${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/FuzzTests.cmake")
