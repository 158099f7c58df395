# The advancing-front mesher plugin: the C ABI over mesher/.
capmesh_add_plugin(capmesh_afront afront_plugin.cpp OUTPUT_DIRECTORY "${CAPMESH_PLUGIN_OUTPUT_DIR}")
set_target_properties(capmesh_afront PROPERTIES OUTPUT_NAME afront)
target_link_libraries(capmesh_afront PRIVATE capmesh_mesher nlohmann_json::nlohmann_json capmesh_warnings)
install(TARGETS capmesh_afront LIBRARY DESTINATION "${CAPMESH_PLUGIN_INSTALL_DIR}")
