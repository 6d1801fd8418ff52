# CTest Install.Package: `cmake --install` the build tree into a fresh
# prefix, check what it holds, run the installed CLI, then configure, build
# and run the example project Examples/ against the INSTALLED package (its
# CMAKE_PREFIX_PATH names the prefix only; the build tree has no
# FeatureLinesConfig.cmake), and check the example's numbers against the
# installed CLI's.
#
# The example project is C++ only (project(... LANGUAGES CXX)): the package
# must configure without the C language.
#
# cmake -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DMESH= -DTRUTH= -DGENERATOR=
#       [-DMAKE_PROGRAM=] -DMIN_F1= -DPLUGIN_INSTALL_DIR= -P TestInstall.cmake
foreach (var BUILD_DIR SOURCE_DIR WORK_DIR MESH TRUTH GENERATOR MIN_F1 PLUGIN_INSTALL_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "TestInstall: ${var} is not set")
  endif ()
endforeach ()

set(prefix "${WORK_DIR}/prefix")
set(example_build "${WORK_DIR}/example-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function (run_checked what)
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "TestInstall: ${what} failed (${result}):\n${out}\n${err}")
  endif ()
  set(run_output "${out}" PARENT_SCOPE)
endfunction ()

# Sets out to capture group `group` of regex in text; fails, saying that
# there is no `what`, when text does not match.
function (expect_match out text regex group what)
  if (NOT text MATCHES "${regex}")
    message(FATAL_ERROR "TestInstall: no ${what}:\n${text}")
  endif ()
  set(${out} "${CMAKE_MATCH_${group}}" PARENT_SCOPE)
endfunction ()

# The two counts of a CLI detect line "MESH: N edges, M feature edges -> OUT".
function (cli_counts edges detected text)
  expect_match(e "${text}" ": ([0-9]+) edges, ([0-9]+) feature edges" 1 "counts in the CLI output")
  expect_match(d "${text}" ": ([0-9]+) edges, ([0-9]+) feature edges" 2 "counts in the CLI output")
  set(${edges} "${e}" PARENT_SCOPE)
  set(${detected} "${d}" PARENT_SCOPE)
endfunction ()

