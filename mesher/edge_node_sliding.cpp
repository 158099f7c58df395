#include "edge_node_sliding.h"

#include "quality.h"

#include <cmath>

namespace capmesh::mesher {

namespace {

// The steps tried, as fractions of the segment towards either neighbour.
const double kSteps[] = {0.3, 0.2, 0.1, 0.05};
const double kMaxTurnCos = 0.8660254037844387;  // cos 30 degrees
const double kBandLow = 1 / std::sqrt(2.0), kBandHigh = std::sqrt(2.0);
// A ring's gamma sum must grow by this much for a move to be worth it.
const double kMinGain = 1e-4;
// A ring's smallest angle may not fall below the lesser of this and what it was.
const double kAngleTarget = 40;

struct Slider {
    const KernelView& k;
    std::vector<EdgeMesh>& edges;
    SurfaceMesh& m;
    std::vector<int> ring_start, ring;                      // node -> triangles
    std::vector<std::vector<std::pair<int, int>>> coedges;  // edge -> (face, coedge)

    Slider(const KernelView& kv, std::vector<EdgeMesh>& e, SurfaceMesh& mesh) : k(kv), edges(e), m(mesh) {
        const size_t nodes = m.nodes.p.size();
        ring_start.assign(nodes + 1, 0);
        for (const auto& t : m.triangles)
            for (int v : t) ++ring_start[static_cast<size_t>(v) + 1];
        for (size_t n = 0; n < nodes; ++n) ring_start[n + 1] += ring_start[n];
        ring.resize(static_cast<size_t>(ring_start[nodes]));
        std::vector<int> fill(ring_start.begin(), ring_start.end() - 1);
        for (size_t t = 0; t < m.triangles.size(); ++t)
            for (int v : m.triangles[t]) ring[static_cast<size_t>(fill[static_cast<size_t>(v)]++)] = static_cast<int>(t);
        coedges.resize(edges.size());
        for (int c = 0; c < k.count(CAPMESH_COEDGE); ++c) {
            const capmesh_coedge_info ci = k.coedge(c);
            if (ci.edge >= 0 && static_cast<size_t>(ci.edge) < coedges.size()) coedges[static_cast<size_t>(ci.edge)].push_back({ci.face, c});
        }
    }

    // The outward normal of `face` at a node, with edge node `moved` taken
    // at parameter `t_moved`. False where it has no single uv on the face
    // (a vertex, another face's node) or the surface gives no normal there.
    bool outward_normal(int face, int node, int moved, double t_moved, P3& n) const {
        const auto i = static_cast<size_t>(node);
        double uv[2];
        if (m.nodes.dim[i] == CAPMESH_FACE) {
            if (m.nodes.entity[i] != face) return false;
            uv[0] = m.node_uv[2 * i];
            uv[1] = m.node_uv[2 * i + 1];
        } else if (m.nodes.dim[i] == CAPMESH_EDGE) {
            // Either coedge of a seam gives the same 3D point, so the same normal.
            int coedge = -1;
            for (const auto& [f, c] : coedges[static_cast<size_t>(m.nodes.entity[i])])
                if (f == face) coedge = c;
            capmesh_pcurve_eval pe{};
            const double t = node == moved ? t_moved : m.nodes.param[i];
            if (coedge < 0 || !CAPMESH_SUCCEEDED(k.kernel().eval_pcurve(k.model(), coedge, t, 0, &pe))) return false;
            uv[0] = pe.uv[0];
            uv[1] = pe.uv[1];
        } else {
            return false;
        }
        // The kernel's normal has the face's sense applied: it is outward.
        if (!CAPMESH_SUCCEEDED(k.kernel().face_normal(k.model(), face, uv, n.data()))) return false;
        return std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]);
    }

    P3 position(int node, int moved, const P3& p_moved) const {
        return node == moved ? p_moved : m.nodes.p[static_cast<size_t>(node)];
    }

    P3 triangle_normal(int t, int moved, const P3& p_moved) const {
        const auto& x = m.triangles[static_cast<size_t>(t)];
        const P3 a = position(x[0], moved, p_moved), b = position(x[1], moved, p_moved), c = position(x[2], moved, p_moved);
        return cross(sub(b, a), sub(c, a));
    }

    // Which of a triangle's nodes it faces the outward normal at (bit i for
    // node i), and at which a normal was found at all.
    std::pair<int, int> facing(int t, int moved, double t_moved, const P3& p_moved) const {
        const auto& x = m.triangles[static_cast<size_t>(t)];
        const int face = m.triangle_face[static_cast<size_t>(t)];
        const P3 tn = triangle_normal(t, moved, p_moved);
        int agrees = 0, known = 0;
        for (int i = 0; i < 3; ++i) {
            P3 n;
            if (!outward_normal(face, x[static_cast<size_t>(i)], moved, t_moved, n)) continue;
            known |= 1 << i;
            if (dot(tn, n) > 0) agrees |= 1 << i;
        }
        return {agrees, known};
    }

    double smallest_angle(int t, int moved, const P3& p_moved) const {
        const auto& x = m.triangles[static_cast<size_t>(t)];
        return min_angle_deg(position(x[0], moved, p_moved), position(x[1], moved, p_moved), position(x[2], moved, p_moved));
    }

