// Gmsh MSH 4.1 (ASCII): entities (points, curves, surfaces), nodes grouped by
// the entity they are classified on, with parametric coordinates, segments on
// curves and triangles on surfaces. Tags are 1-based (entity index + 1).
#pragma once

#include "mesh_data.h"

#include <string>

namespace capmesh::host {

struct ModelCounts {
    int vertices = 0, edges = 0, faces = 0;
};

std::string write_msh41(const MeshData& mesh, const ModelCounts& counts);

}  // namespace capmesh::host
