# ---- OpenCASCADE kernel, inspect and check-kernel --------------------------------
get_filename_component(GEOMETRY_CORPUS "${PROJECT_SOURCE_DIR}/../shared/geometry" ABSOLUTE)
if(CAPMESH_WITH_OCC)
  find_package(OpenCASCADE REQUIRED)
  # The face evaluator (occ_surface.cpp) is compiled in and tested directly.
  add_executable(capmesh_occ_tests catch_main.cpp unit/occ/test_occ_reference_counts.cpp unit/occ/test_occ_kernel.cpp
    unit/occ/test_occ_surface.cpp "${PROJECT_SOURCE_DIR}/kernels/occ/src/occ_surface.cpp")
  target_include_directories(capmesh_occ_tests SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
  target_include_directories(capmesh_occ_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/unit" "${PROJECT_SOURCE_DIR}/kernels/occ/src")
  target_link_libraries(capmesh_occ_tests PRIVATE capmesh_host capmesh_nurbs_eval Catch2::Catch2 capmesh_warnings
    TKernel TKMath TKBRep TKG3d TKGeomBase TKTopAlgo TKShHealing TKXSBase TKSTEP TKIGES)
  target_compile_definitions(capmesh_occ_tests PRIVATE
    CAPMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CAPMESH_EXE="$<TARGET_FILE:capmesh>"
    CAPMESH_BUNDLED_PLUGIN_DIR="${CAPMESH_PLUGIN_OUTPUT_DIR}")
  add_dependencies(capmesh_occ_tests capmesh capmesh_occ)
  catch_discover_tests(capmesh_occ_tests PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: needs ")
  add_test(NAME unit_occ_smoke COMMAND capmesh_occ_tests "[smoke]")
  set_tests_properties(unit_occ_smoke PROPERTIES LABELS "smoke;occ")

  # Bad CAD input: one line naming the file and what is wrong, exit code 2.
  set(_bad "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_cad")
  add_cli_test(occ_bad_truncated_step ARGS inspect "${_bad}/truncated.step" RC 2
    STDERR "^capmesh: [^\n]*truncated.step: the STEP file could not be parsed \\(truncated or corrupt\\)\n$")
  add_cli_test(occ_bad_random_bytes ARGS inspect "${_bad}/random_bytes.step" RC 2
    STDERR "^capmesh: [^\n]*random_bytes.step: not a STEP file: it does not start with ISO-10303-21\n$")
  add_cli_test(occ_bad_empty ARGS inspect "${_bad}/empty.step" RC 2
    STDERR "^capmesh: [^\n]*empty.step: the file is empty\n$")
  add_cli_test(occ_bad_iges_without_surfaces ARGS inspect "${_bad}/no_surfaces.igs" RC 2
    STDERR "^capmesh: [^\n]*no_surfaces.igs: the model has no faces\n$")
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/tests/a_folder.step")
  add_cli_test(occ_bad_directory ARGS inspect "${CMAKE_BINARY_DIR}/tests/a_folder.step" RC 2
    STDERR "^capmesh: [^\n]*a_folder.step: is a directory, not a model file\n$")
  add_test(NAME occ_bad_unreadable COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cmake/unreadable_file.sh"
    $<TARGET_FILE:capmesh> "${CMAKE_CURRENT_SOURCE_DIR}/data/box.step" "${CMAKE_BINARY_DIR}/tests/unreadable")
  set_tests_properties(occ_bad_unreadable PROPERTIES LABELS "smoke;cli")
  # The STEP and IGES readers are opened only when needed (occ_exchange.h).
  add_test(NAME occ_missing_reader COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cmake/missing_reader.sh"
    $<TARGET_FILE:capmesh> "${CAPMESH_PLUGIN_OUTPUT_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/data/box.step"
    "${CMAKE_CURRENT_SOURCE_DIR}/data/box.brep" "${CMAKE_BINARY_DIR}/tests/missing_reader")
  set_tests_properties(occ_missing_reader PROPERTIES LABELS "smoke;cli")

  # check-kernel passes on every corpus file.
  file(GLOB _corpus "${GEOMETRY_CORPUS}/*.brep" "${GEOMETRY_CORPUS}/*.stp" "${GEOMETRY_CORPUS}/*.step"
       "${GEOMETRY_CORPUS}/*.igs" "${GEOMETRY_CORPUS}/*.iges")
  # (and on every file of the wide corpus: tests/data/check_kernel_known.tsv
  # lists the checks some fail, docs/check-kernel.md why)
  file(GLOB _wide "${GEOMETRY_CORPUS}-wide/*.brep" "${GEOMETRY_CORPUS}-wide/*.stp" "${GEOMETRY_CORPUS}-wide/*.step"
       "${GEOMETRY_CORPUS}-wide/*.igs" "${GEOMETRY_CORPUS}-wide/*.iges")
  foreach(file IN LISTS _corpus _wide)
    get_filename_component(name "${file}" NAME)
    add_test(NAME check_kernel_${name}
      COMMAND "${DEBIAN_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_kernel_corpus.py" $<TARGET_FILE:capmesh>
              "${file}" "${CMAKE_CURRENT_SOURCE_DIR}/data/check_kernel_known.tsv")
    set_tests_properties(check_kernel_${name} PROPERTIES LABELS "corpus;cli")
  endforeach()
  add_cli_test(check_kernel_box_step ARGS check-kernel "${CMAKE_CURRENT_SOURCE_DIR}/data/box.step"
    STDOUT "PASS  closed-shell-volume")
endif()

# check-kernel passes on every NURBS primitive and on the third-party kernel,
# and fails (exit 3) on a model whose normals point inwards.
file(GLOB _examples "${PROJECT_SOURCE_DIR}/examples/models/*.json")
foreach(file IN LISTS _examples)
  get_filename_component(name "${file}" NAME)
  add_cli_test(check_kernel_nurbs_${name} ARGS check-kernel "${file}" STDOUT "checks: [0-9]+ passed, 0 failed")
endforeach()
file(WRITE "${CMAKE_BINARY_DIR}/tests/radius2.sphere" "radius 2\n")
# A kernel built for the next minor (one slot appended) checks and meshes on this host.
add_cli_test(abi_newer_plugin_checks_on_this_host
  ARGS --no-default-plugins --plugin-dir "${TEST_PLUGIN_ROOT}/sphere_newer_abi" check-kernel "${CMAKE_BINARY_DIR}/tests/radius2.sphere"
  STDOUT "checks: 13 passed, 0 failed")
add_cli_test(abi_newer_plugin_meshes_on_this_host
  ARGS --plugin-dir "${TEST_PLUGIN_ROOT}/sphere_newer_abi" mesh "${CMAKE_BINARY_DIR}/tests/radius2.sphere"
       -o "${CMAKE_BINARY_DIR}/tests/newer_abi_sphere.msh" RC 0)
add_cli_test(check_kernel_third_party_sphere
  ARGS --plugin-dir "${TEST_PLUGIN_ROOT}/sphere" check-kernel "${CMAKE_BINARY_DIR}/tests/radius2.sphere"
  STDOUT "kernel org.example.sphere.*PASS  seam-one-period-apart.*PASS  closed-shell-volume.*checks: 13 passed, 0 failed")
add_cli_test(check_kernel_catches_inward_normals
  ARGS check-kernel "${CMAKE_CURRENT_SOURCE_DIR}/data/inward_sphere.json" RC 3
  STDOUT "FAIL  closed-shell-volume.*checks: 12 passed, 1 failed")
# Each way of breaking the contract fails its own check, and no other.
foreach(case "normal_sign;normal-sense" "loop_clockwise;loop-orientation" "pcurve_direction;pcurve-direction"
              "vertex;vertex-positions" "bounding_box;bounding-box")
  list(GET case 0 _m)
  list(GET case 1 _check)
  add_cli_test(check_kernel_catches_${_m}
    ARGS --no-default-plugins --plugin-dir "${TEST_PLUGIN_ROOT}/sphere_${_m}" check-kernel "${CMAKE_BINARY_DIR}/tests/radius2.sphere"
    RC 3 STDOUT "FAIL  ${_check} .*checks: 12 passed, 1 failed")
endforeach()
add_cli_test(inspect_json_sphere JSON ARGS inspect --json "${PROJECT_SOURCE_DIR}/examples/models/sphere.json"
  STDOUT "\"degenerate_edges\": 2.*\"seam_edges\": 1.*\"kind\": \"collapsed-side\"")
