// Gmsh MSH 2.2 (ASCII), for older readers: physical names, nodes, and
// elements tagged (physical, elementary) = (face or 0, entity) + 1.
#pragma once

#include "mesh_output.h"

namespace capmesh::host {

std::string write_msh22(const MeshOutput& output);

}  // namespace capmesh::host
