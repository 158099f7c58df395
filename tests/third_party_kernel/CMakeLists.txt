# A kernel plugin built out of tree, against an installed capmesh, exactly as
# a third party would build one.
cmake_minimum_required(VERSION 3.25)
project(example_sphere_kernel VERSION 1.0.0 LANGUAGES C)

find_package(capmesh 0.1 REQUIRED)

capmesh_add_plugin(example_sphere sphere_kernel.c OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins")
set_target_properties(example_sphere PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(example_sphere PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(example_sphere PRIVATE m)
install(TARGETS example_sphere LIBRARY DESTINATION "${CAPMESH_PLUGIN_INSTALL_DIR}")
