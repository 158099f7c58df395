# ---- the benchmark's tools ---------------------------------------------------
if(CAPMESH_WITH_OCC)
  add_test(NAME bench_tools COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cmake/bench_tools.sh"
    "$<TARGET_FILE_DIR:capmesh>" "${_models}" "${CMAKE_BINARY_DIR}/tests/bench")
  set_tests_properties(bench_tools PROPERTIES LABELS "cli;bench")
endif()
# The STEP exports shipped in examples/models/step/ (the occ kernel's curved
# models without the shared corpus) are today's.
if(CAPMESH_WITH_OCC)
  add_test(NAME step_exports_current
    COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/step_exports_current.py" $<TARGET_FILE:capmesh>
            $<TARGET_FILE:nurbs-to-step> "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/tests/step_exports")
  set_tests_properties(step_exports_current PROPERTIES LABELS "cli;occ")
endif()
# The seeded blade family (bench/blade_family.py), through the NURBS kernel
# and through STEP and OCC: no mesh fails and none has a triangle against
# the surface (a blade's leading edge far sharper than the size folded them).
if(CAPMESH_WITH_OCC)
  add_test(NAME blade_family_never_inverted
    COMMAND ${DEBIAN_PYTHON3} "${PROJECT_SOURCE_DIR}/bench/blade_family.py" --build "${CMAKE_BINARY_DIR}" --count 50
            --work "${CMAKE_BINARY_DIR}/tests/blade_family" --no-inverted)
  set_tests_properties(blade_family_never_inverted PROPERTIES LABELS "cli;bench" TIMEOUT 600)
endif()
