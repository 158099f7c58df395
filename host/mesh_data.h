// A surface mesh as the host receives it from a mesher plugin, and the sink
// that collects it.
#pragma once

#include <capmesh/mesher.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace capmesh::host {

struct MeshData {
    std::vector<capmesh_node> nodes;          // indexed by position; node.id is the position
    std::vector<capmesh_triangle> triangles;  // corners as node positions
    std::vector<capmesh_segment> segments;    // ends as node positions
    std::vector<double> node_size;            // target size per node, when the mesher reports it (else empty)
    std::vector<capmesh_face_result> faces;   // per-face outcome, when the mesher reports it
    std::vector<capmesh_layer_result> layers; // layers built at singular places, when the mesher reports them
};

// Collects what a mesher emits into `data`. The mesher chooses node ids (any
// int64, unique within the request); they become positions here, and the
// records referring to them are renumbered. Ids arriving as 0, 1, 2... cost
// no table. A record the sink refuses (an id used twice, a reference to a
// node not emitted, a size that is not positive) makes it return
// CAPMESH_BAD_INPUT, and refusal() says which and why. Must outlive the mesh
// call; the sink's slots are [serialized], as the mesher ABI promises.
class MeshReceiver {
public:
    explicit MeshReceiver(MeshData& data) : data_(data) {}
    capmesh_mesh_sink sink();
    const std::string& refusal() const { return refusal_; }

    // Records node `id` at position `at`; false when the id was used before.
    bool add_id(int64_t id, int64_t at);
    // The position of node `id`, or -1 (and a refusal naming `what`).
    int64_t position(int64_t id, const char* what);
    capmesh_status refuse(const std::string& why);
    MeshData& data() { return data_; }

private:
    MeshData& data_;
    bool sequential_ = true;                      // every id so far equals its position
    std::unordered_map<int64_t, int64_t> index_;  // id -> position, once ids are not sequential
    std::string refusal_;
};

}  // namespace capmesh::host