# 1. Install.
run_checked("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

set(plugin_dir "${prefix}/${PLUGIN_INSTALL_DIR}")
set(expected
  "${prefix}/bin/featurelines"
  "${plugin_dir}/FeatureLines.so"
  "${plugin_dir}/libFeatureLinesFilters.so"
  "${prefix}/include/FeatureLines/FeatureLinesFiltersModule.h"
  "${prefix}/include/FeatureLines/vtkTangentPlaneAngle.h"
  "${prefix}/include/FeatureLines/vtkEdgeLinesAlgorithm.h"
  "${prefix}/include/FeatureLines/flMeshEdges.h"
  "${prefix}/lib/cmake/FeatureLines/FeatureLinesConfig.cmake"
  "${prefix}/lib/cmake/FeatureLines/FeatureLinesConfigVersion.cmake"
  "${prefix}/lib/cmake/FeatureLines/FeatureLines-targets.cmake")
if (EXISTS "${SOURCE_DIR}/Data/featurelines-default.model")
  list(APPEND expected "${prefix}/share/featurelines/featurelines-default.model")
endif ()
foreach (file IN LISTS expected)
  if (NOT EXISTS "${file}")
    message(FATAL_ERROR "TestInstall: not installed: ${file}")
  endif ()
endforeach ()
# The installed package must not point back into the build tree.
file(GLOB cmake_files "${prefix}/lib/cmake/FeatureLines/*.cmake")
foreach (file IN LISTS cmake_files)
  file(READ "${file}" text)
  string(FIND "${text}" "${BUILD_DIR}" at)
  if (NOT at EQUAL -1)
    message(FATAL_ERROR "TestInstall: ${file} names the build tree ${BUILD_DIR}")
  endif ()
endforeach ()

# 2. The installed CLI runs from the prefix (its RPATH finds the module).
run_checked("installed featurelines detect" "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
  "${prefix}/bin/featurelines" detect "${MESH}" -o "${WORK_DIR}/cli.vtp" --method threshold)
cli_counts(cli_edges cli_detected "${run_output}")

# 3. The example project against the installed package only.
set(configure_args -S "${SOURCE_DIR}/Examples" -B "${example_build}" -G "${GENERATOR}"
  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if (MAKE_PROGRAM)
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif ()
run_checked("configure Examples" "${CMAKE_COMMAND}" ${configure_args})
file(STRINGS "${example_build}/CMakeCache.txt" found_dir REGEX "^FeatureLines_DIR:")
if (NOT found_dir STREQUAL "FeatureLines_DIR:PATH=${prefix}/lib/cmake/FeatureLines")
  message(FATAL_ERROR "TestInstall: Examples found the package elsewhere: ${found_dir}")
endif ()
# A C++-only consumer: no C compiler was looked for.
file(STRINGS "${example_build}/CMakeCache.txt" c_compiler REGEX "^CMAKE_C_COMPILER:")
if (c_compiler)
  message(FATAL_ERROR "TestInstall: Examples enabled the C language (${c_compiler})")
endif ()
run_checked("build Examples" "${CMAKE_COMMAND}" --build "${example_build}" -j 2)

set(example "${example_build}/Pipeline/FeatureLinesPipeline")
# The example links the installed library, not the build tree's.
run_checked("ldd" ldd "${example}")
if (NOT run_output MATCHES "libFeatureLinesFilters.so => ${plugin_dir}/libFeatureLinesFilters.so")
  message(FATAL_ERROR "TestInstall: the example does not load the installed module:\n${run_output}")
endif ()

run_checked("FeatureLinesPipeline" "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
  "${example}" "${MESH}" "${WORK_DIR}/pipeline.vtp" --truth "${TRUTH}")
set(example_output "${run_output}")
message(STATUS "FeatureLinesPipeline output:\n${example_output}")
if (NOT EXISTS "${WORK_DIR}/pipeline.vtp")
  message(FATAL_ERROR "TestInstall: the example wrote no result")
endif ()

# 4. Its numbers: the same mesh as the CLI, the same threshold baseline, the
#    same result as the CLI's one-shot method, and a graph cut that finds the
#    part's feature lines.
expect_match(example_edges "${example_output}" "(^|\n)edges ([0-9]+)" 2
  "edge count in the example output")
if (NOT example_edges EQUAL cli_edges)
  message(FATAL_ERROR "TestInstall: example edges ${example_edges} != CLI edges ${cli_edges}")
endif ()
expect_match(example_threshold "${example_output}" "feature-edges threshold ([0-9]+)" 1
  "threshold count in the example output")
if (NOT example_threshold EQUAL cli_detected)
  message(FATAL_ERROR "TestInstall: example threshold ${example_threshold} != CLI threshold ${cli_detected}")
endif ()
# The composed pipeline equals the one-shot method of the CLI, edge count
# for edge count.
expect_match(method "${example_output}" "(^|\n)method ([a-z-]+)" 2 "method in the example output")
if (method STREQUAL "dihedral-graphcut")
  set(stages "tangent-plane-angle" "graph-cut")
else ()
  set(stages "features" "svm" "graph-cut")
endif ()
foreach (stage IN LISTS stages)
  if (NOT example_output MATCHES "stage ${stage} [0-9.]+ -?[0-9]+")
    message(FATAL_ERROR "TestInstall: stage ${stage} of ${method} did not run")
  endif ()
endforeach ()
expect_match(example_detected "${example_output}" "feature-edges graph-cut ([0-9]+)" 1
  "graph-cut count in the example output")
run_checked("installed featurelines detect --method ${method}" "${CMAKE_COMMAND}" -E env
  --unset=LD_LIBRARY_PATH "${prefix}/bin/featurelines" detect "${MESH}" -o "${WORK_DIR}/cli-${method}.vtp"
  --method "${method}")
cli_counts(method_edges method_detected "${run_output}")
if (NOT method_detected EQUAL example_detected)
  message(FATAL_ERROR "TestInstall: example ${method} ${example_detected} != CLI ${method_detected}")
endif ()
expect_match(example_f1 "${example_output}" "f1 graph-cut ([0-9.]+)" 1
  "graph-cut F1 in the example output")
if (example_f1 LESS MIN_F1)
  message(FATAL_ERROR "TestInstall: graph-cut F1 ${example_f1} < ${MIN_F1}")
endif ()
message(STATUS "TestInstall: passed (prefix ${prefix})")
