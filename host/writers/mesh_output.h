// What every mesh writer gets: the mesh, the model's entity counts (for the
// entities a format lists) and optional per-face names (physical groups).
#pragma once

#include "mesh_data.h"

#include <string>
#include <vector>

namespace capmesh::host {

struct ModelCounts {
    int vertices = 0, edges = 0, faces = 0;
};

struct MeshOutput {
    const MeshData& mesh;
    ModelCounts counts;
    std::vector<std::string> face_names;  // by face index; empty entries get "face_<index>"
    // MSH 4.1: each node on an edge or face also carries its parametric
    // coordinates (t, or u v), as Gmsh's Mesh.SaveParametric = 1. Off by
    // default, as in Gmsh: readers such as meshio refuse parametric nodes.
    bool parametric = false;
    std::string face_name(int face) const;
};

}  // namespace capmesh::host
