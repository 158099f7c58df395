// Quality of a surface mesh as one common evaluator measures it: triangle
// count, minimum angle, gamma (mean, minimum), triangles inverted against the
// surface normal, and edges not shared by exactly two triangles.
#pragma once

#include "mesh_data.h"

#include <capmesh/kernel.h>

namespace capmesh::host {

struct MeshQuality {
    size_t triangles = 0, nodes = 0;
    double min_angle_deg = 180, gamma_mean = 0, gamma_min = 1;
    size_t inverted = 0;       // normal against the surface's outward normal
    size_t open_edges = 0;     // edges used by one triangle only
    size_t nonmanifold_edges = 0;  // edges used by more than two triangles
};

MeshQuality measure(const MeshData& mesh, const capmesh_kernel& kernel, const capmesh_model* model);

}  // namespace capmesh::host
