#include "msh41_writer.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

namespace capmesh::host {

std::string write_msh41(const MeshData& m, const ModelCounts& counts) {
    std::ostringstream out;
    out.precision(17);
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";

    // Entities: bounding boxes from the nodes classified on each.
    std::array<std::vector<std::array<double, 6>>, 3> boxes;
    const int n_of[3] = {counts.vertices, counts.edges, counts.faces};
    for (int d = 0; d < 3; ++d) boxes[static_cast<size_t>(d)].assign(static_cast<size_t>(n_of[d]), {1e300, 1e300, 1e300, -1e300, -1e300, -1e300});
    auto grow = [&](int dim, int entity, const double* p) {
        if (dim < 0 || dim > 2 || entity < 0 || entity >= n_of[dim]) return;
        auto& b = boxes[static_cast<size_t>(dim)][static_cast<size_t>(entity)];
        for (int c = 0; c < 3; ++c) {
            b[static_cast<size_t>(c)] = std::min(b[static_cast<size_t>(c)], p[c]);
            b[static_cast<size_t>(c + 3)] = std::max(b[static_cast<size_t>(c + 3)], p[c]);
        }
    };
    for (const auto& n : m.nodes) grow(n.dim == CAPMESH_VERTEX ? 0 : n.dim == CAPMESH_EDGE ? 1 : 2, n.entity, n.p);
    for (const auto& s : m.segments)
        for (int c = 0; c < 2; ++c) grow(1, s.edge, m.nodes[static_cast<size_t>(s.nodes[c])].p);
    for (const auto& t : m.triangles)
        for (int c = 0; c < 3; ++c) grow(2, t.face, m.nodes[static_cast<size_t>(t.nodes[c])].p);
    out << "$Entities\n" << counts.vertices << " " << counts.edges << " " << counts.faces << " 0\n";
    for (int v = 0; v < counts.vertices; ++v) {
        const auto& b = boxes[0][static_cast<size_t>(v)];
        const bool empty = b[0] > b[3];
        out << v + 1 << " " << (empty ? 0 : b[0]) << " " << (empty ? 0 : b[1]) << " " << (empty ? 0 : b[2]) << " 0\n";
    }
    for (int d = 1; d <= 2; ++d)
        for (int e = 0; e < n_of[d]; ++e) {
            auto b = boxes[static_cast<size_t>(d)][static_cast<size_t>(e)];
            if (b[0] > b[3]) b = {0, 0, 0, 0, 0, 0};
            out << e + 1;
            for (double x : b) out << " " << x;
            out << " 0 0\n";  // no physical tags, no bounding entities listed
        }
    out << "$EndEntities\n";

    // Nodes, one block per entity that holds any.
    std::map<std::pair<int, int>, std::vector<size_t>> blocks;
    for (size_t i = 0; i < m.nodes.size(); ++i) {
        const auto& n = m.nodes[i];
        const int dim = n.dim == CAPMESH_VERTEX ? 0 : n.dim == CAPMESH_EDGE ? 1 : 2;
        blocks[{dim, n.entity + 1}].push_back(i);
    }
    out << "$Nodes\n" << blocks.size() << " " << m.nodes.size() << " " << (m.nodes.empty() ? 0 : 1) << " " << m.nodes.size() << "\n";
    for (const auto& [key, list] : blocks) {
        const bool parametric = key.first > 0;
        out << key.first << " " << key.second << " " << (parametric ? 1 : 0) << " " << list.size() << "\n";
        for (size_t i : list) out << i + 1 << "\n";
        for (size_t i : list) {
            const auto& n = m.nodes[i];
            out << n.p[0] << " " << n.p[1] << " " << n.p[2];
            if (key.first == 1) out << " " << n.param[0];
            if (key.first == 2) out << " " << n.param[0] << " " << n.param[1];
            out << "\n";
        }
    }
    out << "$EndNodes\n";

    // Elements: segments by edge (type 1), triangles by face (type 2).
    std::map<int, std::vector<size_t>> by_edge, by_face;
    for (size_t i = 0; i < m.segments.size(); ++i) by_edge[m.segments[i].edge + 1].push_back(i);
    for (size_t i = 0; i < m.triangles.size(); ++i) by_face[m.triangles[i].face + 1].push_back(i);
    const size_t total = m.segments.size() + m.triangles.size();
    out << "$Elements\n" << by_edge.size() + by_face.size() << " " << total << " " << (total ? 1 : 0) << " " << total << "\n";
    size_t tag = 1;
    for (const auto& [edge, list] : by_edge) {
        out << "1 " << edge << " 1 " << list.size() << "\n";
        for (size_t i : list) out << tag++ << " " << m.segments[i].nodes[0] + 1 << " " << m.segments[i].nodes[1] + 1 << "\n";
    }
    for (const auto& [face, list] : by_face) {
        out << "2 " << face << " 2 " << list.size() << "\n";
        for (size_t i : list) {
            const auto& t = m.triangles[i];
            out << tag++ << " " << t.nodes[0] + 1 << " " << t.nodes[1] + 1 << " " << t.nodes[2] + 1 << "\n";
        }
    }
    out << "$EndElements\n";
    return out.str();
}

}  // namespace capmesh::host
