# The C plugin ABI: headers only.
add_library(capmesh_api INTERFACE)
add_library(capmesh::api ALIAS capmesh_api)
set_target_properties(capmesh_api PROPERTIES EXPORT_NAME api)
target_include_directories(capmesh_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(capmesh_api INTERFACE c_std_11)

install(TARGETS capmesh_api EXPORT capmeshTargets)
install(DIRECTORY capmesh DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" FILES_MATCHING PATTERN "*.h")
