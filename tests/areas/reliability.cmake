# ---- limits ------------------------------------------------------------------------
add_cli_test(mesh_triangle_limit ARGS mesh "${_models}/torus.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh" --max-triangles 100
  RC 2 STDERR "torus.json: about [0-9.e+]+ triangles at size [0-9.e-]+, more than the limit of 100")
add_test(NAME mesh_time_limit COMMAND sh -c
  "rm -f '${CMAKE_BINARY_DIR}/tests/timed.msh'; $<TARGET_FILE:capmesh> mesh '${_models}/sphere.json' --size 0.02 -o '${CMAKE_BINARY_DIR}/tests/timed.msh' --time-limit 0.3 2>&1 | grep -q 'the time limit of 0.3 s was reached; nothing written'; rc=$?; test $rc -eq 0 && test ! -e '${CMAKE_BINARY_DIR}/tests/timed.msh'")
set_tests_properties(mesh_time_limit PROPERTIES LABELS "cli")

# ---- partial failure and fault isolation ----------------------------------------
configure_file("${PROJECT_SOURCE_DIR}/examples/models/fighter.json" "${CMAKE_BINARY_DIR}/tests/fighter.faulty" COPYONLY)
add_test(NAME mesh_partial_failure COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cmake/partial_failure.sh"
  $<TARGET_FILE:capmesh> "${TEST_PLUGIN_ROOT}/faulty" "${CMAKE_BINARY_DIR}/tests/fighter.faulty" "${CMAKE_BINARY_DIR}/tests/partial")
add_test(NAME mesh_isolate_crash COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cmake/isolate.sh"
  $<TARGET_FILE:capmesh> "${TEST_PLUGIN_ROOT}/faulty" "${CMAKE_BINARY_DIR}/tests/fighter.faulty" "${_models}/sphere.json"
  "${CMAKE_BINARY_DIR}/tests/isolate")
set_tests_properties(mesh_partial_failure mesh_isolate_crash PROPERTIES LABELS "smoke;cli;reliability")

# Close-ups: --zoom keeps the triangles near a point (the cone's apex, at
# (0, 0, 2)), --window a part of the parametric plane; one that shows nothing is
# refused before any file is written.
add_test(NAME mesh_picture_zoom COMMAND sh -c
  "$<TARGET_FILE:capmesh> mesh '${_models}/cone.json' -q -o '${CMAKE_BINARY_DIR}/tests/cone_all.msh' --picture '${CMAKE_BINARY_DIR}/tests/cone_all.svg' && $<TARGET_FILE:capmesh> mesh '${_models}/cone.json' -q -o '${CMAKE_BINARY_DIR}/tests/cone_zoom.msh' --picture '${CMAKE_BINARY_DIR}/tests/cone_zoom.svg' --zoom 0,0,2,0.3 && all=$(grep -c '<polygon' '${CMAKE_BINARY_DIR}/tests/cone_all.svg') && zoom=$(grep -c '<polygon' '${CMAKE_BINARY_DIR}/tests/cone_zoom.svg') && echo \"$zoom of $all\" && test $zoom -gt 10 && test $((4 * zoom)) -lt $all")
set_tests_properties(mesh_picture_zoom PROPERTIES LABELS "cli")
add_test(NAME mesh_picture_zoom_nowhere COMMAND sh -c
  "rm -f '${CMAKE_BINARY_DIR}/tests/never_zoom.msh'; err=$($<TARGET_FILE:capmesh> mesh '${_models}/cone.json' -q -o '${CMAKE_BINARY_DIR}/tests/never_zoom.msh' --picture '${CMAKE_BINARY_DIR}/tests/never_zoom.svg' --zoom 50,50,50,0.1 2>&1); rc=$?; echo \"$err\"; test $rc -eq 2 && echo \"$err\" | grep -q 'never_zoom.svg: --zoom: no triangle has a node within 0.1 of (50, 50, 50)' && ! test -e '${CMAKE_BINARY_DIR}/tests/never_zoom.msh' && ! test -e '${CMAKE_BINARY_DIR}/tests/never_zoom.svg'")
