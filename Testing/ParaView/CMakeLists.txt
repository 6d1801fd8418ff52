# Tests in real ParaView: the GUI client playing a recorded XML test, a
# pvpython image comparison, the pvbatch batch script serial against MPI.
# The rendering ones need a display: scripts/run-tests.sh runs ctest under
# xvfb-run.
find_program(PARAVIEW_EXECUTABLE paraview REQUIRED)
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec REQUIRED)
find_program(FEATURELINES_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if (NOT FEATURELINES_PYTHON3)
  find_program(FEATURELINES_PYTHON3 python3 REQUIRED)
endif ()

set(baseline_dir "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
set(plugin_dir "$<TARGET_FILE_DIR:FeatureLines>")

# GUI: paraview plays XML/<name>.xml (recorded with Tools > Record Test),
# then compares its view with Baseline/<name>.png. $PARAVIEW_DATA_ROOT in the
# XML is --data-directory. The plugin is loaded from the build tree.
set(gui_tests
  GUIDihedralAngleThreshold
  GUIFeatureLines)
foreach (name IN LISTS gui_tests)
  add_test(NAME GUI.${name}
    COMMAND "${PARAVIEW_EXECUTABLE}" --dr
      "--plugin-search-paths=${plugin_dir}" --plugins=FeatureLines
      "--data-directory=${FEATURELINES_TEST_DATA_DIR}"
      "--test-directory=${CMAKE_CURRENT_BINARY_DIR}/${name}"
      "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/XML/${name}.xml"
      "--test-baseline=${baseline_dir}/${name}.png"
      --test-threshold=5
      --exit)
  set_tests_properties(GUI.${name} PROPERTIES
    TIMEOUT 180 LABELS "gui;paraview"
    # The client writes its settings and the failed image there.
    ENVIRONMENT "HOME=${CMAKE_CURRENT_BINARY_DIR}/${name}/home;PV_PLUGIN_PATH="
    FAIL_REGULAR_EXPRESSION "Failed image test|ERROR:|Segmentation fault")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/${name}/home")
endforeach ()

# pvpython: render a filter's output and compare with a baseline (vtkTesting).
add_test(NAME Python.ImageComparison
  COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestImageComparison.py"
    --plugin "$<TARGET_FILE:FeatureLines>"
    --data "${FEATURELINES_TEST_DATA_DIR}"
    --baseline-dir "${baseline_dir}"
    --temp "${CMAKE_CURRENT_BINARY_DIR}/ImageComparison")
set_tests_properties(Python.ImageComparison PROPERTIES TIMEOUT 180 LABELS "python;paraview")

# pvbatch: the batch script, serial against mpirun -np 2.
add_test(NAME Batch.SerialVsMPI
  COMMAND "${FEATURELINES_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBatchMPI.py"
    --pvbatch "${PVBATCH_EXECUTABLE}"
    --mpirun "${MPIEXEC_PROGRAM}"
    --script "${PROJECT_SOURCE_DIR}/scripts/featurelines_batch.py"
    --plugin "$<TARGET_FILE:FeatureLines>"
    --cli "$<TARGET_FILE:featurelines>"
    --data "${FEATURELINES_TEST_DATA_DIR}"
    --meshes "chamfer_box.off,fandisk.off,roof_box.off,sphere.off"
    --work "${CMAKE_CURRENT_BINARY_DIR}/Batch")
set_tests_properties(Batch.SerialVsMPI PROPERTIES TIMEOUT 300 LABELS "pvbatch;paraview" PROCESSORS 2)

# The pvpython examples of the docs, run as written (TestDocExamples.py).
add_test(NAME Docs.PythonExamples
  COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestDocExamples.py"
    --plugin "$<TARGET_FILE:FeatureLines>"
    --data "${FEATURELINES_TEST_DATA_DIR}"
    --temp "${CMAKE_CURRENT_BINARY_DIR}/DocExamples"
    "${PROJECT_SOURCE_DIR}/docs/user-guide.md"
    "${PROJECT_SOURCE_DIR}/docs/paraview.md")
set_tests_properties(Docs.PythonExamples PROPERTIES TIMEOUT 180 LABELS "python;paraview;docs")
