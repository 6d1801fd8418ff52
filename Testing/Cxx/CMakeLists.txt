include(GoogleTest)

# The shared test meshes (no GoogleTest), built once for the tests and the
# benchmarks (Testing/Benchmarks), with the paths they read.
add_library(FeatureLinesTestMeshes STATIC
  flTestMeshes.cxx
  flTestMeshesGraphCut.cxx
  flTestMeshesTPA.cxx
  flTestMeshesFeatures.cxx)
target_include_directories(FeatureLinesTestMeshes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(FeatureLinesTestMeshes PUBLIC
  FeatureLines::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel)
target_compile_definitions(FeatureLinesTestMeshes PRIVATE
  FEATURELINES_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  FEATURELINES_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}"
  FEATURELINES_CLI="$<TARGET_FILE:featurelines>")
add_dependencies(FeatureLinesTestMeshes featurelines)

set(test_sources
  TestAbort.cxx
  TestAtomicFile.cxx
  TestBadInput.cxx
  TestDeterminism.cxx
  TestGroundTruth.cxx
  TestMeshIO.cxx
  TestNoise.cxx
  TestROC.cxx
  TestMeshEdges.cxx
  TestCurvature.cxx
  TestEdgeFeatures.cxx
  TestAngleEncoding.cxx
  TestTangentPlaneAngle.cxx
  TestSvmTraining.cxx
  TestSvmModel.cxx
  TestSvmModelFile.cxx
  TestDefaultModel.cxx
  TestSvmFilters.cxx
  TestCli.cxx
  TestSvmCalibration.cxx
  TestFeatureLines.cxx
  TestGraphCut.cxx
  TestGraphCutSweep.cxx
  TestGraphCutSweepROC.cxx
  TestThreshold.cxx
  TestInvariance.cxx
  flTestPipelines.cxx
  flTestSvm.cxx)
add_executable(FeatureLinesTests ${test_sources})
target_link_libraries(FeatureLinesTests PRIVATE
  FeatureLinesTestMeshes
  FeatureLines::Filters
  FeatureLines::libsvm
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::FiltersCore
  VTK::FiltersSources
  VTK::FiltersGeneral
  VTK::IOXML
  GTest::gtest_main)
target_compile_definitions(FeatureLinesTests PRIVATE
  FEATURELINES_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  FEATURELINES_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}"
  FEATURELINES_CLI="$<TARGET_FILE:featurelines>")
# Per test; the sanitizer builds (scripts/sanitize-asan.sh) raise it, their
# heaviest tests running several times slower.
set(FEATURELINES_TEST_TIMEOUT 300 CACHE STRING "CTest timeout of each GoogleTest test, seconds")
gtest_discover_tests(FeatureLinesTests
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT ${FEATURELINES_TEST_TIMEOUT} LABELS cxx)
