# pvpython tests: the plugin loads from the build tree and each filter runs
# through paraview.simple.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
set(python_tests
  TestPluginFilters
  TestGraphCutROC)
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

# The plugin's XML: one file per stage, documented properties, property
# groups (plain Python, no ParaView needed).
find_program(FEATURELINES_PLAIN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Python.PluginXml
  COMMAND "${FEATURELINES_PLAIN_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginXml.py"
    --plugin-source "${PROJECT_SOURCE_DIR}/Plugin")
set_tests_properties(Python.PluginXml PROPERTIES TIMEOUT 60 LABELS python)

# Data set generator (scripts/generate_dataset.py) on a tiny subset, run by
# Debian's python3, which has gmsh and numpy (python3-gmsh, python3-numpy).
find_program(FEATURELINES_GMSH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Python.DatasetGenerator
  COMMAND "${FEATURELINES_GMSH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDatasetGenerator.py"
    --generator "${PROJECT_SOURCE_DIR}/scripts/generate_dataset.py"
    --out "${CMAKE_CURRENT_BINARY_DIR}/dataset-test"
    --cli "$<TARGET_FILE:featurelines>")
set_tests_properties(Python.DatasetGenerator PROPERTIES TIMEOUT 300 LABELS python)

# Training-set generator (scripts/generate_training_set.py): three random
# parts, two meshes each, into the build tree; file checks, determinism.
add_test(NAME Python.TestTrainingSetGenerator
  COMMAND "${FEATURELINES_GMSH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTrainingSetGenerator.py"
    --generator "${PROJECT_SOURCE_DIR}/scripts/generate_training_set.py"
    --out "${CMAKE_CURRENT_BINARY_DIR}/training-test")
set_tests_properties(Python.TestTrainingSetGenerator PROPERTIES TIMEOUT 300 LABELS python)

# Threads of the random parts (scripts/random_parts.py): two threaded parts
# built with and without their thread, from the B-reps (no meshing).
add_test(NAME Python.TestRandomPartThreads
  COMMAND "${FEATURELINES_GMSH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRandomPartThreads.py"
    --scripts "${PROJECT_SOURCE_DIR}/scripts")
set_tests_properties(Python.TestRandomPartThreads PROPERTIES TIMEOUT 120 LABELS python)

# The Table 2 command (scripts/reproduce-table2.py --subset) into the build
# tree: two parts, coarse, a one-point training grid (docs/results.md).
add_test(NAME Python.ReproduceTable2
  COMMAND "${FEATURELINES_GMSH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestReproduceTable2.py"
    --script "${PROJECT_SOURCE_DIR}/scripts/reproduce-table2.py"
    --cli "$<TARGET_FILE:featurelines>"
    --work "${CMAKE_CURRENT_BINARY_DIR}/table2-test")
set_tests_properties(Python.ReproduceTable2 PROPERTIES TIMEOUT 400 LABELS python)

# The evaluation script (scripts/evaluate.py) on small meshes of Data/ and
# noisy copies of them, into the build tree (docs/evaluation.md).
add_test(NAME Python.TestEvaluateScript
  COMMAND "${FEATURELINES_GMSH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestEvaluateScript.py"
    --script "${PROJECT_SOURCE_DIR}/scripts/evaluate.py"
    --cli "$<TARGET_FILE:featurelines>"
    --data "${PROJECT_SOURCE_DIR}/Data"
    --work "${CMAKE_CURRENT_BINARY_DIR}/evaluate-test")
set_tests_properties(Python.TestEvaluateScript PROPERTIES TIMEOUT 300 LABELS python)

# The localisation bound (scripts/localisation-bound.py) on Data's bracket
# and noisy copies of it, into the build tree (docs/evaluation.md).
add_test(NAME Python.TestLocalisationBound
  COMMAND "${FEATURELINES_GMSH_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestLocalisationBound.py"
    --script "${PROJECT_SOURCE_DIR}/scripts/localisation-bound.py"
    --data "${PROJECT_SOURCE_DIR}/Data"
    --work "${CMAKE_CURRENT_BINARY_DIR}/localisation-bound-test")
set_tests_properties(Python.TestLocalisationBound PROPERTIES TIMEOUT 120 LABELS python)
