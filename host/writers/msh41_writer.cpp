#include "msh41_writer.h"

#include "binary_text.h"

#include <algorithm>
#include <array>
#include <map>
#include <vector>

namespace capmesh::host {

std::string MeshOutput::face_name(int face) const {
    if (face >= 0 && static_cast<size_t>(face) < face_names.size() && !face_names[static_cast<size_t>(face)].empty())
        return face_names[static_cast<size_t>(face)];
    return "face_" + std::to_string(face);
}

namespace {

int dim_of(capmesh_kind kind) { return kind == CAPMESH_VERTEX ? 0 : kind == CAPMESH_EDGE ? 1 : 2; }

}  // namespace

namespace {

void emit_msh41(const MeshOutput& o, bool binary, std::string& text, const RecordWriter::Sink& sink) {
    const MeshData& m = o.mesh;
    RecordWriter w(text, binary, sink);
    w.line("$MeshFormat");
    w.line(binary ? "4.1 1 8" : "4.1 0 8");
    if (binary) {
        w.i32(1);  // lets readers tell the byte order
        text += '\n';
    }
    w.line("$EndMeshFormat");

    // Physical groups (always ASCII): one per face that has triangles, and
    // one per edge that has segments, named "edge_<index>". Every element
    // block then has a physical tag, which readers such as meshio require of
    // all blocks or none.
    std::map<int, std::vector<size_t>> by_face, by_edge;
    for (size_t i = 0; i < m.triangles.size(); ++i) by_face[m.triangles[i].face + 1].push_back(i);
    for (size_t i = 0; i < m.segments.size(); ++i) by_edge[m.segments[i].edge + 1].push_back(i);
    w.line("$PhysicalNames");
    w.line(std::to_string(by_edge.size() + by_face.size()));
    for (const auto& [tag, list] : by_edge) w.line("1 " + std::to_string(tag) + " \"edge_" + std::to_string(tag - 1) + "\"");
    for (const auto& [tag, list] : by_face) {
        std::string name = o.face_name(tag - 1);
        std::replace(name.begin(), name.end(), '"', '\'');
        w.line("2 " + std::to_string(tag) + " \"" + name + "\"");
    }
    w.line("$EndPhysicalNames");

    // Entities: bounding boxes from the nodes classified on each.
    const int n_of[3] = {o.counts.vertices, o.counts.edges, o.counts.faces};
    std::array<std::vector<std::array<double, 6>>, 3> boxes;
    for (int d = 0; d < 3; ++d)
        boxes[static_cast<size_t>(d)].assign(static_cast<size_t>(n_of[d]), {1e300, 1e300, 1e300, -1e300, -1e300, -1e300});
    auto grow = [&](int dim, int entity, const double* p) {
        if (dim < 0 || dim > 2 || entity < 0 || entity >= n_of[dim]) return;
        auto& b = boxes[static_cast<size_t>(dim)][static_cast<size_t>(entity)];
        for (int c = 0; c < 3; ++c) {
            b[static_cast<size_t>(c)] = std::min(b[static_cast<size_t>(c)], p[c]);
            b[static_cast<size_t>(c + 3)] = std::max(b[static_cast<size_t>(c + 3)], p[c]);
        }
    };
    for (const auto& n : m.nodes) grow(dim_of(n.dim), n.entity, n.p);
    for (const auto& s : m.segments)
        for (int c = 0; c < 2; ++c) grow(1, s.edge, m.nodes[static_cast<size_t>(s.nodes[c])].p);
    for (const auto& t : m.triangles)
        for (int c = 0; c < 3; ++c) grow(2, t.face, m.nodes[static_cast<size_t>(t.nodes[c])].p);
    w.line("$Entities");
    w.size(static_cast<std::uint64_t>(n_of[0])).size(static_cast<std::uint64_t>(n_of[1]))
        .size(static_cast<std::uint64_t>(n_of[2])).size(0).end();
    for (int v = 0; v < n_of[0]; ++v) {
        const auto& b = boxes[0][static_cast<size_t>(v)];
        const bool empty = b[0] > b[3];
        w.i32(v + 1).f64(empty ? 0 : b[0]).f64(empty ? 0 : b[1]).f64(empty ? 0 : b[2]).size(0).end();
    }
    for (int d = 1; d <= 2; ++d)
        for (int e = 0; e < n_of[d]; ++e) {
            auto b = boxes[static_cast<size_t>(d)][static_cast<size_t>(e)];
            if (b[0] > b[3]) b = {0, 0, 0, 0, 0, 0};
            w.i32(e + 1);
            for (double x : b) w.f64(x);
            const bool physical = (d == 2 ? by_face : by_edge).count(e + 1) > 0;
            w.size(physical ? 1 : 0);
            if (physical) w.i32(e + 1);
            w.size(0).end();  // bounding entities are not listed
        }
    if (binary) text += '\n';
    w.line("$EndEntities");

    // Nodes, one block per entity that holds any.
    std::map<std::pair<int, int>, std::vector<size_t>> blocks;
    for (size_t i = 0; i < m.nodes.size(); ++i) blocks[{dim_of(m.nodes[i].dim), m.nodes[i].entity + 1}].push_back(i);
    w.line("$Nodes");
    w.size(blocks.size()).size(m.nodes.size()).size(m.nodes.empty() ? 0 : 1).size(m.nodes.size()).end();
    for (const auto& [key, list] : blocks) {
        const bool parametric = o.parametric && key.first > 0;
        w.i32(key.first).i32(key.second).i32(parametric ? 1 : 0).size(list.size()).end();
        for (size_t i : list) w.size(i + 1).end();
        for (size_t i : list) {
            const auto& n = m.nodes[i];
            w.f64(n.p[0]).f64(n.p[1]).f64(n.p[2]);
            if (parametric) w.f64(n.param[0]);
            if (parametric && key.first == 2) w.f64(n.param[1]);
            w.end();
        }
    }
    if (binary) text += '\n';
    w.line("$EndNodes");

    // Elements: segments by edge (type 1), triangles by face (type 2).
    const size_t total = m.segments.size() + m.triangles.size();
    w.line("$Elements");
    w.size(by_edge.size() + by_face.size()).size(total).size(total ? 1 : 0).size(total).end();
    std::uint64_t tag = 1;
    for (const auto& [edge, list] : by_edge) {
        w.i32(1).i32(edge).i32(1).size(list.size()).end();
        for (size_t i : list)
            w.size(tag++).size(static_cast<std::uint64_t>(m.segments[i].nodes[0] + 1))
                .size(static_cast<std::uint64_t>(m.segments[i].nodes[1] + 1)).end();
    }
    for (const auto& [face, list] : by_face) {
        w.i32(2).i32(face).i32(2).size(list.size()).end();
        for (size_t i : list) {
            const auto& t = m.triangles[i];
            w.size(tag++);
            for (int c = 0; c < 3; ++c) w.size(static_cast<std::uint64_t>(t.nodes[c] + 1));
            w.end();
        }
    }
    if (binary) text += '\n';
    w.line("$EndElements");
    w.flush();
}

}  // namespace

std::string write_msh41(const MeshOutput& o, bool binary) {
    std::string text;
    emit_msh41(o, binary, text, {});
    return text;
}

void stream_msh41(const MeshOutput& o, bool binary, const RecordWriter::Sink& sink) {
    std::string buffer;
    emit_msh41(o, binary, buffer, sink);
}

}  // namespace capmesh::host
