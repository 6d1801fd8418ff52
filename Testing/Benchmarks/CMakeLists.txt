# Benchmarks print figures; they are built with the project (so they cannot
# rot) but are not tests: run them by hand, see docs/benchmarks.md.

# A benchmark built from its sources, linked with the test meshes' library
# (FeatureLinesTestMeshes, Testing/Cxx, built once), with the paths some
# benchmarks read themselves.
function(featurelines_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE FeatureLinesTestMeshes)
  target_compile_definitions(${name} PRIVATE
    FEATURELINES_DATA_DIR="${PROJECT_SOURCE_DIR}/Data"
    FEATURELINES_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}"
    FEATURELINES_CLI="$<TARGET_FILE:featurelines>")
endfunction()

featurelines_benchmark(BenchmarkEdges BenchmarkEdges.cxx)
add_executable(BenchmarkSvm BenchmarkSvm.cxx)
target_link_libraries(BenchmarkSvm PRIVATE FeatureLines::Filters VTK::CommonCore VTK::CommonDataModel)
featurelines_benchmark(BenchmarkEdgeFeatures BenchmarkEdgeFeatures.cxx)
featurelines_benchmark(BenchmarkTangentPlaneAngle BenchmarkTangentPlaneAngle.cxx)
featurelines_benchmark(BenchmarkGraphCut BenchmarkGraphCut.cxx)
add_dependencies(BenchmarkGraphCut featurelines)
featurelines_benchmark(AccuracyTangentPlaneAngle AccuracyTangentPlaneAngle.cxx)
featurelines_benchmark(AccuracyApproximation AccuracyApproximation.cxx)
