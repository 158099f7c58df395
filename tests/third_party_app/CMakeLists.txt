# A program built against the *installed* capmesh package: find_package and
# the capmesh::capmesh library, nothing else of the source tree.
cmake_minimum_required(VERSION 3.20)
project(capmesh_user CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(capmesh REQUIRED)
add_executable(mesh_one mesh_one.cpp)
target_link_libraries(mesh_one PRIVATE capmesh::capmesh)
