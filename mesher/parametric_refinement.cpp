#include "parametric_refinement.h"

#include "constrained_triangulation.h"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace capmesh::mesher {

namespace {
struct Entry {
    double length;
    int a, b;
    bool operator<(const Entry& o) const { return length < o.length; }
};
}  // namespace

RefinementStats refine_longest_shortest(TriMesh& m, const EdgeLength& measure, int max_vertices,
                                        const std::function<void(int)>& on_vertex) {
    RefinementStats stats;
    // Vertices never move and their ids are never reused, so an edge's length
    // is measured once: each measure costs surface and curvature evaluations,
    // and the passes below met every surviving edge again.
    std::unordered_map<std::uint64_t, double> known;
    known.reserve(static_cast<size_t>(4 * m.vertex_count()));
    auto length = [&](int a, int b) {
        if (a > b) std::swap(a, b);
        const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
                                  static_cast<std::uint32_t>(b);
        auto [it, fresh] = known.try_emplace(key, 0.0);
        if (fresh) it->second = measure(m.uv(a), m.uv(b));
        return it->second;
    };
    const double too_long = std::sqrt(2.0), too_short = 1 / std::sqrt(2.0);
    // Passes over the edges sorted by length: the longest are split first,
    // then the shortest collapsed, until a pass changes nothing.
    for (int pass = 0; pass < 40; ++pass) {
        std::vector<Entry> edges;
        for (int t = 0; t < m.triangle_slots(); ++t) {
            if (!m.alive(t)) continue;
            const auto& x = m.tri(t);
            for (int i = 0; i < 3; ++i) {
                const int a = x.v[static_cast<size_t>((i + 1) % 3)], b = x.v[static_cast<size_t>((i + 2) % 3)];
                if (a < b && !m.constrained(a, b)) edges.push_back({length(a, b), a, b});
            }
        }
        std::sort(edges.begin(), edges.end());
        int changes = 0;
        for (auto e = edges.rbegin(); e != edges.rend() && e->length > too_long; ++e) {
            if (m.vertex_count() >= max_vertices) break;
            int i;
            int t = m.find_edge(e->a, e->b, &i);
            if (t == TriMesh::kNone) t = m.find_edge(e->b, e->a, &i);
            if (t == TriMesh::kNone) continue;  // gone with an earlier split
            const double* pa = m.uv(e->a);
            const double* pb = m.uv(e->b);
            const int v = m.add_vertex(0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]));
            if (!m.insert_on_edge(t, i, v)) continue;
            ++stats.splits;
            ++changes;
            stats.swaps += delaunay_swaps_around(m, v);
            if (on_vertex) on_vertex(v);
        }
        for (const Entry& e : edges) {
            if (e.length >= too_short) break;
            int i;
            const int t = m.find_edge(e.a, e.b, &i);
            if (t == TriMesh::kNone || length(e.a, e.b) >= too_short) continue;
            // Remove either end (collapse(t, i) removes b, the reverse edge
            // removes a), but only if no edge of the result grows too long:
            // that keeps the loop from oscillating between splits and collapses.
            auto stays_short = [&](int keep, int gone) {
                for (int r : m.ring(gone))
                    for (int w : m.tri(r).v)
                        if (w != keep && w != gone && length(keep, w) > too_long) return false;
                return true;
            };
            int j;
            const int u = m.find_edge(e.b, e.a, &j);
            if ((stays_short(e.a, e.b) && m.collapse(t, i)) ||
                (u != TriMesh::kNone && stays_short(e.b, e.a) && m.collapse(u, j))) {
                ++stats.collapses;
                ++changes;
            }
        }
        if (changes == 0) break;
    }
    return stats;
}

}  // namespace capmesh::mesher
