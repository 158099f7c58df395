# ---- the Python module, by pytest ----------------------------------------------
if(TARGET capmesh_python)
  add_test(NAME python_module
    COMMAND "${DEBIAN_PYTHON3}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/python")
  set_tests_properties(python_module PROPERTIES LABELS "python" TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CAPMESH_TEST_PLUGIN_ROOT=${TEST_PLUGIN_ROOT}")
else()
  add_test(NAME python_module COMMAND "${CMAKE_COMMAND}" -E echo
    "SKIPPED: the Python module was not built (a sanitizer build, or no pybind11-dev and python3-dev: scripts/install-deps.sh installs them)")
  set_tests_properties(python_module PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: " LABELS "python")
endif()
