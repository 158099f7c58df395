# The OpenCASCADE kernel plugin: STEP, IGES and BREP through OCCT 7.6.
find_package(OpenCASCADE REQUIRED)  # its version file accepts only exact versions
if(OpenCASCADE_VERSION VERSION_LESS 7.6)
  message(FATAL_ERROR "the occ kernel needs OpenCASCADE 7.6 or newer, found ${OpenCASCADE_VERSION}")
endif()

capmesh_add_plugin(capmesh_occ
  src/occ_reader.cpp
  src/occ_model.cpp
  src/occ_surface.cpp
  src/occ_plugin.cpp
  OUTPUT_DIRECTORY "${CAPMESH_PLUGIN_OUTPUT_DIR}")
set_target_properties(capmesh_occ PROPERTIES OUTPUT_NAME occ)
target_include_directories(capmesh_occ PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../common")
target_include_directories(capmesh_occ SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
target_link_libraries(capmesh_occ PRIVATE
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKShHealing
  capmesh_nurbs_eval nlohmann_json::nlohmann_json capmesh_warnings ${CMAKE_DL_LIBS})
install(TARGETS capmesh_occ LIBRARY DESTINATION "${CAPMESH_PLUGIN_INSTALL_DIR}")

# The STEP and IGES readers, opened by occ.so on first use (occ_exchange.h):
# a BREP job does not load OCCT's data-exchange toolkits. They live in a
# subdirectory, where the host's plugin scan does not look.
foreach(format IN ITEMS step iges)
  add_library(capmesh_occ_${format} MODULE src/occ_${format}_reader.cpp)
  set_target_properties(capmesh_occ_${format} PROPERTIES
    OUTPUT_NAME occ_${format} PREFIX ""
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${CAPMESH_PLUGIN_OUTPUT_DIR}/occ-readers")
  target_include_directories(capmesh_occ_${format} SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
  target_link_libraries(capmesh_occ_${format} PRIVATE capmesh_warnings TKernel TKMath TKBRep TKXSBase)
  install(TARGETS capmesh_occ_${format} LIBRARY DESTINATION "${CAPMESH_PLUGIN_INSTALL_DIR}/occ-readers")
  add_dependencies(capmesh_occ capmesh_occ_${format})
endforeach()
target_link_libraries(capmesh_occ_step PRIVATE TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209)
target_link_libraries(capmesh_occ_iges PRIVATE TKIGES)
