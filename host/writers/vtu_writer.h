// VTK XML unstructured grid (.vtu, ASCII) of the triangles, with each
// triangle's quality (gamma) and face index as cell data, for ParaView.
#pragma once

#include "mesh_output.h"

namespace capmesh::host {

std::string write_vtu(const MeshOutput& output);

}  // namespace capmesh::host
