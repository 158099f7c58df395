# ---- ABI evolution -------------------------------------------------------------
# The public headers as the next minor would make them: one kernel slot
# appended. The third-party kernel built against them must load on this host
# (sphere_newer_abi), and the registry built against them must load the 1.0
# kernel (abi_newer_host).
set(_newer_api "${CMAKE_CURRENT_BINARY_DIR}/abi_newer/include")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/api/capmesh/kernel.h" "${PROJECT_SOURCE_DIR}/api/capmesh/common.h")
file(REMOVE_RECURSE "${_newer_api}")
file(COPY "${PROJECT_SOURCE_DIR}/api/capmesh" DESTINATION "${_newer_api}")
file(READ "${PROJECT_SOURCE_DIR}/api/capmesh/kernel.h" _kernel_h)
set(_last_slot "    const void* (*get_extension)(const char* extension_id);\n};")
string(FIND "${_kernel_h}" "${_last_slot}" _at)
if(_at LESS 0)
  message(FATAL_ERROR "tests/CMakeLists.txt: the kernel table's last slot is no longer get_extension; update the ABI test")
endif()
string(REPLACE "${_last_slot}"
  "    const void* (*get_extension)(const char* extension_id);\n\n    /* --- the next minor (appended by the ABI test) --- */\n    int32_t (*appended_slot)(const capmesh_model* model);\n};"
  _kernel_h "${_kernel_h}")
file(WRITE "${_newer_api}/capmesh/kernel.h" "${_kernel_h}")
file(READ "${PROJECT_SOURCE_DIR}/api/capmesh/common.h" _common_h)
string(REGEX MATCH "#define CAPMESH_ABI_MINOR ([0-9]+)" _ "${_common_h}")
math(EXPR CAPMESH_NEXT_ABI_MINOR "${CMAKE_MATCH_1} + 1")
string(REGEX REPLACE "#define CAPMESH_ABI_MINOR [0-9]+" "#define CAPMESH_ABI_MINOR ${CAPMESH_NEXT_ABI_MINOR}" _common_h "${_common_h}")
file(WRITE "${_newer_api}/capmesh/common.h" "${_common_h}")

capmesh_add_plugin(sphere_newer_abi third_party_kernel/sphere_kernel.c OUTPUT_DIRECTORY "${TEST_PLUGIN_ROOT}/sphere_newer_abi")
set_target_properties(sphere_newer_abi PROPERTIES OUTPUT_NAME example_sphere)
target_include_directories(sphere_newer_abi BEFORE PRIVATE "${_newer_api}")
target_compile_definitions(sphere_newer_abi PRIVATE CAPMESH_TEST_APPENDED_SLOT)
target_link_libraries(sphere_newer_abi PRIVATE m capmesh_warnings)

add_executable(abi_newer_host abi/newer_host.cpp "${PROJECT_SOURCE_DIR}/host/plugin_registry.cpp"
  "${PROJECT_SOURCE_DIR}/host/json_schema_check.cpp")
target_include_directories(abi_newer_host BEFORE PRIVATE "${_newer_api}" "${PROJECT_SOURCE_DIR}/host")
target_compile_definitions(abi_newer_host PRIVATE CAPMESH_NEXT_ABI_MINOR=${CAPMESH_NEXT_ABI_MINOR})
target_link_libraries(abi_newer_host PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} capmesh_warnings)
add_test(NAME abi_older_plugin_on_newer_host
  COMMAND abi_newer_host "${TEST_PLUGIN_ROOT}/sphere" "${TEST_PLUGIN_ROOT}/sphere_newer_abi")
set_tests_properties(abi_older_plugin_on_newer_host PROPERTIES LABELS "smoke;abi")
add_dependencies(abi_newer_host example_sphere sphere_newer_abi)
