# Plain algorithm classes (namespace fl, no VTK types in their interfaces).
set(algorithm_sources
  flAtomicFile.cxx
  flBoxTree.cxx
  flCurvature.cxx
  flDefaultModel.cxx
  flEdgeFeatures.cxx
  flFeatureLineChains.cxx
  flGraphCut.cxx
  flGraphCutSweep.cxx
  flGroundTruth.cxx
  flMeshEdges.cxx
  flMeshIO.cxx
  flNoise.cxx
  flParallel.cxx
  flROC.cxx
  flSaliency.cxx
  flSamplingKeys.cxx
  flSvmKernel.cxx
  flSvmModel.cxx
  flSvmModelFile.cxx
  flSvmTraining.cxx
  flTangentPlaneAngle.cxx
  flThreshold.cxx
  flTriangleMesh.cxx)
set(algorithm_headers
  flAtomicFile.h
  flBatchedFor.h
  flBoxTree.h
  flCurvature.h
  flDefaultModel.h
  flEdgeFeatures.h
  flFeatureLineChains.h
  flGraphCut.h
  flGraphCutSweep.h
  flGroundTruth.h
  flMath.h
  flMeshEdges.h
  flMeshIO.h
  flNoise.h
  flParallel.h
  flROC.h
  flSaliency.h
  flSamplingKeys.h
  flStopwatch.h
  flSvmKernel.h
  flSvmModel.h
  flSvmTraining.h
  flTangentPlaneAngle.h
  flThreshold.h
  flTriangleMesh.h)

# Thin VTK filters over them.
set(classes
  vtkDihedralAngleThreshold
  vtkDihedralHysteresis
  vtkEdgeClassificationROC
  vtkEdgeFeatureVector
  vtkEdgeGroundTruth
  vtkEdgeLinesAlgorithm
  vtkFeatureLines
  vtkFeatureLinesIO
  vtkGraphCutEdgeLabeler
  vtkGraphCutSweepROC
  vtkMeshNoise
  vtkOFFReader
  vtkSVMEdgeClassifier
  vtkSVMTrainer
  vtkTangentPlaneAngle)

vtk_module_add_module(FeatureLines::Filters
  CLASSES ${classes}
  SOURCES ${algorithm_sources}
  HEADERS ${algorithm_headers}
  PRIVATE_HEADERS vtkFeatureLinesAbort.h vtkFeatureLinesSetField.h)
vtk_module_link(FeatureLines::Filters
  PUBLIC Eigen3::Eigen
  PRIVATE FeatureLines::libsvm Boost::boost)
vtk_module_definitions(FeatureLines::Filters PRIVATE EIGEN_MPL2_ONLY)

# The SVM model (docs/svm.md): the default model is looked up in the source
# tree's Data/ from the build tree, and installed to DATADIR/featurelines.
set_source_files_properties(flDefaultModel.cxx PROPERTIES
  COMPILE_DEFINITIONS "FEATURELINES_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
install(FILES "${PROJECT_SOURCE_DIR}/Data/featurelines-default.model"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/featurelines" OPTIONAL)
