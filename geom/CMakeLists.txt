# The geometry library shared by the host, the mesher and the benchmark: the
# C++ view of the kernel ABI, triangle quality, corner angles, singularity
# detection and the checks a mesh is judged by. It knows no mesher.
add_library(capmesh_geom STATIC
  kernel_view.cpp
  corner_angles.cpp
  singularity_detection.cpp
  surface_facing.cpp
  model_edges.cpp
  face_area.cpp
  face_domain.cpp
  self_intersections.cpp
  mesh_judge.cpp)
target_include_directories(capmesh_geom PUBLIC "${PROJECT_SOURCE_DIR}")
# CGAL (header-only, with GMP for its exact predicates) for the crossing test.
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(capmesh_geom PUBLIC capmesh_api PRIVATE CGAL::CGAL Threads::Threads capmesh_warnings)
