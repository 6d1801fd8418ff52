paraview_add_plugin(FeatureLines
  VERSION "${PROJECT_VERSION}"
  MODULES FeatureLines::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    FeatureLines.xml)
