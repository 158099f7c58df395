# The benchmark's tools: one evaluator that measures every tool's mesh the
# same way, and (with OpenCASCADE) an exporter of NURBS models to STEP so that
# Gmsh and capmesh mesh the same geometry. The benchmark itself is
# bench/run_bench.py.
find_package(CLI11 2 REQUIRED)
add_executable(capmesh-bench-eval eval_main.cpp mesh_eval.cpp msh_reader.cpp)
target_link_libraries(capmesh-bench-eval PRIVATE capmesh_host capmesh_geom CLI11::CLI11 capmesh_warnings)

if(CAPMESH_WITH_OCC)
  find_package(OpenCASCADE REQUIRED)
  add_executable(nurbs-to-step nurbs_to_step.cpp)
  target_include_directories(nurbs-to-step SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
  target_link_libraries(nurbs-to-step PRIVATE capmesh_nurbs_core capmesh_warnings
    TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKXSBase TKSTEP TKSTEPBase)
  # ns per evaluation with derivatives: ours against GeomAdaptor_Surface.
  add_executable(eval-speed eval_speed.cpp)
  target_include_directories(eval-speed SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
  target_link_libraries(eval-speed PRIVATE capmesh_nurbs_core CLI11::CLI11 capmesh_warnings TKernel TKMath TKG3d TKGeomBase)
endif()
