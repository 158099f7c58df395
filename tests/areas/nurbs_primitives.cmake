# ---- NURBS primitives: made by the CLI, valid against the schema ----------------
add_test(NAME nurbs_primitives_match_schema
  COMMAND "${CMAKE_COMMAND}" -DCAPMESH=$<TARGET_FILE:capmesh> -DPYTHON=${DEBIAN_PYTHON3}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_BINARY_DIR}/tests/primitives
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/make_models_and_validate.cmake")
set_tests_properties(nurbs_primitives_match_schema PROPERTIES LABELS "smoke;nurbs")
add_cli_test(cli_make_model_unknown_kind ARGS make-model dodecahedron -o "${CMAKE_BINARY_DIR}/tests/never.json"
  RC 2 STDERR "capmesh: make-model: unknown primitive 'dodecahedron' \\(known: cone, sphere")
add_cli_test(cli_make_model_bad_value ARGS make-model cone --radius -2 -o "${CMAKE_BINARY_DIR}/tests/never.json"
  RC 2 STDERR "capmesh: make-model: parameter 'radius' of 'cone' must be positive")
add_cli_test(cli_make_model_not_a_number ARGS make-model cone --radius abc -o "${CMAKE_BINARY_DIR}/tests/never.json"
  RC 2 STDERR "capmesh: make-model: --radius: 'abc' is not a number")
add_cli_test(cli_make_model_list ARGS make-model --list STDOUT "fighter: .*--wing_span 7")
add_cli_test(cli_make_model_cone ARGS make-model cone --radius 2 --height 3 -o "${CMAKE_BINARY_DIR}/tests/cone_r2.json"
  STDOUT "wrote cone to ")
add_test(NAME cli_make_model_failure_writes_nothing
  COMMAND sh -c "! test -e '${CMAKE_BINARY_DIR}/tests/never.json'")
set_tests_properties(cli_make_model_failure_writes_nothing PROPERTIES
  DEPENDS "cli_make_model_unknown_kind;cli_make_model_bad_value;cli_make_model_not_a_number")
# The fighter is one closed solid across its parameter ranges, through the
# NURBS kernel and, as STEP, through OpenCASCADE.
if(CAPMESH_WITH_OCC)
  set(_fighter_step $<TARGET_FILE:nurbs-to-step>)
endif()
add_test(NAME fighter_watertight
  COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/fighter_watertight.py" $<TARGET_FILE:capmesh>
          "${CMAKE_BINARY_DIR}/tests/fighter_watertight" ${_fighter_step})
set_tests_properties(fighter_watertight PROPERTIES LABELS "cli;nurbs" TIMEOUT 1200)