    double gamma(int t, int moved, const P3& p_moved) const {
        const auto& x = m.triangles[static_cast<size_t>(t)];
        return gamma_quality(position(x[0], moved, p_moved), position(x[1], moved, p_moved), position(x[2], moved, p_moved));
    }

    // |log| of a segment's length over its target: 0 is on target.
    static double band_distance(double length, double target) {
        const double r = length / target;
        if (r >= kBandLow && r <= kBandHigh) return 0;
        return r < kBandLow ? std::log(kBandLow / r) : std::log(r / kBandHigh);
    }

    // Node i of edge e: tries the steps towards both neighbours and keeps
    // the best that passes every test.
    bool slide(int e, size_t i) {
        EdgeMesh& em = edges[static_cast<size_t>(e)];
        const int v = em.nodes[i];
        const auto vi = static_cast<size_t>(v);
        if (m.nodes.dim[vi] != CAPMESH_EDGE) return false;
        const int begin = ring_start[vi], end = ring_start[vi + 1];
        if (begin == end) return false;
        const P3 here = m.nodes.p[vi];
        double worst = 1, sum = 0, angle = 180;
        for (int r = begin; r < end; ++r) {
            const double g = gamma(ring[static_cast<size_t>(r)], -1, here);
            worst = std::min(worst, g);
            sum += g;
            angle = std::min(angle, smallest_angle(ring[static_cast<size_t>(r)], -1, here));
        }
        const double angle_floor = std::min(angle, kAngleTarget);
        const P3& prev = m.nodes.p[static_cast<size_t>(em.nodes[i - 1])];
        const P3& next = m.nodes.p[static_cast<size_t>(em.nodes[i + 1])];
        const double target_prev = 0.5 * (em.target[i - 1] + em.target[i]);
        const double target_next = 0.5 * (em.target[i] + em.target[i + 1]);
        const double band_before = band_distance(norm(sub(here, prev)), target_prev) + band_distance(norm(sub(here, next)), target_next);
        std::vector<std::pair<int, int>> facing_before;
        double best_sum = sum + kMinGain, best_t = 0;
        P3 best_p{};
        bool found = false;
        for (const size_t toward : {i - 1, i + 1})
            for (const double step : kSteps) {
                const double t = em.t[i] + step * (em.t[toward] - em.t[i]);
                capmesh_curve_eval c{};
                if (!CAPMESH_SUCCEEDED(k.kernel().eval_edge(k.model(), e, t, 0, &c))) continue;
                const P3 p{c.p[0], c.p[1], c.p[2]};
                double new_worst = 1, new_sum = 0;
                for (int r = begin; r < end; ++r) {
                    const double g = gamma(ring[static_cast<size_t>(r)], v, p);
                    new_worst = std::min(new_worst, g);
                    new_sum += g;
                }
                if (new_worst < worst || new_sum <= best_sum) continue;
                bool ok = true;
                for (int r = begin; r < end && ok; ++r) ok = smallest_angle(ring[static_cast<size_t>(r)], v, p) >= angle_floor;
                if (!ok) continue;
                const double band_after = band_distance(norm(sub(p, prev)), target_prev) + band_distance(norm(sub(p, next)), target_next);
                if (band_after > band_before + 1e-12) continue;
                for (int r = begin; r < end && ok; ++r) {
                    const int tri = ring[static_cast<size_t>(r)];
                    const P3 a = triangle_normal(tri, -1, here), b = triangle_normal(tri, v, p);
                    ok = dot(a, b) >= kMaxTurnCos * norm(a) * norm(b);
                }
                if (!ok) continue;
                // The normal tests last: they evaluate the surfaces.
                if (facing_before.empty())
                    for (int r = begin; r < end; ++r) facing_before.push_back(facing(ring[static_cast<size_t>(r)], -1, em.t[i], here));
                for (int r = begin; r < end && ok; ++r) {
                    const auto [agrees, known] = facing(ring[static_cast<size_t>(r)], v, t, p);
                    const auto& before = facing_before[static_cast<size_t>(r - begin)];
                    // Every node it faced before it still faces, at one at least.
                    ok = known != 0 && (before.first & ~agrees) == 0 && (agrees != 0 || before.first == 0);
                }
                if (!ok) continue;
                best_sum = new_sum;
                best_t = t;
                best_p = p;
                found = true;
            }
        if (!found) return false;
        m.nodes.p[vi] = best_p;
        m.nodes.param[vi] = best_t;
        m.node_uv[2 * vi] = best_t;
        em.t[i] = best_t;
        return true;
    }
};

}  // namespace

int slide_edge_nodes(const KernelView& k, std::vector<EdgeMesh>& edges, SurfaceMesh& mesh, int passes) {
    Slider s(k, edges, mesh);
    int moves = 0;
    for (int pass = 0; pass < passes; ++pass)
        for (size_t e = 0; e < edges.size(); ++e) {
            const EdgeMesh& em = edges[e];
            if (em.degenerate || em.nodes.size() < 3) continue;
            for (size_t i = 1; i + 1 < em.nodes.size(); ++i) moves += s.slide(static_cast<int>(e), i);
        }
    return moves;
}

}  // namespace capmesh::mesher
