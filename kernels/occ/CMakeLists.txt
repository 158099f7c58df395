# The OpenCASCADE kernel plugin: STEP, IGES and BREP through OCCT 7.6.
find_package(OpenCASCADE REQUIRED)  # its version file accepts only exact versions
if(OpenCASCADE_VERSION VERSION_LESS 7.6)
  message(FATAL_ERROR "the occ kernel needs OpenCASCADE 7.6 or newer, found ${OpenCASCADE_VERSION}")
endif()

capmesh_add_plugin(capmesh_occ
  src/occ_reader.cpp
  src/occ_model.cpp
  src/occ_plugin.cpp
  OUTPUT_DIRECTORY "${CAPMESH_PLUGIN_OUTPUT_DIR}")
set_target_properties(capmesh_occ PROPERTIES OUTPUT_NAME occ)
target_include_directories(capmesh_occ PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../common")
target_include_directories(capmesh_occ SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
target_link_libraries(capmesh_occ PRIVATE
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKShHealing
  TKXSBase TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES
  nlohmann_json::nlohmann_json capmesh_warnings)
install(TARGETS capmesh_occ LIBRARY DESTINATION "${CAPMESH_PLUGIN_INSTALL_DIR}")