set_tests_properties(mesh_picture_zoom_nowhere PROPERTIES LABELS "cli")
add_cli_test(mesh_zoom_without_picture ARGS mesh "${_models}/cone.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh" --zoom 0,0,2,0.3
  RC 2 STDERR "--zoom frames the pictures: give --picture")
add_cli_test(picture_uv_window ARGS picture-uv "${_models}/cone.json" --face 0 --window 0,1,0.8,1
  -o "${CMAKE_BINARY_DIR}/tests/cone_uv_window.svg" STDOUT "cone_uv_window.svg: face 0, [0-9]+ triangles")
add_cli_test(picture_uv_bad_window ARGS picture-uv "${_models}/cone.json" --face 0 --window 1,0,0,1
  -o "${CMAKE_BINARY_DIR}/tests/never.svg" RC 2 STDERR "--window: expected U0,U1,V0,V1 with U0 < U1")

# ---- a mesh larger than one hand-over piece (65536 records) --------------------
add_test(NAME mesh_report_counts_every_piece COMMAND sh -c
  "$<TARGET_FILE:capmesh> mesh '${_models}/plane.json' --size 0.0075 -q -o '${CMAKE_BINARY_DIR}/tests/plane_70k.msh' --report '${CMAKE_BINARY_DIR}/tests/plane_70k.json' && ${DEBIAN_PYTHON3} -c 'import json, sys; r = json.load(open(sys.argv[1])); n = r[\"overall\"][\"triangles\"]; assert n > 65536, n; assert r[\"message\"].startswith(str(n) + \" triangles\"), (r[\"message\"], n)' '${CMAKE_BINARY_DIR}/tests/plane_70k.json'")
set_tests_properties(mesh_report_counts_every_piece PROPERTIES LABELS "cli")

# ---- the wide faces the quality goal's mean gamma is over -----------------------
add_test(NAME mesh_report_wide_faces COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/wide_faces.py"
  $<TARGET_FILE:capmesh> "${_models}/square.json" "${CMAKE_BINARY_DIR}/tests/wide_faces")
set_tests_properties(mesh_report_wide_faces PROPERTIES LABELS "smoke;cli")

# ---- threads: the same mesh and report ------------------------------------------
add_test(NAME mesh_report_independent_of_threads COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/cmake/threads_report.py"
  $<TARGET_FILE:capmesh> "${_models}/fighter.json" "${CMAKE_BINARY_DIR}/tests/threads")
set_tests_properties(mesh_report_independent_of_threads PROPERTIES LABELS "smoke;cli;threads")

# ---- progress, quiet output, logs, interruption ---------------------------------
add_test(NAME cli_log_file COMMAND sh -c
  "rm -f '${CMAKE_BINARY_DIR}/tests/capmesh.log' && $<TARGET_FILE:capmesh> -v --log-file '${CMAKE_BINARY_DIR}/tests/capmesh.log' plugins > /dev/null && grep -q 'scanning plugin folder' '${CMAKE_BINARY_DIR}/tests/capmesh.log'")
set_tests_properties(cli_log_file PROPERTIES LABELS "smoke;cli")
add_test(NAME mesh_interrupted_cleanly COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cmake/interrupt.sh"
  $<TARGET_FILE:capmesh> "${_models}/sphere.json" "${CMAKE_BINARY_DIR}/tests/interrupted.msh" 0.01)
set_tests_properties(mesh_interrupted_cleanly PROPERTIES LABELS "cli")
add_cli_test(mesh_quiet_when_not_a_terminal ARGS mesh "${_models}/sphere.json" -o "${CMAKE_BINARY_DIR}/tests/sphere_quiet.msh"
  STDERR "^$")
find_program(SCRIPT_EXECUTABLE script)
if(SCRIPT_EXECUTABLE)
  # A run inside a pseudo-terminal draws the progress bar. The bar waits for
  # a run's first second, so the run is sized to mesh for about three.
  add_test(NAME mesh_progress_bar_on_a_terminal
    COMMAND "${SCRIPT_EXECUTABLE}" -qec "$<TARGET_FILE:capmesh> mesh ${_models}/sphere.json --size 0.012 -o ${CMAKE_BINARY_DIR}/tests/sphere_pty.msh" /dev/null)
  set_tests_properties(mesh_progress_bar_on_a_terminal PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "meshing faces +[0-9]+% \\[#")
endif()
