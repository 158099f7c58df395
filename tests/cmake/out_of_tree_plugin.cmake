# Proves the promise to third parties: install capmesh into a fresh prefix,
# build tests/third_party_kernel against the *installed* package with
# find_package(capmesh), then have the installed capmesh load the result.
# -DBUILD_DIR=<capmesh build> -DSOURCE_DIR=<tests/third_party_kernel> -DWORK_DIR=<scratch>
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G Ninja
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
if(NOT EXISTS "${WORK_DIR}/build/plugins/example_sphere.so")
  message(FATAL_ERROR "the out-of-tree plugin was not built")
endif()
# The plugin exports its entry point and nothing else.
execute_process(COMMAND nm -D --defined-only "${WORK_DIR}/build/plugins/example_sphere.so" OUTPUT_VARIABLE symbols)
if(NOT symbols MATCHES "capmesh_plugin_entry" OR symbols MATCHES "sphere_eval_face")
  message(FATAL_ERROR "unexpected exported symbols:\n${symbols}")
endif()
run("${prefix}/bin/capmesh" --no-default-plugins plugins --json --plugin-dir "${WORK_DIR}/build/plugins")
string(JSON count LENGTH "${last_out}" plugins)
string(JSON id GET "${last_out}" plugins 0 id)
string(JSON rejected LENGTH "${last_out}" rejected)
if(NOT count EQUAL 1 OR NOT id STREQUAL "org.example.sphere" OR NOT rejected EQUAL 0)
  message(FATAL_ERROR "the installed capmesh did not load the out-of-tree plugin:\n${last_out}")
endif()
# A program built against the installed library (capmesh::capmesh) meshes
# with the installed plugins, and reports errors with their exit codes.
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/../third_party_app" -B "${WORK_DIR}/app" -G Ninja
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/app")
run("${WORK_DIR}/app/mesh_one" "${SOURCE_DIR}/../../examples/models/cone.json" "${WORK_DIR}/app/cone.msh")
if(NOT last_out MATCHES "^[0-9]+ triangles" OR NOT EXISTS "${WORK_DIR}/app/cone.msh")
  message(FATAL_ERROR "the program on the installed library did not mesh:\n${last_out}")
endif()
execute_process(COMMAND "${WORK_DIR}/app/mesh_one" "${WORK_DIR}/no-such.json" "${WORK_DIR}/app/x.msh"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no-such.json: no such file")
  message(FATAL_ERROR "a missing model: exit ${rc}, '${err}'")
endif()
# The installed Python module, when built, imports from the prefix and
# finds the plugins installed beside it.
if(EXISTS "${prefix}/lib/python3/dist-packages/capmesh/__init__.py")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${prefix}/lib/python3/dist-packages" /usr/bin/python3 -c "import capmesh, json; print(json.dumps([p['path'] for p in capmesh.plugins()['plugins']]))"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "${prefix}/")
    message(FATAL_ERROR "the installed Python module did not load the installed plugins (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "installed Python module: ${out}")
endif()
# The installed capmesh also finds its bundled plugins with no environment variable.
run("${prefix}/bin/capmesh" plugins --json)
message(STATUS "out-of-tree plugin loaded by the installed capmesh:\n${last_out}")
