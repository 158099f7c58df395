#include "stl_obj_writers.h"

#include "binary_text.h"
#include "geom/quality.h"

#include <bit>
#include <map>

namespace capmesh::host {

static_assert(std::endian::native == std::endian::little, "binary STL is little-endian");

namespace {

geom::P3 point(const MeshData& m, int64_t n) {
    const auto& p = m.nodes[static_cast<size_t>(n)].p;
    return {p[0], p[1], p[2]};
}

}  // namespace

std::string write_stl(const MeshOutput& o, bool binary) {
    const MeshData& m = o.mesh;
    std::string text;
    RecordWriter w(text, binary);
    if (binary) {
        std::string header = "capmesh binary STL";
        header.resize(80, ' ');
        text += header;
        const auto count = static_cast<std::uint32_t>(m.triangles.size());
        text.append(reinterpret_cast<const char*>(&count), sizeof count);
    } else {
        w.line("solid capmesh");
    }
    for (const auto& t : m.triangles) {
        const geom::P3 a = point(m, t.nodes[0]), b = point(m, t.nodes[1]), c = point(m, t.nodes[2]);
        geom::P3 n = geom::cross(geom::sub(b, a), geom::sub(c, a));
        const double len = geom::norm(n);
        if (len > 0)
            for (double& x : n) x /= len;
        if (binary) {
            for (const auto& v : {n, a, b, c})
                for (double x : v) w.f32(static_cast<float>(x));
            w.u16(0);
            continue;
        }
        text += "facet normal ";
        w.f64(n[0]).f64(n[1]).f64(n[2]).end();
        w.line("outer loop");
        for (const auto& v : {a, b, c}) {
            text += "vertex ";
            w.f64(v[0]).f64(v[1]).f64(v[2]).end();
        }
        w.line("endloop");
        w.line("endfacet");
    }
    if (!binary) w.line("endsolid capmesh");
    return text;
}

std::string write_obj(const MeshOutput& o) {
    const MeshData& m = o.mesh;
    std::string text;
    RecordWriter w(text, false);
    w.line("# capmesh surface mesh: " + std::to_string(m.nodes.size()) + " vertices, " +
           std::to_string(m.triangles.size()) + " triangles");
    for (const auto& n : m.nodes) {
        text += "v ";
        w.f64(n.p[0]).f64(n.p[1]).f64(n.p[2]).end();
    }
    std::map<int, std::vector<size_t>> by_face;
    for (size_t i = 0; i < m.triangles.size(); ++i) by_face[m.triangles[i].face].push_back(i);
    for (const auto& [face, list] : by_face) {
        w.line("g " + o.face_name(face));
        for (size_t i : list) {
            text += "f ";
            for (int c = 0; c < 3; ++c) w.size(static_cast<std::uint64_t>(m.triangles[i].nodes[c] + 1));
            w.end();
        }
    }
    return text;
}

}  // namespace capmesh::host
