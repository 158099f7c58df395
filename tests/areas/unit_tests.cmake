# ---- Catch2 unit tests -------------------------------------------------------
add_executable(capmesh_tests
  catch_main.cpp
  unit/test_plugin_registry.cpp
  unit/test_json_schema_check.cpp
  unit/test_plugin_search_path.cpp
  unit/test_streamed_writing.cpp
  unit/test_singular_quality.cpp
  unit/test_kernel_call_counter.cpp
  unit/test_sphere_kernel_contract.cpp
  unit/nurbs/test_knots_and_curves.cpp
  unit/nurbs/test_surfaces.cpp
  unit/nurbs/test_projection.cpp
  unit/nurbs/test_surface_cut.cpp
  unit/nurbs/test_model_io.cpp
  unit/nurbs/test_nurbs_plugin.cpp
  unit/mesher/test_predicates.cpp
  unit/geom/test_quality.cpp
  unit/geom/test_corner_angles.cpp
  unit/geom/test_mesh_judge_width.cpp
  unit/mesher/test_tri_mesh.cpp
  unit/mesher/test_initial_meshes.cpp
  unit/mesher/test_advancing_front.cpp
  unit/geom/test_singularity_detection.cpp
  unit/mesher/test_layer_stopping.cpp
  unit/mesher/test_boundary_untangling.cpp
  unit/mesher/test_feature_size.cpp
  unit/mesher/test_surface_ridges.cpp
  unit/mesher/test_size_field.cpp
  unit/mesher/test_surface_mesher.cpp
  unit/mesher/test_optimize_3d.cpp
  unit/mesher/test_model_optimizer.cpp)
target_link_libraries(capmesh_tests PRIVATE capmesh_host capmesh_nurbs_abi capmesh_mesher Catch2::Catch2 capmesh_warnings)
target_include_directories(capmesh_tests PRIVATE "${PROJECT_SOURCE_DIR}/mesher"  # the mesher's private headers, unit-tested
  "${CMAKE_CURRENT_SOURCE_DIR}/unit")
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
# A case that needs the shared corpus and finds none says "SKIPPED: ..."
# (unit/shared_corpus.h) and is counted as skipped.
catch_discover_tests(capmesh_tests PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: needs ")
# CTest labels do not see Catch2 tags: one more entry runs the [smoke] cases
# under the "smoke" label, which the sanitizer preset selects.
add_test(NAME unit_smoke COMMAND capmesh_tests "[smoke]")
set_tests_properties(unit_smoke PROPERTIES LABELS "smoke")
# libcapmesh, linked alone as a user links it (the unit tests above link the
# host's static library, which would be in twice).
add_executable(capmesh_api_tests catch_main.cpp unit/test_host_api.cpp)
target_link_libraries(capmesh_api_tests PRIVATE capmesh_library Catch2::Catch2 nlohmann_json::nlohmann_json capmesh_warnings)
target_compile_definitions(capmesh_api_tests PRIVATE CAPMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(capmesh_api_tests capmesh_afront capmesh_nurbs)
catch_discover_tests(capmesh_api_tests)
add_test(NAME api_smoke COMMAND capmesh_api_tests "[smoke]")
set_tests_properties(api_smoke PROPERTIES LABELS "smoke")
