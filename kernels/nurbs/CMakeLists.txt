# The analytic NURBS kernel: its surface evaluator (also the OpenCASCADE
# kernel's for B-spline faces), a core library (tested directly) and the
# plugin that wraps it in the C ABI.
add_library(capmesh_nurbs_eval STATIC
  src/knots.cpp
  src/basis_functions.cpp
  src/nurbs_surface.cpp
  src/surface_evaluation.cpp)
target_include_directories(capmesh_nurbs_eval PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}/../common")
target_link_libraries(capmesh_nurbs_eval PRIVATE capmesh_warnings)

add_library(capmesh_nurbs_core STATIC
  src/nurbs_curve.cpp
  src/projection.cpp
  src/model.cpp
  src/model_io.cpp
  src/model_builder.cpp
  src/primitives.cpp
  src/curve_fit.cpp
  src/surface_cut.cpp)
# Every surface and curve evaluation runs through these two: their fixed-size
# loops are vectorized and unrolled at -O3, which -O2 leaves scalar (the
# instructions of bench/eval-speed's NURBS side: 410 M at -O2, 270 M).
set_source_files_properties(src/basis_functions.cpp src/surface_evaluation.cpp PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
target_include_directories(capmesh_nurbs_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}/../common")
target_link_libraries(capmesh_nurbs_core PUBLIC capmesh_api capmesh_nurbs_eval)
target_link_libraries(capmesh_nurbs_core PUBLIC nlohmann_json::nlohmann_json PRIVATE capmesh_warnings)

# The C tables, a static library: the plugin links it, and so do the unit
# tests that call the kernel without loading a plugin.
add_library(capmesh_nurbs_abi STATIC src/nurbs_abi.cpp)
target_link_libraries(capmesh_nurbs_abi PUBLIC capmesh_nurbs_core PRIVATE capmesh_warnings)
set_target_properties(capmesh_nurbs_abi PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

capmesh_add_plugin(capmesh_nurbs src/nurbs_plugin.cpp OUTPUT_DIRECTORY "${CAPMESH_PLUGIN_OUTPUT_DIR}")
set_target_properties(capmesh_nurbs PROPERTIES OUTPUT_NAME nurbs)
target_link_libraries(capmesh_nurbs PRIVATE capmesh_nurbs_abi capmesh_warnings)
install(TARGETS capmesh_nurbs LIBRARY DESTINATION "${CAPMESH_PLUGIN_INSTALL_DIR}")
