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
    std::string face_name(int face) const;
};

}  // namespace capmesh::host
