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

add_cli_test(cli_version ARGS --version STDOUT "^capmesh ${PROJECT_VERSION} \\(plugin ABI 1\\.[0-9]+\\)")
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
add_bad_plugin_test(future_abi "built for ABI 99\\.0, newer than this host's ABI 1\\.[0-9]+")
add_bad_plugin_test(null_descriptor_field "required descriptor field 'id' is NULL")
add_bad_plugin_test(null_plugin_slot "required slot 'deinit' is NULL")
add_bad_plugin_test(null_kernel_slot "required kernel slot 'eval_face' is NULL")
add_bad_plugin_test(init_fails "init failed with status 2: license server unreachable")
add_bad_plugin_test(duplicate "duplicate id 'org\\.capmesh\\.test\\.duplicate', already provided by [^\n]*a_first\\.so")
