find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(ZLIB REQUIRED)

configure_file(build_info.h.in "${CMAKE_CURRENT_BINARY_DIR}/build_info.h" @ONLY)
# Embedded at configure time: an edit of the schema re-runs the configure.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/schemas/job.schema.json")
file(READ "${PROJECT_SOURCE_DIR}/schemas/job.schema.json" CAPMESH_JOB_SCHEMA)
configure_file(job_schema.h.in "${CMAKE_CURRENT_BINARY_DIR}/job_schema.h" @ONLY)

# The host library: plugin registry, search path and host services. The CLI
# and the tests link it.
add_library(capmesh_host STATIC
  plugin_registry.cpp
  plugin_search_path.cpp
  host_services.cpp
  atomic_file.cpp
  model_loader.cpp
  mesh_data.cpp
  mesh_quality.cpp
  report.cpp
  picture.cpp
  singularity_list.cpp
  singular_quality.cpp
  triangle_estimate.cpp
  json_schema_check.cpp
  job.cpp
  run_job.cpp
  kernel_call_counter.cpp
  run_outcome.cpp
  isolated_run.cpp
  writers/msh41_writer.cpp
  writers/msh22_writer.cpp
  writers/vtu_writer.cpp
  writers/stl_obj_writers.cpp
  writers/mesh_formats.cpp
  kernel_conformance.cpp
  model_inspection.cpp
  model_factory.cpp
  plugin_listing.cpp)
target_include_directories(capmesh_host PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
target_compile_definitions(capmesh_host PRIVATE
  CAPMESH_PLUGIN_DIR_FROM_BIN="${CAPMESH_PLUGIN_DIR_FROM_BIN}")
target_link_libraries(capmesh_host
  PUBLIC capmesh_api capmesh_geom spdlog::spdlog nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
  PRIVATE ZLIB::ZLIB
  PRIVATE capmesh_warnings)

# libcapmesh: the public C++ API (include/capmesh/host.hpp), the host
# inside. Beside the bundled plugins: <libdir>/libcapmesh.so finds
# <libdir>/capmesh/plugins, in the build tree as in an install.
add_library(capmesh_library SHARED host_api.cpp)
set_target_properties(capmesh_library PROPERTIES OUTPUT_NAME capmesh EXPORT_NAME capmesh
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON VERSION "${PROJECT_VERSION}" SOVERSION 0)
target_include_directories(capmesh_library PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(capmesh_library PRIVATE capmesh_host ${CMAKE_DL_LIBS} capmesh_warnings)
# Only the API is exported; the host inside stays private.
target_link_options(capmesh_library PRIVATE "LINKER:--exclude-libs,ALL")
install(TARGETS capmesh_library EXPORT capmeshTargets LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(FILES include/capmesh/host.hpp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/capmesh")

add_executable(capmesh
  cli/main.cpp
  cli/cli_context.cpp
  cli/plugins_command.cpp
  cli/make_model_command.cpp
  cli/inspect_command.cpp
  cli/check_kernel_command.cpp
  cli/mesh_command.cpp
  cli/mesher_param.cpp
  cli/option_checks.cpp
  cli/progress_display.cpp
  cli/picture_uv_command.cpp)
# The command is libcapmesh's client; the developer commands (check-kernel,
# picture-uv) and the option checks also use the host's own code.
target_link_libraries(capmesh PRIVATE capmesh_library capmesh_host CLI11::CLI11 capmesh_warnings)
file(RELATIVE_PATH _lib_from_bin "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(capmesh PROPERTIES INSTALL_RPATH "$ORIGIN/${_lib_from_bin}")
install(TARGETS capmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
add_subdirectory(python)
