#include "mesh_data.h"

#include <algorithm>

namespace capmesh::host {

namespace {

// Room for `more` records, growing by half rather than doubling: a mesh
// arrives in pieces, and doubling left up to half of the largest arrays
// unused at the host's peak.
template <class Vector>
void grow_for(Vector& v, size_t more) {
    if (v.size() + more > v.capacity()) v.reserve(std::max(v.size() + more, v.size() + v.size() / 2));
}

capmesh_status add_nodes(void* data, const capmesh_node* nodes, size_t count) {
    auto& d = *static_cast<MeshData*>(data);
    try {
        grow_for(d.nodes, count);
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
        grow_for(d.triangles, count);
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

capmesh_status add_node_sizes(void* data, const int64_t* ids, const double* sizes, size_t count) {
    auto& d = *static_cast<MeshData*>(data);
    try {
        d.node_size.resize(d.nodes.size(), 0.0);
        for (size_t i = 0; i < count; ++i) {
            if (ids[i] < 0 || ids[i] >= static_cast<int64_t>(d.nodes.size()) || !(sizes[i] > 0)) return CAPMESH_BAD_INPUT;
            d.node_size[static_cast<size_t>(ids[i])] = sizes[i];
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status reserve(void* data, size_t nodes, size_t triangles, size_t segments) {
    auto& d = *static_cast<MeshData*>(data);
    try {
        // A hint: capped, so that a mesher's wrong count cannot exhaust memory
        // before a single record arrived.
        constexpr size_t kMostHinted = size_t{1} << 28;
        d.nodes.reserve(d.nodes.size() + std::min(nodes, kMostHinted));
        d.triangles.reserve(d.triangles.size() + std::min(triangles, kMostHinted));
        d.segments.reserve(d.segments.size() + std::min(segments, kMostHinted));
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status add_face_results(void* data, const capmesh_face_result* results, size_t count) {
    auto& d = *static_cast<MeshData*>(data);
    try {
        for (size_t i = 0; i < count; ++i) {
            d.faces.push_back(results[i]);
            d.faces.back().message[sizeof results[i].message - 1] = '\0';
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status add_layer_results(void* data, const capmesh_layer_result* results, size_t count) {
    auto& d = *static_cast<MeshData*>(data);
    try {
        d.layers.insert(d.layers.end(), results, results + count);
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
    sink.add_node_sizes = add_node_sizes;
    sink.add_face_results = add_face_results;
    sink.add_layer_results = add_layer_results;
    sink.reserve = reserve;
    return sink;
}

}  // namespace capmesh::host
