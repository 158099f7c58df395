#include "mesh_checker.h"

#include "predicates.h"

#include <algorithm>
#include <cstdint>
#include <sstream>

namespace capmesh::mesher {

std::vector<std::string> check_mesh(const TriMesh& m, bool require_closed_boundary, size_t limit) {
    std::vector<std::string> problems;
    auto report = [&](const std::string& text) {
        if (problems.size() < limit) problems.push_back(text);
    };
    // Directed edges as sorted 64-bit keys: a std::set of pairs cost 120
    // bytes per triangle, the face mesher's peak memory on a large face.
    auto key = [](int a, int b) { return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b); };
    std::vector<uint64_t> edges;
    edges.reserve(3 * static_cast<size_t>(m.triangle_count()));
    for (int t = 0; t < m.triangle_slots(); ++t) {
        if (!m.alive(t)) continue;
        const auto& x = m.tri(t);
        if (x.v[0] == x.v[1] || x.v[1] == x.v[2] || x.v[0] == x.v[2])
            report("triangle " + std::to_string(t) + " repeats a vertex");
        if (orient2d(m.uv(x.v[0]), m.uv(x.v[1]), m.uv(x.v[2])) <= 0)
            report("triangle " + std::to_string(t) + " is not counter-clockwise in uv (inverted or flat)");
        for (int i = 0; i < 3; ++i) {
            const int a = x.v[static_cast<size_t>((i + 1) % 3)], b = x.v[static_cast<size_t>((i + 2) % 3)];
            edges.push_back(key(a, b));
            const int n = x.nb[static_cast<size_t>(i)];
            if (n == TriMesh::kNone) {
                if (require_closed_boundary && !m.constrained(a, b))
                    report("open edge " + std::to_string(a) + "-" + std::to_string(b) + " of triangle " +
                           std::to_string(t) + " is not a boundary edge");
                continue;
            }
            if (!m.alive(n)) {
                report("triangle " + std::to_string(t) + " points at the dead triangle " + std::to_string(n));
                continue;
            }
            const int j = m.edge_index(n, b, a);
            if (j < 0 || m.tri(n).nb[static_cast<size_t>(j)] != t)
                report("adjacency of triangles " + std::to_string(t) + " and " + std::to_string(n) + " is not symmetric");
        }
        for (int w : x.v) {
            const int vt = m.vertex_triangle(w);
            if (vt == TriMesh::kNone || !m.alive(vt))
                report("vertex " + std::to_string(w) + " has no live incident triangle recorded");
            else {
                const auto& y = m.tri(vt);
                if (y.v[0] != w && y.v[1] != w && y.v[2] != w)
                    report("vertex " + std::to_string(w) + " records a triangle that does not hold it");
            }
        }
    }
    std::sort(edges.begin(), edges.end());
    for (size_t i = 1; i < edges.size(); ++i)
        if (edges[i] == edges[i - 1])
            report("edge " + std::to_string(edges[i] >> 32) + "->" + std::to_string(edges[i] & 0xffffffffu) +
                   " is used twice in one direction");
    auto has = [&](int a, int b) { return std::binary_search(edges.begin(), edges.end(), key(a, b)); };
    m.for_each_constrained([&](int a, int b) {
        if (!has(a, b) && !has(b, a))
            report("boundary edge " + std::to_string(a) + "-" + std::to_string(b) + " is missing from the mesh");
    });
    return problems;
}

}  // namespace capmesh::mesher
