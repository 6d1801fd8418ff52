add_executable(featurelines
  featurelines.cxx
  flCommandFeatures.cxx
  flCommandFscore.cxx
  flCommandLine.cxx
  flCommandTrain.cxx)
target_link_libraries(featurelines PRIVATE
  FeatureLines::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel)
# The module library is installed next to the plugin (see docs/building.md).
set_target_properties(featurelines PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${FEATURELINES_INSTALL_PLUGIN_DIR}")
install(TARGETS featurelines RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
