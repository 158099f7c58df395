# ---- a second mesher, and meshes wrong in known ways ------------------------
add_test(NAME grid_mesher_through_the_host
  COMMAND "${DEBIAN_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/grid_mesher.py" $<TARGET_FILE:capmesh>
          "${TEST_PLUGIN_ROOT}/grid" "${_models}" "${CMAKE_BINARY_DIR}/tests/grid")
set_tests_properties(grid_mesher_through_the_host PROPERTIES LABELS "smoke;cli")
