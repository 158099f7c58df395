cmake_minimum_required(VERSION 3.25)
project(capmesh VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Surface meshing host with CAD-kernel and mesher plugins")

option(CAPMESH_WITH_OCC "Build the OpenCASCADE kernel plugin" ON)
option(CAPMESH_BUILD_TESTS "Build the test suite" ON)
option(CAPMESH_FUZZ "Build the fuzz targets with libFuzzer (clang; preset \"fuzz\")" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# The build tree mirrors the install tree, so `build/bin/capmesh` finds its
# plugins in `build/lib/capmesh/plugins` exactly as an installed one does.
set(CAPMESH_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/capmesh/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CAPMESH_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${CAPMESH_PLUGIN_INSTALL_DIR}")
# Relative path from bin/ to the plugin folder, compiled into the host.
file(RELATIVE_PATH CAPMESH_PLUGIN_DIR_FROM_BIN
  "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CAPMESH_PLUGIN_INSTALL_DIR}")

file(STRINGS api/capmesh/common.h _abi_major REGEX "#define CAPMESH_ABI_MAJOR ")
file(STRINGS api/capmesh/common.h _abi_minor REGEX "#define CAPMESH_ABI_MINOR ")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" CAPMESH_ABI_MAJOR "${_abi_major}")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" CAPMESH_ABI_MINOR "${_abi_minor}")

# Warnings for our own code (not for third-party headers, included as SYSTEM).
add_library(capmesh_warnings INTERFACE)
target_compile_options(capmesh_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>
  $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)

# Sanitizer build: -DCAPMESH_SANITIZE=ON (see CMakePresets.json, preset "asan").
option(CAPMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(CAPMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CAPMESH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CAPMESH_FUZZ needs clang (libFuzzer): use the \"fuzz\" preset")
  endif()
  # Coverage instrumentation everywhere, libFuzzer's main only in the targets.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/capmeshPlugin.cmake)

find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(api)
add_subdirectory(kernels/nurbs)
if(CAPMESH_WITH_OCC)
  add_subdirectory(kernels/occ)
endif()
add_subdirectory(geom)
add_subdirectory(mesher)
add_subdirectory(plugins/afront)
add_subdirectory(host)
add_subdirectory(bench)

if(CAPMESH_BUILD_TESTS OR CAPMESH_FUZZ)
  enable_testing()
endif()
if(CAPMESH_BUILD_TESTS)
  add_subdirectory(tests)
elseif(CAPMESH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- package config, so third parties can find_package(capmesh) ----------
set(CAPMESH_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/capmesh")
install(EXPORT capmeshTargets NAMESPACE capmesh:: DESTINATION "${CAPMESH_CMAKE_INSTALL_DIR}")
configure_package_config_file(cmake/capmeshConfig.cmake.in
  "${PROJECT_BINARY_DIR}/capmeshConfig.cmake"
  INSTALL_DESTINATION "${CAPMESH_CMAKE_INSTALL_DIR}"
  PATH_VARS CAPMESH_PLUGIN_INSTALL_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/capmeshConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/capmeshConfig.cmake"
  "${PROJECT_BINARY_DIR}/capmeshConfigVersion.cmake"
  cmake/capmeshPlugin.cmake
  cmake/capmesh_plugin.map
  DESTINATION "${CAPMESH_CMAKE_INSTALL_DIR}")
