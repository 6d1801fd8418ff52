add_executable(FeatureLinesPipeline FeatureLinesPipeline.cxx)
# FeatureLines::Filters brings VTK::CommonCore, CommonDataModel,
# CommonExecutionModel and Eigen3 (its public dependencies).
target_link_libraries(FeatureLinesPipeline PRIVATE FeatureLines::Filters)
install(TARGETS FeatureLinesPipeline RUNTIME DESTINATION bin)
