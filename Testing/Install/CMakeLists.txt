# Install.Package: installs the build tree into a temporary prefix and builds
# and runs Examples/ against the installed package (TestInstall.cmake).
add_test(NAME Install.Package
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
    "-DMESH=${FEATURELINES_TEST_DATA_DIR}/fandisk.off"
    "-DTRUTH=${FEATURELINES_TEST_DATA_DIR}/fandisk.edges"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
    -DMIN_F1=0.8
    "-DPLUGIN_INSTALL_DIR=${FEATURELINES_INSTALL_PLUGIN_DIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.cmake")
set_tests_properties(Install.Package PROPERTIES
  TIMEOUT 300 LABELS install
  # One compile job of its own on a shared machine.
  PROCESSORS 2)
