# CTest smoke runs of the fuzz targets (docs/reliability.md), included by
# Testing/CMakeLists.txt: when clang and its libFuzzer runtime are
# installed, fuzz.build configures and builds the separate clang build of
# Testing/Fuzz (scripts/fuzz.sh) and every target then runs a fixed,
# seeded set of inputs on its corpus, so that the targets keep building and
# stay clean.
find_program(FEATURELINES_FUZZ_CXX NAMES clang++-14 clang++)
file(GLOB fuzz_runtime "/usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a")
if (FEATURELINES_FUZZ_CXX AND fuzz_runtime)
  set(fuzz_dir "${CMAKE_CURRENT_BINARY_DIR}/Fuzz")
  set(fuzz_script "${PROJECT_SOURCE_DIR}/scripts/fuzz.sh")
  add_test(NAME fuzz.build COMMAND bash "${fuzz_script}" build "${fuzz_dir}")
  set_tests_properties(fuzz.build PROPERTIES FIXTURES_SETUP fuzz TIMEOUT 3600 LABELS fuzz)
  # A fixed seed and number of runs: the same inputs on every machine, so
  # that a smoke run cannot turn CI red by luck; new inputs are the
  # campaigns' job (docs/reliability.md). About 20 s each on the 2-core
  # machine; -max_total_time caps a slow one (a prefix of the same inputs).
  set(fuzz_runs_FuzzOFFReader 120000)
  set(fuzz_runs_FuzzEdgesReader 120000)
  set(fuzz_runs_FuzzSvmModel 80000)
  set(fuzz_runs_FuzzPipeline 500)
  set(fuzz_runs_FuzzMeshReaders 12000)
  foreach (target FuzzOFFReader FuzzEdgesReader FuzzSvmModel FuzzPipeline FuzzMeshReaders)
    # -timeout=10: the 1 s limit of the campaigns is wall-clock time, which a
    # loaded CI machine (these tests run beside the others) does not keep.
    add_test(NAME fuzz.${target}
      COMMAND bash "${fuzz_script}" run "${fuzz_dir}" ${target} -seed=1
        -runs=${fuzz_runs_${target}} -max_total_time=60 -timeout=10)
    set_tests_properties(fuzz.${target} PROPERTIES
      FIXTURES_REQUIRED fuzz TIMEOUT 600 LABELS fuzz)
  endforeach ()
else ()
  message(STATUS "FeatureLines: clang with libFuzzer not found, no fuzz smoke tests")
endif ()
