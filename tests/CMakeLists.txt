find_package(Catch2 2 REQUIRED)
include(Catch)

set(TEST_PLUGIN_ROOT "${CMAKE_BINARY_DIR}/tests/plugins")
set(RUN_AND_MATCH "${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_and_match.cmake")
# The schema checks use Debian's python3 (which has python3-jsonschema).
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

# ---- the public headers compile as C11, C++17 and C++20, pedantically ------
set(_abi_flags -pedantic -Werror -Wall -Wextra -fsyntax-only "-I${PROJECT_SOURCE_DIR}/api")
set(_abi_src "${CMAKE_CURRENT_SOURCE_DIR}/abi/all_headers.c")
add_test(NAME abi_headers_c11 COMMAND "${CMAKE_C_COMPILER}" -std=c11 ${_abi_flags} "${_abi_src}")
add_test(NAME abi_headers_cxx17 COMMAND "${CMAKE_CXX_COMPILER}" -x c++ -std=c++17 ${_abi_flags} "${_abi_src}")
add_test(NAME abi_headers_cxx20 COMMAND "${CMAKE_CXX_COMPILER}" -x c++ -std=c++20 ${_abi_flags} "${_abi_src}")
find_program(CLANG_EXECUTABLE NAMES clang clang-14)
if(CLANG_EXECUTABLE)
  add_test(NAME abi_headers_clang_c11 COMMAND "${CLANG_EXECUTABLE}" -std=c11 ${_abi_flags} "${_abi_src}")
  add_test(NAME abi_headers_clang_cxx20 COMMAND "${CLANG_EXECUTABLE}" -x c++ -std=c++20 ${_abi_flags} "${_abi_src}")
endif()
set_tests_properties(abi_headers_c11 abi_headers_cxx17 abi_headers_cxx20 PROPERTIES LABELS "smoke;abi")
set(_frozen_src "${CMAKE_CURRENT_SOURCE_DIR}/abi/frozen_sizes.c")
add_test(NAME abi_frozen_sizes_c11 COMMAND "${CMAKE_C_COMPILER}" -std=c11 ${_abi_flags} "${_frozen_src}")
add_test(NAME abi_frozen_sizes_cxx20 COMMAND "${CMAKE_CXX_COMPILER}" -x c++ -std=c++20 ${_abi_flags} "${_frozen_src}")
set_tests_properties(abi_frozen_sizes_c11 abi_frozen_sizes_cxx20 PROPERTIES LABELS "smoke;abi")

