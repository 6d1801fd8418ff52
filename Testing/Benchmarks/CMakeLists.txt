# Benchmarks print figures; they are built with the project (so they cannot
# rot) but are not tests: run them by hand, see docs/benchmarks.md.
add_executable(BenchmarkEdges BenchmarkEdges.cxx ../Cxx/flTestMeshes.cxx)
target_include_directories(BenchmarkEdges PRIVATE ../Cxx)
target_link_libraries(BenchmarkEdges PRIVATE FeatureLines::Filters VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(BenchmarkEdges PRIVATE
  FEATURELINES_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  FEATURELINES_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}"
  FEATURELINES_CLI="$<TARGET_FILE:featurelines>")
add_executable(BenchmarkSvm BenchmarkSvm.cxx)
target_link_libraries(BenchmarkSvm PRIVATE FeatureLines::Filters VTK::CommonCore VTK::CommonDataModel)
add_executable(BenchmarkEdgeFeatures BenchmarkEdgeFeatures.cxx ../Cxx/flTestMeshes.cxx)
target_include_directories(BenchmarkEdgeFeatures PRIVATE ../Cxx)
target_link_libraries(BenchmarkEdgeFeatures PRIVATE FeatureLines::Filters VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(BenchmarkEdgeFeatures PRIVATE
  FEATURELINES_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  FEATURELINES_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}"
  FEATURELINES_CLI="$<TARGET_FILE:featurelines>")
add_executable(BenchmarkTangentPlaneAngle BenchmarkTangentPlaneAngle.cxx ../Cxx/flTestMeshes.cxx)
target_include_directories(BenchmarkTangentPlaneAngle PRIVATE ../Cxx)
target_link_libraries(BenchmarkTangentPlaneAngle PRIVATE FeatureLines::Filters VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(BenchmarkTangentPlaneAngle PRIVATE
  FEATURELINES_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  FEATURELINES_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}"
  FEATURELINES_CLI="$<TARGET_FILE:featurelines>")
add_executable(BenchmarkGraphCut BenchmarkGraphCut.cxx ../Cxx/flTestMeshes.cxx)
target_include_directories(BenchmarkGraphCut PRIVATE ../Cxx)
target_link_libraries(BenchmarkGraphCut PRIVATE FeatureLines::Filters VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(BenchmarkGraphCut PRIVATE
  FEATURELINES_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  FEATURELINES_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}"
  FEATURELINES_CLI="$<TARGET_FILE:featurelines>")
add_dependencies(BenchmarkGraphCut featurelines)
add_executable(AccuracyTangentPlaneAngle AccuracyTangentPlaneAngle.cxx ../Cxx/flTestMeshes.cxx ../Cxx/flTestMeshesTPA.cxx)
target_include_directories(AccuracyTangentPlaneAngle PRIVATE ../Cxx)
target_link_libraries(AccuracyTangentPlaneAngle PRIVATE FeatureLines::Filters VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(AccuracyTangentPlaneAngle PRIVATE
  FEATURELINES_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
  FEATURELINES_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}"
  FEATURELINES_CLI="$<TARGET_FILE:featurelines>")
