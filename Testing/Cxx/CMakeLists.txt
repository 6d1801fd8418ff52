include(GoogleTest)
set(test_sources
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
  TestSvm.cxx
  TestSvmCalibration.cxx
  TestFeatureLines.cxx
  TestGraphCut.cxx
  TestGraphCutSweepROC.cxx
  TestThreshold.cxx
  TestInvariance.cxx
  flTestMeshes.cxx
  flTestPipelines.cxx
  flTestMeshesGraphCut.cxx
  flTestMeshesTPA.cxx
  flTestMeshesFeatures.cxx)
add_executable(FeatureLinesTests ${test_sources})
target_link_libraries(FeatureLinesTests PRIVATE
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
gtest_discover_tests(FeatureLinesTests
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 LABELS cxx)