# ---- test plugins ------------------------------------------------------------
# The third-party C kernel, also built in tree so unit tests can drive it.
capmesh_add_plugin(example_sphere third_party_kernel/sphere_kernel.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/sphere")
target_link_libraries(example_sphere PRIVATE m capmesh_warnings)

# A second mesher, in plain C against the headers alone: a uv grid.
capmesh_add_plugin(grid_mesher grid_mesher/grid_mesher.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/grid")
target_link_libraries(grid_mesher PRIVATE m capmesh_warnings)

# ---- ABI evolution -------------------------------------------------------------
# The public headers as the next minor would make them: one kernel slot
# appended. The third-party kernel built against them must load on this host
# (sphere_newer_abi), and the registry built against them must load the 1.0
# kernel (abi_newer_host).
set(_newer_api "${CMAKE_CURRENT_BINARY_DIR}/abi_newer/include")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/api/capmesh/kernel.h" "${PROJECT_SOURCE_DIR}/api/capmesh/common.h")
file(REMOVE_RECURSE "${_newer_api}")
file(COPY "${PROJECT_SOURCE_DIR}/api/capmesh" DESTINATION "${_newer_api}")
file(READ "${PROJECT_SOURCE_DIR}/api/capmesh/kernel.h" _kernel_h)
set(_last_slot "    const void* (*get_extension)(const char* extension_id);\n};")
string(FIND "${_kernel_h}" "${_last_slot}" _at)
if(_at LESS 0)
  message(FATAL_ERROR "tests/CMakeLists.txt: the kernel table's last slot is no longer get_extension; update the ABI test")
endif()
string(REPLACE "${_last_slot}"
  "    const void* (*get_extension)(const char* extension_id);\n\n    /* --- ABI 1.1 (appended by the ABI test) --- */\n    int32_t (*appended_slot)(const capmesh_model* model);\n};"
  _kernel_h "${_kernel_h}")
file(WRITE "${_newer_api}/capmesh/kernel.h" "${_kernel_h}")
file(READ "${PROJECT_SOURCE_DIR}/api/capmesh/common.h" _common_h)
string(REPLACE "#define CAPMESH_ABI_MINOR 0" "#define CAPMESH_ABI_MINOR 1" _common_h "${_common_h}")
file(WRITE "${_newer_api}/capmesh/common.h" "${_common_h}")

capmesh_add_plugin(sphere_newer_abi third_party_kernel/sphere_kernel.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/sphere_newer_abi")
set_target_properties(sphere_newer_abi PROPERTIES OUTPUT_NAME example_sphere)
target_include_directories(sphere_newer_abi BEFORE PRIVATE "${_newer_api}")
target_compile_definitions(sphere_newer_abi PRIVATE CAPMESH_TEST_APPENDED_SLOT)
target_link_libraries(sphere_newer_abi PRIVATE m capmesh_warnings)

add_executable(abi_newer_host abi/newer_host.cpp "${PROJECT_SOURCE_DIR}/host/plugin_registry.cpp"
  "${PROJECT_SOURCE_DIR}/host/json_schema_check.cpp")
target_include_directories(abi_newer_host BEFORE PRIVATE "${_newer_api}" "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(abi_newer_host PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} capmesh_warnings)
add_test(NAME abi_older_plugin_on_newer_host
  COMMAND abi_newer_host "${TEST_PLUGIN_ROOT}/sphere" "${TEST_PLUGIN_ROOT}/sphere_newer_abi")
set_tests_properties(abi_older_plugin_on_newer_host PROPERTIES LABELS "smoke;abi")
add_dependencies(abi_newer_host example_sphere sphere_newer_abi)

# The same kernel broken one way per build, each in its own folder.
foreach(mutation NORMAL_SIGN LOOP_CLOCKWISE PCURVE_DIRECTION VERTEX BOUNDING_BOX)
  string(TOLOWER "${mutation}" _m)
  capmesh_add_plugin(sphere_${_m} third_party_kernel/sphere_kernel.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/sphere_${_m}")
  set_target_properties(sphere_${_m} PROPERTIES OUTPUT_NAME example_sphere)
  target_compile_definitions(sphere_${_m} PRIVATE MUTATE_${mutation})
  target_link_libraries(sphere_${_m} PRIVATE m capmesh_warnings)
endforeach()

# One source, one defect per build; each case in its own folder.
function(add_bad_plugin case file)
  capmesh_add_plugin(bad_${case}_${file} bad_plugins/bad_plugin.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/${case}")
  set_target_properties(bad_${case}_${file} PROPERTIES OUTPUT_NAME ${file})
  target_compile_definitions(bad_${case}_${file} PRIVATE ${ARGN})
endfunction()
add_bad_plugin(no_entry no_entry DEFECT_NO_ENTRY)
add_bad_plugin(future_abi future_abi DEFECT_FUTURE_ABI)
add_bad_plugin(null_descriptor_field null_id DEFECT_NULL_DESCRIPTOR_FIELD)
add_bad_plugin(null_plugin_slot null_deinit DEFECT_NULL_PLUGIN_SLOT)
add_bad_plugin(null_kernel_slot null_eval_face DEFECT_NULL_KERNEL_SLOT)
add_bad_plugin(init_fails init_fails DEFECT_INIT_FAILS)
add_bad_plugin(schema_keyword schema_keyword DEFECT_SCHEMA_KEYWORD)
add_bad_plugin(duplicate a_first PLUGIN_ID="org.capmesh.test.duplicate" PLUGIN_NAME="dup_first")
add_bad_plugin(duplicate b_second PLUGIN_ID="org.capmesh.test.duplicate" PLUGIN_NAME="dup_second")
file(WRITE "${TEST_PLUGIN_ROOT}/not_a_library/not_a_library.so" "this is a text file, not an ELF shared object\n")
# A folder with every broken case beside a good plugin: the good one still loads.
set(_mixed "${TEST_PLUGIN_ROOT}/mixed")
file(WRITE "${_mixed}/0_not_a_library.so" "not an ELF file\n")
capmesh_add_plugin(mixed_sphere third_party_kernel/sphere_kernel.c OUTPUT_DIRECTORY "${_mixed}")
target_link_libraries(mixed_sphere PRIVATE m)
add_bad_plugin(mixed 1_future_abi DEFECT_FUTURE_ABI)
add_bad_plugin(mixed 2_no_entry DEFECT_NO_ENTRY)

# The NURBS kernel with one face broken on purpose (partial failure, --isolate).
capmesh_add_plugin(faulty_kernel fault_plugins/faulty_kernel.cpp OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/faulty")
set_target_properties(faulty_kernel PROPERTIES OUTPUT_NAME faulty)
target_compile_definitions(faulty_kernel PRIVATE "NURBS_PLUGIN_PATH=\"$<TARGET_FILE:capmesh_nurbs>\"")
target_link_libraries(faulty_kernel PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} capmesh_warnings)
add_dependencies(faulty_kernel capmesh_nurbs)

# ---- Catch2 unit tests -------------------------------------------------------
add_executable(capmesh_tests
  catch_main.cpp
  unit/test_plugin_registry.cpp
  unit/test_json_schema_check.cpp
  unit/test_plugin_search_path.cpp
  unit/test_streamed_writing.cpp
  unit/test_singular_quality.cpp
  unit/test_sphere_kernel_contract.cpp
  unit/nurbs/test_knots_and_curves.cpp
  unit/nurbs/test_surfaces.cpp
  unit/nurbs/test_projection.cpp
  unit/nurbs/test_model_io.cpp
  unit/nurbs/test_nurbs_plugin.cpp
  unit/mesher/test_predicates.cpp
  unit/geom/test_quality.cpp
  unit/mesher/test_tri_mesh.cpp
  unit/mesher/test_initial_meshes.cpp
  unit/mesher/test_advancing_front.cpp
  unit/geom/test_singularity_detection.cpp
  unit/mesher/test_layer_stopping.cpp
  unit/mesher/test_size_field.cpp
  unit/mesher/test_surface_mesher.cpp
  unit/mesher/test_optimize_3d.cpp
  unit/mesher/test_edge_node_sliding.cpp)
target_link_libraries(capmesh_tests PRIVATE capmesh_host capmesh_nurbs_core capmesh_mesher Catch2::Catch2 capmesh_warnings)
target_include_directories(capmesh_tests PRIVATE "${PROJECT_SOURCE_DIR}/mesher")  # the mesher's private headers, unit-tested
target_compile_definitions(capmesh_tests PRIVATE
  CAPMESH_TEST_PLUGIN_ROOT="${TEST_PLUGIN_ROOT}"
  CAPMESH_BUNDLED_PLUGIN_DIR="${CAPMESH_PLUGIN_OUTPUT_DIR}"
  CAPMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(capmesh_tests example_sphere mixed_sphere capmesh_nurbs)
if(TARGET capmesh_occ)
  add_dependencies(capmesh_tests capmesh_occ)
endif()
foreach(t no_entry_no_entry future_abi_future_abi null_descriptor_field_null_id null_plugin_slot_null_deinit
          null_kernel_slot_null_eval_face init_fails_init_fails duplicate_a_first duplicate_b_second
          mixed_1_future_abi mixed_2_no_entry)
  add_dependencies(capmesh_tests bad_${t})
endforeach()
catch_discover_tests(capmesh_tests)
# CTest labels do not see Catch2 tags: one more entry runs the [smoke] cases
# under the "smoke" label, which the sanitizer preset selects.
add_test(NAME unit_smoke COMMAND capmesh_tests "[smoke]")
set_tests_properties(unit_smoke PROPERTIES LABELS "smoke")

# ---- CLI runs ------------------------------------------------------------------
function(add_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "JSON" "RC;STDOUT;STDERR;REJECT" "ARGS")
  # ctest would split a ;-list into separate arguments: join with "@@" instead.
  string(REPLACE ";" "@@" joined "$<TARGET_FILE:capmesh>;${arg_ARGS}")
  set(defs "-DCOMMAND=${joined}")
  if(DEFINED arg_RC)
    list(APPEND defs "-DEXPECT_RC=${arg_RC}")
  endif()
  foreach(k STDOUT STDERR REJECT)
    if(DEFINED arg_${k})
      set(var EXPECT_${k})
      if(k STREQUAL "REJECT")
        set(var REJECT_STDOUT)
      endif()
      list(APPEND defs "-D${var}=${arg_${k}}")
    endif()
  endforeach()
  if(arg_JSON)
    list(APPEND defs "-DJSON_CHECK=ON")
  endif()
  add_test(NAME ${name} COMMAND "${CMAKE_COMMAND}" ${defs} -P "${RUN_AND_MATCH}")
  set_tests_properties(${name} PROPERTIES LABELS "smoke;cli")
endfunction()

add_cli_test(cli_version ARGS --version STDOUT "^capmesh ${PROJECT_VERSION} \\(plugin ABI 1\\.0\\)")
add_cli_test(cli_help ARGS --help STDOUT "plugins.*mesh.*run")
add_cli_test(cli_unknown_option ARGS --no-such-option RC 2 STDERR "capmesh: .*no-such-option")
add_cli_test(picture_uv_cone ARGS picture-uv "${PROJECT_SOURCE_DIR}/examples/models/cone.json" --face 0
  -o "${CMAKE_BINARY_DIR}/tests/cone_uv.svg" STDOUT "cone_uv.svg: face 0, [0-9]+ triangles")
add_cli_test(picture_uv_bad_face ARGS picture-uv "${PROJECT_SOURCE_DIR}/examples/models/cone.json" --face 9
  -o "${CMAKE_BINARY_DIR}/tests/never.svg" RC 2 STDERR "cone.json: --face 9: the model has faces 0 to 0")
add_cli_test(picture_uv_not_svg ARGS picture-uv "${PROJECT_SOURCE_DIR}/examples/models/cone.json" --face 0
  -o "${CMAKE_BINARY_DIR}/tests/never.png" RC 2 STDERR "never.png: the parametric picture is written as .svg")
add_test(NAME mesh_pictures_png_and_svg COMMAND sh -c
  "$<TARGET_FILE:capmesh> mesh '${PROJECT_SOURCE_DIR}/examples/models/torus.json' -o '${CMAKE_BINARY_DIR}/tests/pic.msh' --picture '${CMAKE_BINARY_DIR}/tests/pic.png' --picture '${CMAKE_BINARY_DIR}/tests/pic.svg' && ${DEBIAN_PYTHON3} '${CMAKE_CURRENT_SOURCE_DIR}/cmake/png_check.py' '${CMAKE_BINARY_DIR}/tests/pic.png' && grep -q '<polygon' '${CMAKE_BINARY_DIR}/tests/pic.svg' && ${DEBIAN_PYTHON3} -c 'import sys, xml.dom.minidom as m; m.parse(sys.argv[1])' '${CMAKE_BINARY_DIR}/tests/pic.svg'")
set_tests_properties(mesh_pictures_png_and_svg PROPERTIES LABELS "cli")
add_cli_test(mesh_picture_bad_extension ARGS mesh "${PROJECT_SOURCE_DIR}/examples/models/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh"
  --picture "${CMAKE_BINARY_DIR}/tests/never.gif" RC 2 STDERR "never.gif: a picture is .svg or .png")
add_cli_test(cli_plugins_json JSON ARGS plugins --json)
add_cli_test(cli_plugins_mixed_folder_json JSON
  ARGS --no-default-plugins plugins --json --plugin-dir "${_mixed}"
  STDOUT "\"id\": \"org.example.sphere\".*\"rejected\".*0_not_a_library.so.*1_future_abi.so.*2_no_entry.so")

# Each bad plugin: the one-line reason, exit code 0, and the listing still printed.
function(add_bad_plugin_test case regex)
  add_cli_test(bad_plugin_${case} ARGS --no-default-plugins plugins --plugin-dir "${TEST_PLUGIN_ROOT}/${case}"
    STDOUT "rejected:\n  [^\n]*: ${regex}\n")
endfunction()
add_bad_plugin_test(not_a_library "not a loadable shared library \\([^)]*\\)")
add_bad_plugin_test(no_entry "no entry symbol 'capmesh_plugin_entry'")
add_bad_plugin_test(future_abi "built for ABI 99\\.0, newer than this host's ABI 1\\.0")
add_bad_plugin_test(null_descriptor_field "required descriptor field 'id' is NULL")
add_bad_plugin_test(null_plugin_slot "required slot 'deinit' is NULL")
add_bad_plugin_test(null_kernel_slot "required kernel slot 'eval_face' is NULL")
add_bad_plugin_test(init_fails "init failed with status 2: license server unreachable")
add_bad_plugin_test(duplicate "duplicate id 'org\\.capmesh\\.test\\.duplicate', already provided by [^\n]*a_first\\.so")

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

# ---- OpenCASCADE kernel, inspect and check-kernel --------------------------------
set(GEOMETRY_CORPUS "${PROJECT_SOURCE_DIR}/../shared/geometry")
if(CAPMESH_WITH_OCC)
  find_package(OpenCASCADE REQUIRED)
  add_executable(capmesh_occ_tests catch_main.cpp unit/occ/test_occ_reference_counts.cpp unit/occ/test_occ_kernel.cpp)
  target_include_directories(capmesh_occ_tests SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
  target_link_libraries(capmesh_occ_tests PRIVATE capmesh_host Catch2::Catch2 capmesh_warnings
    TKernel TKMath TKBRep TKG3d TKShHealing TKXSBase TKSTEP TKIGES)
  target_compile_definitions(capmesh_occ_tests PRIVATE
    CAPMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CAPMESH_EXE="$<TARGET_FILE:capmesh>"
    CAPMESH_BUNDLED_PLUGIN_DIR="${CAPMESH_PLUGIN_OUTPUT_DIR}")
  add_dependencies(capmesh_occ_tests capmesh capmesh_occ)
  catch_discover_tests(capmesh_occ_tests)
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
  if(NOT _corpus)
    add_test(NAME geometry_corpus_present COMMAND "${CMAKE_COMMAND}" -E echo
      "the geometry corpus is missing: expected CAD files in ${GEOMETRY_CORPUS}")
    set_tests_properties(geometry_corpus_present PROPERTIES WILL_FAIL ON)
  endif()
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

# ---- capmesh mesh ------------------------------------------------------------------
set(_models "${PROJECT_SOURCE_DIR}/examples/models")
add_cli_test(mesh_torus_closed ARGS mesh "${_models}/torus.json" -o "${CMAKE_BINARY_DIR}/tests/torus.msh"
  STDOUT "torus.msh: [0-9]+ triangles.* 0 inverted, 0 open edges")
add_cli_test(mesh_sphere_closed ARGS mesh "${_models}/sphere.json" -o "${CMAKE_BINARY_DIR}/tests/sphere.msh" --threads 2
  STDOUT "sphere.msh: [0-9]+ triangles.* 0 inverted, 0 open edges")
add_cli_test(mesh_plane_with_hole ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/plane.msh" --size 0.05
  STDOUT "plane.msh: [0-9]+ triangles.* 0 inverted")
add_cli_test(mesh_front_order_shortest ARGS mesh "${_models}/torus.json" -o "${CMAKE_BINARY_DIR}/tests/torus_shortest.msh"
  --param front_order=shortest STDOUT "torus_shortest.msh: [0-9]+ triangles.* 0 inverted, 0 open edges")
add_cli_test(mesh_refined_delaunay ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/plane_rd.msh"
  --param algorithm=refined-delaunay STDOUT "plane_rd.msh: [0-9]+ triangles.* 0 inverted")
add_cli_test(mesh_bad_front_order ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh"
  --param front_order=sideways RC 2
  STDERR "capmesh: mesh: mesher parameter /front_order: must be one of \"layers\", \"shortest\", not \"sideways\"")
add_cli_test(mesh_bad_param_syntax ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh"
  --param gradation RC 2 STDERR "--param gradation: expected KEY=VALUE")
add_cli_test(mesh_unknown_mesher ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh" --mesher nope
  RC 3 STDERR "capmesh: mesh: no mesher plugin 'nope' is loaded")
add_cli_test(mesh_refuses_to_overwrite_input ARGS mesh "${_models}/plane.json" -o "${_models}/plane.json" --format obj
  RC 2 STDERR "capmesh: mesh: the output .*plane.json is the input model")
add_cli_test(mesh_bad_model ARGS mesh "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_models/12_missing_vertex.json"
  -o "${CMAKE_BINARY_DIR}/tests/never.msh" RC 2 STDERR "/edges/1/vertices/1: vertex 9 does not exist")
if(CAPMESH_WITH_OCC)
  add_cli_test(mesh_occ_box ARGS mesh "${CMAKE_CURRENT_SOURCE_DIR}/data/box.step" -o "${CMAKE_BINARY_DIR}/tests/box.msh"
    STDOUT "box.msh: [0-9]+ triangles.* 0 inverted, 0 open edges")
endif()

find_program(GMSH_EXECUTABLE gmsh)

# ---- jobs: the examples run and open in gmsh, every job matches the schema, bad jobs fail well ----
# The examples run in a copy of the tree, so their outputs stay out of the sources.
set(_tree "${CMAKE_BINARY_DIR}/tests/tree")
file(COPY "${PROJECT_SOURCE_DIR}/examples" DESTINATION "${_tree}" PATTERN ".gitignore" EXCLUDE)
file(COPY "${CMAKE_CURRENT_SOURCE_DIR}/data/box.step" DESTINATION "${_tree}/tests/data")
file(GLOB _jobs "${PROJECT_SOURCE_DIR}/examples/jobs/*.job.json")
file(GLOB _singular_jobs "${PROJECT_SOURCE_DIR}/examples/singularities/*.job.json")
foreach(job IN LISTS _jobs)
  get_filename_component(name "${job}" NAME)
  add_test(NAME job_example_${name}
    COMMAND "${CMAKE_COMMAND}" -DCAPMESH=$<TARGET_FILE:capmesh> -DJOB=${_tree}/examples/jobs/${name}
            -DGMSH=${GMSH_EXECUTABLE} -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_example_job.cmake")
  set_tests_properties(job_example_${name} PROPERTIES LABELS "smoke;cli;jobs")
  # Every output counts: meshes, the report and pictures.
  file(READ "${job}" _job_text)
  string(JSON _outputs LENGTH "${_job_text}" outputs)
  add_cli_test(job_validate_${name} ARGS validate "${job}" STDOUT "${name}: valid \\(${_outputs} outputs?\\)")
endforeach()
add_test(NAME job_examples_match_schema
  COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_json.py"
          "${PROJECT_SOURCE_DIR}/schemas/job.schema.json" ${_jobs})
set_tests_properties(job_examples_match_schema PROPERTIES LABELS "smoke;jobs")
# The reports the example jobs write match schemas/report.schema.json.
add_test(NAME job_reports_match_schema
  COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_json.py"
          "${PROJECT_SOURCE_DIR}/schemas/report.schema.json"
          "${_tree}/examples/jobs/fighter.report.json" "${_tree}/examples/jobs/torus.report.json"
          "${_tree}/examples/jobs/box.report.json")
set_tests_properties(job_reports_match_schema PROPERTIES LABELS "smoke;jobs"
  DEPENDS "job_example_fighter.job.json;job_example_torus_sizes.job.json;job_example_box_step.job.json")
# The singularity cases of the paper (examples/singularities/), each run with
# and without layers and held, around every singular point, to the row of
# tests/data/singular_thresholds.tsv. The OpenCASCADE cases read
# ../shared/geometry through a link beside the copied tree.
file(COPY "${PROJECT_SOURCE_DIR}/examples/singularities" DESTINATION "${_tree}/examples" PATTERN ".gitignore" EXCLUDE)
if(EXISTS "${PROJECT_SOURCE_DIR}/../shared")
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/../shared" "${CMAKE_BINARY_DIR}/tests/shared" SYMBOLIC)
endif()
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/data/singular_thresholds.tsv" _singular_rows REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/singular_thresholds.tsv")
foreach(row IN LISTS _singular_rows)
  string(REPLACE "\t" ";" fields "${row}")
  list(GET fields 0 job)
  list(GET fields 1 angle)
  list(GET fields 2 gamma)
  list(GET fields 3 close)
  list(GET fields 4 inverted)
  list(GET fields 5 layers)
  add_test(NAME singular_${job}
    COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/singular_case.py" $<TARGET_FILE:capmesh>
            "${_tree}/examples/singularities/${job}" ${angle} ${gamma} ${close} ${inverted} ${layers})
  set_tests_properties(singular_${job} PROPERTIES LABELS "singular" TIMEOUT 1800)
  if(job MATCHES "^occ_" AND NOT EXISTS "${GEOMETRY_CORPUS}")
    set_tests_properties(singular_${job} PROPERTIES ENVIRONMENT "CAPMESH_MISSING=${GEOMETRY_CORPUS}")
  endif()
endforeach()
add_test(NAME singular_jobs_match_schema
  COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_json.py"
          "${PROJECT_SOURCE_DIR}/schemas/job.schema.json" ${_singular_jobs})
set_tests_properties(singular_jobs_match_schema PROPERTIES LABELS "smoke;jobs")

# Jobs that break the schema itself are rejected by Python's jsonschema too.
set(_bad_jobs "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_jobs")
foreach(name 01_unknown_key 02_wrong_type 05_bad_size 06_negative_threads 09_no_outputs 13_unknown_format 17_bad_box
             18_wrong_version 22_missing_model_key)
  add_test(NAME job_schema_rejects_${name}
    COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_json.py"
            "${PROJECT_SOURCE_DIR}/schemas/job.schema.json" "${_bad_jobs}/${name}.json")
  set_tests_properties(job_schema_rejects_${name} PROPERTIES WILL_FAIL ON LABELS "jobs")
endforeach()
file(STRINGS "${_bad_jobs}/expected.tsv" _rows REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_bad_jobs}/expected.tsv")
foreach(row IN LISTS _rows)
  string(REPLACE "\t" ";" row "${row}")
  list(GET row 0 file)
  list(GET row 1 rc)
  list(GET row 2 says)
  add_cli_test(job_bad_${file} ARGS validate "${_bad_jobs}/${file}" RC ${rc}
    STDERR "^capmesh: [^\n]*${file}: ${says}[^\n]*\n$")
endforeach()
# run refuses the same jobs the same way, and writes nothing.
foreach(case "04_unknown_mesher.json;3" "07_missing_output_folder.json;2" "11_bad_mesher_parameter.json;2")
  list(GET case 0 file)
  list(GET case 1 rc)
  add_cli_test(job_run_bad_${file} ARGS run "${_bad_jobs}/${file}" RC ${rc} STDERR "^capmesh: [^\n]*${file}: /")
endforeach()
add_test(NAME job_failures_write_nothing COMMAND sh -c "! ls '${_bad_jobs}'/*.msh 2>/dev/null | grep -q .")
set_tests_properties(job_failures_write_nothing PROPERTIES LABELS "jobs" DEPENDS "job_run_bad_04_unknown_mesher.json")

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

# ---- threads: the same mesh and report ------------------------------------------
add_test(NAME mesh_report_independent_of_threads COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/cmake/threads_report.py"
  $<TARGET_FILE:capmesh> "${_models}/fighter.json" "${CMAKE_BINARY_DIR}/tests/threads")
set_tests_properties(mesh_report_independent_of_threads PROPERTIES LABELS "smoke;cli;threads")

# ---- the benchmark's tools ---------------------------------------------------
if(CAPMESH_WITH_OCC)
  add_test(NAME bench_tools COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/cmake/bench_tools.sh"
    "$<TARGET_FILE_DIR:capmesh>" "${_models}" "${CMAKE_BINARY_DIR}/tests/bench")
  set_tests_properties(bench_tools PROPERTIES LABELS "cli;bench")
endif()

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
  # The same run inside a pseudo-terminal draws the progress bar.
  add_test(NAME mesh_progress_bar_on_a_terminal
    COMMAND "${SCRIPT_EXECUTABLE}" -qec "$<TARGET_FILE:capmesh> mesh ${_models}/sphere.json --size 0.02 -o ${CMAKE_BINARY_DIR}/tests/sphere_pty.msh" /dev/null)
  set_tests_properties(mesh_progress_bar_on_a_terminal PROPERTIES LABELS "cli"
    PASS_REGULAR_EXPRESSION "meshing faces +[0-9]+% \\[#")
endif()

# ---- every output format, read back by an independent reader -------------------
foreach(format msh41 msh41-binary msh22 vtu stl stl-ascii obj)
  add_test(NAME mesh_read_back_${format}
    COMMAND "${CMAKE_COMMAND}" -DCAPMESH=$<TARGET_FILE:capmesh> -DMODEL=${_models}/fighter.json
            -DOUT=${CMAKE_BINARY_DIR}/tests/fighter_${format}.out -DFORMAT=${format} -DGMSH=${GMSH_EXECUTABLE}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/mesh_read_back.cmake")
  set_tests_properties(mesh_read_back_${format} PROPERTIES LABELS "cli;writers")
endforeach()
if(CAPMESH_WITH_OCC)
  add_test(NAME mesh_read_back_msh41_binary_corpus
    COMMAND "${CMAKE_COMMAND}" -DCAPMESH=$<TARGET_FILE:capmesh> -DMODEL=${GEOMETRY_CORPUS}/gmsh__Torus_1.brep
            -DOUT=${CMAKE_BINARY_DIR}/tests/torus_1.msh -DFORMAT=msh41-binary -DGMSH=${GMSH_EXECUTABLE}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/mesh_read_back.cmake")
  set_tests_properties(mesh_read_back_msh41_binary_corpus PROPERTIES LABELS "cli;writers")
endif()
# Every numeric option refuses what means nothing, naming the option and the
# value, before any work (exit 2).
set(_never "${CMAKE_BINARY_DIR}/tests/never.msh")
foreach(option size min-size max-size max-triangles time-limit)
  foreach(value 0 -1 nan inf 1e999)
    string(MAKE_C_IDENTIFIER "${option}_${value}" _id)
    set(_expect "--${option}: must be ")
    add_cli_test(option_${_id} ARGS mesh "${_models}/plane.json" -o "${_never}" --${option} ${value} RC 2 STDERR "${_expect}")
  endforeach()
endforeach()
foreach(value 0.5 0 nan inf)
  string(MAKE_C_IDENTIFIER "gradation_${value}" _id)
  add_cli_test(option_${_id} ARGS mesh "${_models}/plane.json" -o "${_never}" --gradation ${value} RC 2 STDERR "--gradation: must be ")
endforeach()
foreach(value 0 -2 nan 1.5 2000)
  string(MAKE_C_IDENTIFIER "threads_${value}" _id)
  add_cli_test(option_${_id} ARGS mesh "${_models}/plane.json" -o "${_never}" --threads ${value} RC 2 STDERR "--threads: must be ")
endforeach()
add_cli_test(option_min_size_over_max_size ARGS mesh "${_models}/plane.json" -o "${_never}" --min-size 2 --max-size 1
  RC 2 STDERR "--min-size 2 is larger than --max-size 1")
add_cli_test(option_zoom_radius_0 ARGS mesh "${_models}/plane.json" -o "${_never}" --picture "${CMAKE_BINARY_DIR}/tests/never.svg"
  --zoom 0,0,0,0 RC 2 STDERR "--zoom: expected X,Y,Z,R \\(a centre and a positive radius\\)")
add_cli_test(option_zoom_nan ARGS mesh "${_models}/plane.json" -o "${_never}" --picture "${CMAKE_BINARY_DIR}/tests/never.svg"
  --zoom 0,nan,0,1 RC 2 STDERR "--zoom: must be a finite number, not 'nan'")
add_cli_test(option_picture_uv_size_0 ARGS picture-uv "${_models}/cone.json" --face 0 -o "${CMAKE_BINARY_DIR}/tests/never.svg"
  --size 0 RC 2 STDERR "--size: must be greater than 0, not 0")
add_cli_test(option_picture_uv_window_inf ARGS picture-uv "${_models}/cone.json" --face 0 -o "${CMAKE_BINARY_DIR}/tests/never.svg"
  --window 0,inf,0,1 RC 2 STDERR "--window: must be a finite number, not 'inf'")
add_cli_test(option_size_given_twice ARGS mesh "${_models}/plane.json" -o "${_never}" --size 1 --param size=2
  RC 2 STDERR "the parameter size is given twice")

add_cli_test(mesh_unknown_format ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh" --format ply
  RC 2 STDERR "--format ply: unknown format \\(known: msh41, msh41-binary, msh22, vtu, stl, stl-ascii, obj\\)")
add_cli_test(mesh_unknown_extension ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.ply"
  RC 2 STDERR "never.ply: cannot tell the format from the extension")
add_cli_test(mesh_missing_output_folder ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/no/such/dir/out.msh"
  RC 2 STDERR "out.msh: the output folder does not exist")

# ---- quality at 1/50 of the diagonal, per model (tests/data/mesh_thresholds.tsv) ----
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/data/mesh_thresholds.tsv" _rows REGEX "^[^#]")
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/data/corpus_known.tsv" _known_rows REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/mesh_thresholds.tsv"
             "${CMAKE_CURRENT_SOURCE_DIR}/data/corpus_known.tsv")
foreach(row IN LISTS _rows)
  string(REPLACE "\t" ";" row "${row}")
  list(GET row 0 _file)
  list(SUBLIST row 1 2 _limits)
  string(MAKE_C_IDENTIFIER "${_file}" _id)
  set(_limits_${_id} ${_limits})
endforeach()
foreach(row IN LISTS _known_rows)
  string(FIND "${row}" "\t" _tab)
  string(SUBSTRING "${row}" 0 ${_tab} _file)
  math(EXPR _tab "${_tab} + 1")
  string(SUBSTRING "${row}" ${_tab} -1 _reason)
  string(MAKE_C_IDENTIFIER "${_file}" _id)
  set(_known_${_id} "${_reason}")
endforeach()
function(add_threshold_test file)
  cmake_parse_arguments(T "SINGULAR" "" "" ${ARGN})
  get_filename_component(name "${file}" NAME)
  string(MAKE_C_IDENTIFIER "${name}" id)
  if(DEFINED _limits_${id})
    set(limits ${_limits_${id}})
  else()
    set(limits ${_limits_default})
  endif()
  list(GET limits 0 gamma)
  list(GET limits 1 band)
  add_test(NAME mesh_quality_${name}
    COMMAND "${CMAKE_COMMAND}" -DCAPMESH=$<TARGET_FILE:capmesh> -DMODEL=${file}
            -DOUT=${CMAKE_BINARY_DIR}/tests/quality -DGAMMA=${gamma} -DBAND=${band} -DSINGULAR=${T_SINGULAR}
            "-DKNOWN=${_known_${id}}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/mesh_meets_thresholds.cmake")
  set_tests_properties(mesh_quality_${name} PROPERTIES LABELS "quality;cli")
endfunction()
if(CAPMESH_WITH_OCC)
  foreach(file IN LISTS _corpus)
    add_threshold_test("${file}")
  endforeach()
endif()
foreach(name cylinder torus plane)
  add_threshold_test("${_models}/${name}.json")
endforeach()
foreach(name cone sphere octant triangle blade fighter)
  add_threshold_test("${_models}/${name}.json" SINGULAR)
endforeach()

# ---- the verdict of every corpus run, against a second evaluator -------------
set(GEOMETRY_WIDE "${PROJECT_SOURCE_DIR}/../shared/geometry-wide")
if(CAPMESH_WITH_OCC)
  set(_verdict_files "")
  foreach(dir "${GEOMETRY_CORPUS}" "${GEOMETRY_WIDE}")
    file(GLOB _files "${dir}/*.brep" "${dir}/*.stp" "${dir}/*.step" "${dir}/*.igs" "${dir}/*.iges")
    list(APPEND _verdict_files ${_files})
  endforeach()
  foreach(file IN LISTS _verdict_files)
    get_filename_component(name "${file}" NAME)
    add_test(NAME verdict_${name}
      COMMAND "${DEBIAN_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/corpus_verdict.py" $<TARGET_FILE:capmesh>
              $<TARGET_FILE:capmesh-bench-eval> "${file}" "${CMAKE_BINARY_DIR}/tests/verdict")
    set_tests_properties(verdict_${name} PROPERTIES LABELS "corpus" SKIP_RETURN_CODE 77 TIMEOUT 1800)
  endforeach()
endif()

# ---- a second mesher, and meshes wrong in known ways ------------------------
add_test(NAME grid_mesher_through_the_host
  COMMAND "${DEBIAN_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/grid_mesher.py" $<TARGET_FILE:capmesh>
          "${TEST_PLUGIN_ROOT}/grid" "${_models}" "${CMAKE_BINARY_DIR}/tests/grid")
set_tests_properties(grid_mesher_through_the_host PROPERTIES LABELS "smoke;cli")

# ---- the promise to third parties ---------------------------------------------
add_test(NAME third_party_plugin_out_of_tree
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/third_party_kernel
          -DWORK_DIR=${CMAKE_BINARY_DIR}/tests/out_of_tree
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/out_of_tree_plugin.cmake")
set_tests_properties(third_party_plugin_out_of_tree PROPERTIES TIMEOUT 600 LABELS "slow")

# ---- fuzz targets, replayed over their corpus ----------------------------------
add_subdirectory(fuzz)
