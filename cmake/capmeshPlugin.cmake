# capmesh_add_plugin(<target> <sources>...)
#
# Builds a capmesh plugin: a MODULE library linked against the capmesh C API
# headers that exports only `capmesh_plugin_entry` (a linker version script
# hides everything else, so two plugins never clash over a symbol). Installed
# with the capmesh package, so out-of-tree plugins are built the same way.
#
# Options: OUTPUT_DIRECTORY <dir>: where the built plugin lands (default: the
#          target's usual library output directory).
include_guard(GLOBAL)

set(_capmesh_plugin_map "${CMAKE_CURRENT_LIST_DIR}/capmesh_plugin.map")

function(capmesh_add_plugin target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "OUTPUT_DIRECTORY" "")
  add_library(${target} MODULE ${arg_UNPARSED_ARGUMENTS})
  if(TARGET capmesh::api)
    target_link_libraries(${target} PRIVATE capmesh::api)
  else()
    target_link_libraries(${target} PRIVATE capmesh_api)
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(arg_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${arg_OUTPUT_DIRECTORY}")
  endif()
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    target_link_options(${target} PRIVATE "LINKER:--version-script=${_capmesh_plugin_map}")
    set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS "${_capmesh_plugin_map}")
  endif()
endfunction()
