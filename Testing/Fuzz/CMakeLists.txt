# Fuzz targets (docs/reliability.md): a separate clang build of the
# FeatureLines::Filters sources, instrumented with libFuzzer, ASan and UBSan,
# linked against ParaView's (uninstrumented) VTK. Configured and built by
# scripts/fuzz.sh, which CTest runs when clang is installed.
cmake_minimum_required(VERSION 3.16)
project(FeatureLinesFuzz LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "The fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif ()

get_filename_component(source_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(VTK_DIR "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk" CACHE PATH "ParaView's VTK")
find_package(MPI REQUIRED COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem
  CommonTransforms FiltersCore FiltersGeneral IOCore IOGeometry IOLegacy IOPLY IOXML)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)

set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g -O1)

# The VTK module's generated export header, for a static library.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/generated/FeatureLinesFiltersModule.h"
  "#ifndef FEATURELINESFILTERS_EXPORT_H\n#define FEATURELINESFILTERS_EXPORT_H\n"
  "#define FEATURELINESFILTERS_EXPORT\n#define FEATURELINESFILTERS_NO_EXPORT\n"
  "#include \"vtkABINamespace.h\"\n#endif\n")

# What the targets reach: the readers, the filters detect runs and their
# algorithms (not training, ROC, noise).
set(filter_sources)
foreach (name
    flAtomicFile flBoxTree flCurvature flDefaultModel flEdgeFeatures flFeatureLineChains
    flGraphCut flGraphCutSweep flGroundTruth flMeshEdges flMeshIO flParallel flROC flSaliency
    flSamplingKeys
    flSvmKernel flSvmModel flSvmModelFile flTangentPlaneAngle flThreshold
    flTriangleMesh vtkDihedralAngleThreshold vtkDihedralHysteresis vtkEdgeFeatureVector
    vtkEdgeLinesAlgorithm vtkFeatureLines vtkFeatureLinesIO vtkGraphCutEdgeLabeler
    vtkSVMEdgeClassifier vtkTangentPlaneAngle)
  list(APPEND filter_sources "${source_root}/Filters/${name}.cxx")
endforeach ()
add_library(FuzzFilters STATIC ${filter_sources})
target_include_directories(FuzzFilters PUBLIC
  "${source_root}/Filters" "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_compile_definitions(FuzzFilters PRIVATE EIGEN_MPL2_ONLY
  FEATURELINES_SOURCE_DATA_DIR="${source_root}/Data")
target_compile_options(FuzzFilters PUBLIC ${sanitize} -fsanitize=fuzzer-no-link)
target_include_directories(FuzzFilters PRIVATE "${LIBSVM_INCLUDE_DIR}")
target_link_libraries(FuzzFilters PUBLIC ${VTK_LIBRARIES} Eigen3::Eigen Boost::boost
  "${LIBSVM_LIBRARY}")

foreach (target FuzzOFFReader FuzzEdgesReader FuzzSvmModel FuzzPipeline FuzzMeshReaders)
  add_executable(${target} ${target}.cxx)
  target_link_libraries(${target} PRIVATE FuzzFilters)
  target_link_options(${target} PRIVATE ${sanitize} -fsanitize=fuzzer)
endforeach ()
