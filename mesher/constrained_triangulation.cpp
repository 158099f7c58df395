#include "constrained_triangulation.h"

#include "predicates.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

namespace capmesh::mesher {

int delaunay_swaps_around(TriMesh& m, int v) {
    int swaps = 0;
    std::vector<std::pair<int, int>> stack;  // the edges opposite v, as vertex pairs
    for (int t : m.ring(v)) {
        const auto& x = m.tri(t);
        for (int i = 0; i < 3; ++i)
            if (x.v[static_cast<size_t>(i)] == v)
                stack.push_back({x.v[static_cast<size_t>((i + 1) % 3)], x.v[static_cast<size_t>((i + 2) % 3)]});
    }
    for (int guard = 0; !stack.empty() && guard < 10000; ++guard) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        int i = -1;
        const int t = m.find_edge(a, b, &i);
        if (t == TriMesh::kNone || m.constrained(a, b)) continue;
        const int u = m.tri(t).nb[static_cast<size_t>(i)];
        if (u == TriMesh::kNone) continue;
        const int c = m.tri(t).v[static_cast<size_t>(i)];
        const int j = m.edge_index(u, b, a);
        const int d = m.tri(u).v[static_cast<size_t>(j)];
        if (incircle(m.uv(c), m.uv(a), m.uv(b), m.uv(d)) <= 0) continue;
        if (!m.swap(t, i)) continue;
        ++swaps;
        stack.push_back({a, d});
        stack.push_back({d, b});
    }
    return swaps;
}

void triangulate_domain(TriMesh& m, const std::vector<std::vector<int>>& loops) {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    size_t nodes = 0;
    for (const auto& loop : loops)
        for (int v : loop) {
            for (int k = 0; k < 2; ++k) {
                lo[k] = std::min(lo[k], m.uv(v)[k]);
                hi[k] = std::max(hi[k], m.uv(v)[k]);
            }
            ++nodes;
        }
    if (nodes < 3) throw TriangulationError("the boundary has fewer than 3 nodes");
    const double span = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    if (!(span > 0) || !std::isfinite(span)) throw TriangulationError("the boundary has no extent in uv");
    // A box around everything, as two triangles; its corners are removed at the end.
    const double pad = 0.5 * span;
    const int c0 = m.add_vertex(lo[0] - pad, lo[1] - pad), c1 = m.add_vertex(hi[0] + pad, lo[1] - pad);
    const int c2 = m.add_vertex(hi[0] + pad, hi[1] + pad), c3 = m.add_vertex(lo[0] - pad, hi[1] + pad);
    m.add_triangle(c0, c1, c2);
    m.add_triangle(c0, c2, c3);
    m.build_adjacency();

    int hint = 0;
    for (const auto& loop : loops)
        for (int v : loop) {
            int where = -1;
            const int t = m.locate(m.uv(v), hint, &where);
            if (t == TriMesh::kNone) throw TriangulationError("boundary node " + std::to_string(v) + " fell outside");
            if (where >= 3)
                throw TriangulationError("boundary nodes " + std::to_string(v) + " and " +
                                         std::to_string(m.tri(t).v[static_cast<size_t>(where - 3)]) +
                                         " coincide in uv");
            const bool ok = where < 0 ? m.insert_in_face(t, v) : m.insert_on_edge(t, where, v);
            if (!ok) throw TriangulationError("boundary node " + std::to_string(v) + " could not be inserted");
            delaunay_swaps_around(m, v);
            hint = m.vertex_triangle(v);
        }
    for (const auto& loop : loops)
        for (size_t k = 0; k < loop.size(); ++k) {
            const int a = loop[k], b = loop[(k + 1) % loop.size()];
            if (!m.recover_edge(a, b))
                throw TriangulationError("boundary segment " + std::to_string(a) + "-" + std::to_string(b) +
                                         " cannot be recovered: the boundary crosses itself in uv");
            m.set_constrained(a, b);
        }
    // Inside by parity of boundary crossings, flooding from the box corners.
    std::vector<int> depth(static_cast<size_t>(m.triangle_slots()), -1);
    std::deque<int> queue;
    for (int t = 0; t < m.triangle_slots(); ++t) {
        if (!m.alive(t)) continue;
        for (int w : m.tri(t).v)
            if ((w == c0 || w == c1 || w == c2 || w == c3) && depth[static_cast<size_t>(t)] < 0) {
                depth[static_cast<size_t>(t)] = 0;
                queue.push_back(t);
            }
    }
    // 0-1 BFS: crossing a boundary segment costs one level.
    while (!queue.empty()) {
        const int t = queue.front();
        queue.pop_front();
        const auto& x = m.tri(t);
        for (int i = 0; i < 3; ++i) {
            const int n = x.nb[static_cast<size_t>(i)];
            if (n == TriMesh::kNone) continue;
            const bool wall = m.constrained(x.v[static_cast<size_t>((i + 1) % 3)], x.v[static_cast<size_t>((i + 2) % 3)]);
            const int d = depth[static_cast<size_t>(t)] + (wall ? 1 : 0);
            if (depth[static_cast<size_t>(n)] >= 0 && depth[static_cast<size_t>(n)] <= d) continue;
            depth[static_cast<size_t>(n)] = d;
            if (wall) queue.push_back(n);
            else queue.push_front(n);
        }
    }
    for (int t = 0; t < m.triangle_slots(); ++t)
        if (m.alive(t) && depth[static_cast<size_t>(t)] % 2 == 0) m.kill(t);
    m.rebuild_vertex_map();
    if (m.triangle_count() == 0) throw TriangulationError("no triangle lies inside the boundary");
}

}  // namespace capmesh::mesher
