# The advancing-front surface mesher: a C++ library over the kernel C ABI,
# with no plugin ABI inside (plugins/afront wraps it).
add_library(capmesh_mesher STATIC
  check.cpp
  predicates.cpp
  tri_mesh.cpp
  mesh_checker.cpp
  constrained_triangulation.cpp
  parametric_refinement.cpp
  size_field.cpp
  gradation.cpp
  cusps.cpp
  feature_size.cpp
  edge_discretization.cpp
  face_boundary.cpp
  boundary_untangling.cpp
  initial_mesh.cpp
  optimize_3d.cpp
  surface_ridges.cpp
  advancing_front.cpp
  singular_layers.cpp
  singular_layer_builder.cpp
  shared_chords.cpp
  model_optimizer.cpp
  surface_mesher.cpp)
# The public surface is include/afront/afront.h; the rest is private (the unit
# tests name the private folder themselves).
target_include_directories(capmesh_mesher PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include" PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Boost.Geometry's R-tree (header-only) indexes the front's vertices.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(capmesh_mesher PUBLIC capmesh_api capmesh_geom PRIVATE Eigen3::Eigen Boost::headers capmesh_warnings)
