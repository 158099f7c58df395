# ---- the promise to third parties ---------------------------------------------
add_test(NAME third_party_plugin_out_of_tree
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/third_party_kernel
          -DWORK_DIR=${CMAKE_BINARY_DIR}/tests/out_of_tree
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/out_of_tree_plugin.cmake")
set_tests_properties(third_party_plugin_out_of_tree PROPERTIES TIMEOUT 600 LABELS "slow")
