# Plain algorithm classes (namespace fl, no VTK types in their interfaces).
set(algorithm_sources
  flGroundTruth.cxx
  flMeshEdges.cxx
  flMeshIO.cxx
  flNoise.cxx
  flParallel.cxx
  flROC.cxx
  flThreshold.cxx
  flTriangleMesh.cxx)
set(algorithm_headers
  flGroundTruth.h
  flMeshEdges.h
  flMeshIO.h
  flNoise.h
  flParallel.h
  flROC.h
  flThreshold.h
  flTriangleMesh.h)

# Thin VTK filters over them.
set(classes
  vtkDihedralAngleThreshold
  vtkDihedralHysteresis
  vtkEdgeGroundTruth
  vtkEdgeLinesAlgorithm
  vtkFeatureLinesIO
  vtkMeshNoise
  vtkOFFReader)

vtk_module_add_module(FeatureLines::Filters
  CLASSES ${classes}
  SOURCES ${algorithm_sources}
  HEADERS ${algorithm_headers})
vtk_module_link(FeatureLines::Filters
  PUBLIC Eigen3::Eigen
  PRIVATE FeatureLines::libsvm Boost::boost)
vtk_module_definitions(FeatureLines::Filters PRIVATE EIGEN_MPL2_ONLY)
