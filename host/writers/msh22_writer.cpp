#include "msh22_writer.h"

#include "binary_text.h"

#include <algorithm>
#include <set>

namespace capmesh::host {

std::string write_msh22(const MeshOutput& o) {
    const MeshData& m = o.mesh;
    std::string text;
    RecordWriter w(text, false);
    w.line("$MeshFormat");
    w.line("2.2 0 8");
    w.line("$EndMeshFormat");
    std::set<int> faces;
    for (const auto& t : m.triangles) faces.insert(t.face + 1);
    w.line("$PhysicalNames");
    w.line(std::to_string(faces.size()));
    for (int tag : faces) {
        std::string name = o.face_name(tag - 1);
        std::replace(name.begin(), name.end(), '"', '\'');
        w.line("2 " + std::to_string(tag) + " \"" + name + "\"");
    }
    w.line("$EndPhysicalNames");
    w.line("$Nodes");
    w.size(m.nodes.size()).end();
    for (size_t i = 0; i < m.nodes.size(); ++i) w.size(i + 1).f64(m.nodes[i].p[0]).f64(m.nodes[i].p[1]).f64(m.nodes[i].p[2]).end();
    w.line("$EndNodes");
    w.line("$Elements");
    w.size(m.segments.size() + m.triangles.size()).end();
    std::uint64_t tag = 1;
    for (const auto& s : m.segments)
        w.size(tag++).i32(1).i32(2).i32(0).i32(s.edge + 1)
            .size(static_cast<std::uint64_t>(s.nodes[0] + 1)).size(static_cast<std::uint64_t>(s.nodes[1] + 1)).end();
    for (const auto& t : m.triangles) {
        w.size(tag++).i32(2).i32(2).i32(t.face + 1).i32(t.face + 1);
        for (int c = 0; c < 3; ++c) w.size(static_cast<std::uint64_t>(t.nodes[c] + 1));
        w.end();
    }
    w.line("$EndElements");
    return text;
}

}  // namespace capmesh::host
