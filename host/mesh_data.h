// A surface mesh as the host receives it from a mesher plugin, and the sink
// that collects it.
#pragma once

#include <capmesh/mesher.h>

#include <vector>

namespace capmesh::host {

struct MeshData {
    std::vector<capmesh_node> nodes;          // indexed by position; ids are checked to be 0..n-1
    std::vector<capmesh_triangle> triangles;
    std::vector<capmesh_segment> segments;
    std::vector<double> node_size;            // target size per node, when the mesher reports it (else empty)
    std::vector<capmesh_face_result> faces;   // per-face outcome, when the mesher reports it
    std::vector<capmesh_layer_result> layers; // layers built at singular places, when the mesher reports them
};

// A sink writing into `data` (which must outlive the mesh call).
capmesh_mesh_sink make_sink(MeshData& data);

}  // namespace capmesh::host
