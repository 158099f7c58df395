// Triangle soups for CAD and printing tools: STL (binary or ASCII; normals
// from the triangles, which are counter-clockwise seen from outside) and
// Wavefront OBJ (shared vertices, one group per face).
#pragma once

#include "mesh_output.h"

namespace capmesh::host {

std::string write_stl(const MeshOutput& output, bool binary);
std::string write_obj(const MeshOutput& output);

}  // namespace capmesh::host
