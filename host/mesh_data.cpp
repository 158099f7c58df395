#include "mesh_data.h"

#include <algorithm>
#include <cmath>

namespace capmesh::host {

namespace {

// Room for `more` records, growing by half rather than doubling: a mesh
// arrives in pieces, and doubling left up to half of the largest arrays
// unused at the host's peak.
template <class Vector>
void grow_for(Vector& v, size_t more) {
    if (v.size() + more > v.capacity()) v.reserve(std::max(v.size() + more, v.size() + v.size() / 2));
}

MeshReceiver& receiver(void* data) { return *static_cast<MeshReceiver*>(data); }

capmesh_status add_nodes(void* data, const capmesh_node* nodes, size_t count) {
    MeshReceiver& r = receiver(data);
    MeshData& d = r.data();
    try {
        grow_for(d.nodes, count);
        for (size_t i = 0; i < count; ++i) {
            const auto at = static_cast<int64_t>(d.nodes.size());
            if (!r.add_id(nodes[i].id, at)) return r.refuse("node id " + std::to_string(nodes[i].id) + " is used twice");
            d.nodes.push_back(nodes[i]);
            d.nodes.back().id = at;
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status add_triangles(void* data, const capmesh_triangle* t, size_t count) {
    MeshReceiver& r = receiver(data);
    MeshData& d = r.data();
    try {
        grow_for(d.triangles, count);
        for (size_t i = 0; i < count; ++i) {
            capmesh_triangle copy = t[i];
            for (int c = 0; c < 3; ++c)
                if ((copy.nodes[c] = r.position(t[i].nodes[c], "a triangle")) < 0) return CAPMESH_BAD_INPUT;
            d.triangles.push_back(copy);
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status add_segments(void* data, const capmesh_segment* s, size_t count) {
    MeshReceiver& r = receiver(data);
    MeshData& d = r.data();
    try {
        for (size_t i = 0; i < count; ++i) {
            capmesh_segment copy = s[i];
            for (int c = 0; c < 2; ++c)
                if ((copy.nodes[c] = r.position(s[i].nodes[c], "a segment")) < 0) return CAPMESH_BAD_INPUT;
            d.segments.push_back(copy);
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status add_node_sizes(void* data, const int64_t* ids, const double* sizes, size_t count) {
    MeshReceiver& r = receiver(data);
    MeshData& d = r.data();
    try {
        d.node_size.resize(d.nodes.size(), 0.0);
        for (size_t i = 0; i < count; ++i) {
            const int64_t at = r.position(ids[i], "a node size");
            if (at < 0) return CAPMESH_BAD_INPUT;
            if (!(sizes[i] > 0) || !std::isfinite(sizes[i]))
                return r.refuse("the size of node " + std::to_string(ids[i]) + " is not a positive number");
            d.node_size[static_cast<size_t>(at)] = sizes[i];
        }
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

capmesh_status reserve(void* data, size_t nodes, size_t triangles, size_t segments) {
    MeshData& d = receiver(data).data();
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
    MeshData& d = receiver(data).data();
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
    MeshData& d = receiver(data).data();
    try {
        d.layers.insert(d.layers.end(), results, results + count);
        return CAPMESH_OK;
    } catch (...) {
        return CAPMESH_FAILURE;
    }
}

}  // namespace

bool MeshReceiver::add_id(int64_t id, int64_t at) {
    if (sequential_ && id == at) return true;
    if (sequential_) {
        // The first id out of order: from now on a table, holding the
        // positions so far too.
        sequential_ = false;
        index_.reserve(static_cast<size_t>(at) + 1024);
        for (int64_t i = 0; i < at; ++i) index_.emplace(i, i);
    }
    return index_.emplace(id, at).second;
}

int64_t MeshReceiver::position(int64_t id, const char* what) {
    if (sequential_) {
        if (id >= 0 && id < static_cast<int64_t>(data_.nodes.size())) return id;
    } else if (const auto it = index_.find(id); it != index_.end()) {
        return it->second;
    }
    refuse(std::string(what) + " refers to node " + std::to_string(id) + ", which was not emitted before it");
    return -1;
}

capmesh_status MeshReceiver::refuse(const std::string& why) {
    if (refusal_.empty()) refusal_ = why;
    return CAPMESH_BAD_INPUT;
}

capmesh_mesh_sink MeshReceiver::sink() {
    capmesh_mesh_sink sink{};
    sink.struct_size = sizeof sink;
    sink.sink_data = this;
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
