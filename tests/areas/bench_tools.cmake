# ---- the benchmark's tools ---------------------------------------------------
if(CAPMESH_WITH_OCC)
  add_test(NAME bench_tools COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cmake/bench_tools.sh"
    "$<TARGET_FILE_DIR:capmesh>" "${_models}" "${CMAKE_BINARY_DIR}/tests/bench")
  set_tests_properties(bench_tools PROPERTIES LABELS "cli;bench")
endif()
