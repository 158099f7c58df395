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
# A dotted key sets one member of an object parameter; a wrong member is named.
add_cli_test(mesh_param_dotted_key ARGS mesh "${_models}/cone.json" -o "${CMAKE_BINARY_DIR}/tests/cone_nolayers.msh"
  --param singularities.layers=false --param singularities.max_layers=5 STDOUT "cone_nolayers.msh: [0-9]+ triangles.* 0 inverted")
add_cli_test(mesh_param_dotted_key_unknown ARGS mesh "${_models}/cone.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh"
  --param singularities.rings=3 RC 2 STDERR "mesher parameter /singularities/rings: unknown key")
add_cli_test(mesh_param_dotted_key_not_object ARGS mesh "${_models}/cone.json" -o "${CMAKE_BINARY_DIR}/tests/never.msh"
  --param front_order=layers --param front_order.x=1 RC 2 STDERR "--param front_order.x=1: 'front_order' is not an object")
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
