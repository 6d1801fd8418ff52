# pvpython tests: the plugin loads from the build tree and each filter runs
# through paraview.simple.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
set(python_tests
  TestPluginFilters)
foreach (name IN LISTS python_tests)
  add_test(NAME Python.${name}
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py"
      --plugin "$<TARGET_FILE:FeatureLines>"
      --data "${PROJECT_SOURCE_DIR}/Data"
      --temp "${CMAKE_CURRENT_BINARY_DIR}"
      --cli "$<TARGET_FILE:featurelines>")
  set_tests_properties(Python.${name} PROPERTIES TIMEOUT 300 LABELS python)
endforeach ()
