# Fuzz targets, each an LLVMFuzzerTestOneInput in fuzz_<name>.cpp, with its
# kept corpus in corpus/<name>/.
#  - Any build: each target is linked with replay_main.cpp and a CTest
#    (fuzz_replay_<name>) runs it once over its corpus.
#  - CAPMESH_FUZZ=ON with clang (preset "fuzz"): the targets link libFuzzer and
#    a CTest (fuzz_run_<name>, label "fuzz") fuzzes each for
#    CAPMESH_FUZZ_SECONDS, new inputs going to the build tree, not the corpus.
set(CAPMESH_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz_run_<name> test fuzzes for")
set(_corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
foreach(name nurbs_model job projection mesher)
  if(CAPMESH_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # -rdynamic: the plugins the mesher target loads find the coverage hooks.
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer -rdynamic)
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp replay_main.cpp)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE capmesh_nurbs_core capmesh_host capmesh_warnings)
  target_compile_definitions(fuzz_${name} PRIVATE
    CAPMESH_FUZZ_PLUGIN_DIR="${CAPMESH_PLUGIN_OUTPUT_DIR}"
    CAPMESH_FUZZ_JOB_PATH="${PROJECT_SOURCE_DIR}/examples/jobs/fuzzed.job.json")
  add_dependencies(fuzz_${name} capmesh_nurbs capmesh_afront)
  if(CAPMESH_FUZZ)
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name} -runs=0 "${_corpus}/${name}")
    set(_new "${CMAKE_BINARY_DIR}/fuzz-new/${name}")
    file(MAKE_DIRECTORY "${_new}")
    add_test(NAME fuzz_run_${name} COMMAND fuzz_${name} -seed=1 -max_total_time=${CAPMESH_FUZZ_SECONDS} -timeout=30
      -rss_limit_mb=4096 -print_final_stats=1 "${_new}" "${_corpus}/${name}")
    set_tests_properties(fuzz_run_${name} PROPERTIES LABELS "fuzz" TIMEOUT 900)
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS "fuzz;smoke")
  else()
    add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name} "${_corpus}/${name}")
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS "fuzz;smoke")
  endif()
endforeach()
