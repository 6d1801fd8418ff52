paraview_add_plugin(FeatureLines
  VERSION "${PROJECT_VERSION}"
  MODULES FeatureLines::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  # Install the module as a CMake package (CMake/CMakeLists.txt): exported
  # targets FeatureLines::Filters, headers in include/FeatureLines.
  MODULE_ARGS
    INSTALL_EXPORT FeatureLinesTargets
    HEADERS_DESTINATION "${FEATURELINES_INSTALL_INCLUDE_DIR}"
    CMAKE_DESTINATION "${FEATURELINES_INSTALL_CMAKE_DIR}"
  # One server-manager XML file per stage, named after its proxy.
  SERVER_MANAGER_XML
    OFFReader.xml
    MeshNoise.xml
    DihedralAngleThreshold.xml
    DihedralHysteresis.xml
    TangentPlaneAngle.xml
    EdgeFeatureVector.xml
    SVMEdgeClassifier.xml
    SVMTrainer.xml
    GraphCutEdgeLabeler.xml
    FeatureLines.xml
    EdgeGroundTruth.xml
    EdgeClassificationROC.xml
    GraphCutSweepROC.xml)
