# ---- test plugins ------------------------------------------------------------
# The third-party C kernel, also built in tree so unit tests can drive it.
capmesh_add_plugin(example_sphere third_party_kernel/sphere_kernel.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/sphere")
target_link_libraries(example_sphere PRIVATE m capmesh_warnings)

# A second mesher, in plain C against the headers alone: a uv grid.
capmesh_add_plugin(grid_mesher grid_mesher/grid_mesher.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/grid")
target_link_libraries(grid_mesher PRIVATE m capmesh_warnings)
# The same mesher as an ABI 1.0 plugin: no sizes_honoured, no sizes block read.
capmesh_add_plugin(grid_mesher_1_0 grid_mesher/grid_mesher.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/grid_1_0")
set_target_properties(grid_mesher_1_0 PROPERTIES OUTPUT_NAME grid_mesher)
target_compile_definitions(grid_mesher_1_0 PRIVATE GRID_ABI_1_0)
target_link_libraries(grid_mesher_1_0 PRIVATE m capmesh_warnings)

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
