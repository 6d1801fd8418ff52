add_executable(featurelines
  featurelines.cxx
  flCommandLine.cxx)
target_link_libraries(featurelines PRIVATE
  FeatureLines::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel)
install(TARGETS featurelines RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
