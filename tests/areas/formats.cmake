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
  set_tests_properties(mesh_read_back_msh41_binary_corpus PROPERTIES LABELS "cli;writers" SKIP_REGULAR_EXPRESSION "SKIPPED: needs ")
endif()
# ... and by the readers users have: meshio for every format, Gmsh's Python
# API for the MSH files, parametric coordinates or not.
foreach(case "fighter;${_models}/fighter.json" "torus;${_models}/torus.json")
  list(GET case 0 _name)
  list(GET case 1 _model)
  add_test(NAME mesh_read_back_meshio_gmsh_api_${_name}
    COMMAND "${DEBIAN_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/read_back_with_meshio.py" $<TARGET_FILE:capmesh>
            "${_model}" "${CMAKE_BINARY_DIR}/tests/meshio_${_name}")
  set_tests_properties(mesh_read_back_meshio_gmsh_api_${_name} PROPERTIES LABELS "cli;writers")
endforeach()
add_cli_test(mesh_msh_parametric_only_msh41 ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.vtu"
  --msh-parametric RC 2 STDERR "--msh-parametric: only MSH 4.1 carries parametric coordinates, not vtu")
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
# Sizes go in the standard block (--size, sizes.global), not as a mesher parameter.
add_cli_test(option_size_as_mesher_parameter ARGS mesh "${_models}/plane.json" -o "${_never}" --param size=2
  RC 2 STDERR "mesher parameter /size: unknown key \"size\"")

add_cli_test(mesh_unknown_format ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh" --format ply
  RC 2 STDERR "--format ply: unknown format \\(known: msh41, msh41-binary, msh22, vtu, stl, stl-ascii, obj\\)")
add_cli_test(mesh_unknown_extension ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/never.ply"
  RC 2 STDERR "never.ply: cannot tell the format from the extension")
add_cli_test(mesh_missing_output_folder ARGS mesh "${_models}/plane.json" -o "${CMAKE_BINARY_DIR}/tests/no/such/dir/out.msh"
  RC 2 STDERR "out.msh: the output folder does not exist")
