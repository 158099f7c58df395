#include "mesh_data.h"

namespace capmesh::host {

namespace {

capmesh_status add_nodes(void* data, const capmesh_node* nodes, size_t count) {
    auto& d = *static_cast<MeshData*>(data);
    try {
        for (size_t i = 0; i < count; ++i) {
            // The host numbers nodes by arrival; a mesher must use ids 0..n-1 in order.
            if (nodes[i].id != static_cast<int64_t>(d.nodes.size())) return CAPMESH_BAD_INPUT;
            d.nodes.push_back(nodes[i]);
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status add_triangles(void* data, const capmesh_triangle* t, size_t count) {
    auto& d = *static_cast<MeshData*>(data);
    try {
        for (size_t i = 0; i < count; ++i) {
            for (int c = 0; c < 3; ++c)
                if (t[i].nodes[c] < 0 || t[i].nodes[c] >= static_cast<int64_t>(d.nodes.size())) return CAPMESH_BAD_INPUT;
            d.triangles.push_back(t[i]);
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status add_segments(void* data, const capmesh_segment* s, size_t count) {
    auto& d = *static_cast<MeshData*>(data);
    try {
        for (size_t i = 0; i < count; ++i) {
            for (int c = 0; c < 2; ++c)
                if (s[i].nodes[c] < 0 || s[i].nodes[c] >= static_cast<int64_t>(d.nodes.size())) return CAPMESH_BAD_INPUT;
            d.segments.push_back(s[i]);
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

}  // namespace

capmesh_mesh_sink make_sink(MeshData& data) {
    capmesh_mesh_sink sink{};
    sink.struct_size = sizeof sink;
    sink.sink_data = &data;
    sink.add_nodes = add_nodes;
    sink.add_triangles = add_triangles;
    sink.add_segments = add_segments;
    return sink;
}

}  // namespace capmesh::host
