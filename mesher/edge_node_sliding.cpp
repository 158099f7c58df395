#include "edge_node_sliding.h"

#include "geom/surface_facing.h"

#include "geom/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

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
// A move may lower a ring's worst gamma while it stays above this, when the
// ring's sum grows.
const double kRelaxedWorst = 0.7;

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
        cache.face_node.resize(nodes);
        coedges.resize(edges.size());
        for (int c = 0; c < k.count(CAPMESH_COEDGE); ++c) {
            const capmesh_coedge_info ci = k.coedge(c);
            if (ci.edge >= 0 && static_cast<size_t>(ci.edge) < coedges.size()) coedges[static_cast<size_t>(ci.edge)].push_back({ci.face, c});
        }
    }

    // The uv on `face` of a node, with node `moved` taken at `at_moved` (its
    // t on an edge, its uv on a face). False where it has no single uv on
    // the face (a vertex, another face's node).
    bool uv_on_face(int face, int node, int moved, const double* at_moved, double uv[2]) const {
        const auto i = static_cast<size_t>(node);
        if (m.nodes.dim[i] == CAPMESH_FACE) {
            if (m.nodes.entity[i] != face) return false;
            uv[0] = node == moved ? at_moved[0] : m.node_uv[2 * i];
            uv[1] = node == moved ? at_moved[1] : m.node_uv[2 * i + 1];
            return true;
        }
        if (m.nodes.dim[i] != CAPMESH_EDGE) return false;
        // Either coedge of a seam gives the same 3D point, so the same normal.
        int coedge = -1;
        for (const auto& [f, c] : coedges[static_cast<size_t>(m.nodes.entity[i])])
            if (f == face) coedge = c;
        capmesh_pcurve_eval pe{};
        const double t = node == moved ? at_moved[0] : m.nodes.param[i];
        if (coedge < 0 || !CAPMESH_SUCCEEDED(k.kernel().eval_pcurve(k.model(), coedge, t, 0, &pe))) return false;
        uv[0] = pe.uv[0];
        uv[1] = pe.uv[1];
        return true;
    }

    // The outward normal of `face` at a node (see uv_on_face); false where
    // the node has no uv there or the surface gives no normal.
    // Unmoved nodes' normals come from the cache.
    bool outward_normal(int face, int node, int moved, const double* at_moved, P3& n) const {
        if (node == moved) return evaluate_normal(face, node, moved, at_moved, n);
        const auto i = static_cast<size_t>(node);
        const bool own = m.nodes.dim[i] == CAPMESH_FACE;
        if (own && m.nodes.entity[i] != face) return false;
        NormalCache::Entry* e = own ? &cache.face_node[i] : &cache.edge_node[NormalCache::key(node, face)];
        if (e->state == NormalCache::kUnknown) {
            P3 x;
            e->state = evaluate_normal(face, node, -1, nullptr, x) ? NormalCache::kFound : NormalCache::kNone;
            for (int c = 0; c < 3; ++c) e->n[static_cast<size_t>(c)] = static_cast<float>(x[static_cast<size_t>(c)]);
        }
        for (int c = 0; c < 3; ++c) n[static_cast<size_t>(c)] = e->n[static_cast<size_t>(c)];
        return e->state == NormalCache::kFound;
    }

    bool evaluate_normal(int face, int node, int moved, const double* at_moved, P3& n) const {
        double uv[2];
        if (!uv_on_face(face, node, moved, at_moved, uv)) return false;
        // The kernel's normal has the face's sense applied: it is outward.
        if (!CAPMESH_SUCCEEDED(k.kernel().face_normal(k.model(), face, uv, n.data()))) return false;
        return std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]);
    }

    // The outward normals at nodes, evaluated once per position: each node
    // is in about six rings, tried before and after every candidate move.
    // Floats: the tests only compare signs and angles of 30 degrees.
    struct NormalCache {
        enum State : char { kUnknown, kFound, kNone };
        struct Entry {
            std::array<float, 3> n{};
            State state = kUnknown;
        };
        static uint64_t key(int node, int face) { return static_cast<uint64_t>(node) << 32 | static_cast<uint32_t>(face); }
        std::vector<Entry> face_node;                    // by node, on its own face
        std::unordered_map<uint64_t, Entry> edge_node;  // by (node, face): the few nodes on edges
    };
    mutable NormalCache cache;

    void forget_normals(int node) {
        const auto i = static_cast<size_t>(node);
        if (m.nodes.dim[i] == CAPMESH_FACE) {
            cache.face_node[i].state = NormalCache::kUnknown;
            return;
        }
        for (const auto& fc : coedges[static_cast<size_t>(m.nodes.entity[i])]) cache.edge_node.erase(NormalCache::key(node, fc.first));
    }

    // Does triangle t face the way its surface does? The host's test
    // (geom/surface_facing.h), which the nodes' normals alone do not settle
    // on a strongly curved patch, seeded by the uv its nodes have on the face.
    bool centroid_agrees(int t, int moved, const double* at_moved, const P3& p_moved) const {
        const auto& x = m.triangles[static_cast<size_t>(t)];
        const int face = m.triangle_face[static_cast<size_t>(t)];
        double uv[3][2];
        std::array<const double*, 3> seeds{};
        for (size_t c = 0; c < 3; ++c)
            if (uv_on_face(face, x[c], moved, at_moved, uv[c])) seeds[c] = uv[c];
        return triangle_facing(k, face, position(x[0], moved, p_moved), position(x[1], moved, p_moved),
                               position(x[2], moved, p_moved), seeds)
                   .facing != geom::Facing::against;
    }

    P3 position(int node, int moved, const P3& p_moved) const {
        return node == moved ? p_moved : m.nodes.p[static_cast<size_t>(node)];
    }

    P3 triangle_normal(int t, int moved, const P3& p_moved) const {
        const auto& x = m.triangles[static_cast<size_t>(t)];
        const P3 a = position(x[0], moved, p_moved), b = position(x[1], moved, p_moved), c = position(x[2], moved, p_moved);
        return cross(sub(b, a), sub(c, a));
    }

    struct Facing {
        int agrees = 0;     // bit i: the triangle faces the outward normal at node i
        int known = 0;      // bit i: node i has an outward normal on the face
        bool flat = false;  // every node's normal known and within 30 degrees of the triangle's
    };

    Facing facing(int t, int moved, const double* at_moved, const P3& p_moved) const {
        const auto& x = m.triangles[static_cast<size_t>(t)];
        const int face = m.triangle_face[static_cast<size_t>(t)];
        const P3 tn = triangle_normal(t, moved, p_moved);
        const double length = norm(tn);
        Facing f;
        f.flat = true;
        for (int i = 0; i < 3; ++i) {
            P3 n;
            if (!outward_normal(face, x[static_cast<size_t>(i)], moved, at_moved, n)) {
                f.flat = false;
                continue;
            }
            f.known |= 1 << i;
            const double d = dot(tn, n);
            if (d > 0) f.agrees |= 1 << i;
            f.flat = f.flat && d >= kMaxTurnCos * length * norm(n);
        }
        return f;
    }

    // After node v's move to p (at `at_moved`), does every triangle of its
    // ring (from `begin` to `end`) still face its face's outward normal at
    // every node it faced before (`before`, in ring order), and at one at
    // least? And, unless the nodes' normals all lie within 30 degrees of it,
    // at its centroid's closest point (the host's test)?
    bool ring_faces_outward(int v, int begin, int end, const double* at_moved, const P3& p, const std::vector<Facing>& before) const {
        for (int r = begin; r < end; ++r) {
            const Facing now = facing(ring[static_cast<size_t>(r)], v, at_moved, p);
            const Facing& was = before[static_cast<size_t>(r - begin)];
            if (now.known == 0 || (was.agrees & ~now.agrees) != 0 || (now.agrees == 0 && was.agrees != 0)) return false;
            if (!now.flat && !centroid_agrees(ring[static_cast<size_t>(r)], v, at_moved, p)) return false;
        }
        return true;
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
        std::vector<Facing> facing_before;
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
                if ((new_worst < worst && new_worst < kRelaxedWorst) || new_sum <= best_sum) continue;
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
                    for (int r = begin; r < end; ++r) facing_before.push_back(facing(ring[static_cast<size_t>(r)], -1, nullptr, here));
                if (!ring_faces_outward(v, begin, end, &t, p, facing_before)) continue;
                best_sum = new_sum;
                best_t = t;
                best_p = p;
                found = true;
            }
        if (!found) return false;
        m.nodes.p[vi] = best_p;
        forget_normals(v);
        m.nodes.param[vi] = best_t;
        m.node_uv[2 * vi] = best_t;
        em.t[i] = best_t;
        return true;
    }

    // Face node v: moves it to the surface point nearest the 3D centroid of
    // its neighbours, under the same tests as a slide. The faces' own
    // optimizer smoothed it against edge nodes that have slid since.
    bool smooth(int v) {
        const auto vi = static_cast<size_t>(v);
        if (m.nodes.dim[vi] != CAPMESH_FACE) return false;
        const int begin = ring_start[vi], end = ring_start[vi + 1];
        if (end - begin < 3) return false;
        const int face = m.nodes.entity[vi];
        const P3 here = m.nodes.p[vi];
        P3 centre{0, 0, 0};
        int count = 0;
        double worst = 1, sum = 0, angle = 180;
        for (int r = begin; r < end; ++r) {
            const int tri = ring[static_cast<size_t>(r)];
            if (m.triangle_face[static_cast<size_t>(tri)] != face) return false;
            worst = std::min(worst, gamma(tri, -1, here));
            sum += gamma(tri, -1, here);
            angle = std::min(angle, smallest_angle(tri, -1, here));
            for (int w : m.triangles[static_cast<size_t>(tri)]) {
                if (w == v) continue;
                for (int c = 0; c < 3; ++c) centre[static_cast<size_t>(c)] += m.nodes.p[static_cast<size_t>(w)][static_cast<size_t>(c)];
                ++count;
            }
        }
        for (auto& c : centre) c /= count;
        const double angle_floor = std::min(angle, kAngleTarget);
        // The whole way to the centroid, else half of it.
        ring_before.clear();
        for (const double step : {1.0, 0.5}) {
            P3 target;
            for (int c = 0; c < 3; ++c)
                target[static_cast<size_t>(c)] = here[static_cast<size_t>(c)] + step * (centre[static_cast<size_t>(c)] - here[static_cast<size_t>(c)]);
            if (try_move(v, face, target, worst, sum, angle_floor)) return true;
        }
        return false;
    }

    // Moves face node v to the surface point nearest `target` if that
    // passes the tests of a slide; `worst`, `sum` and `angle_floor` are its
    // ring's before the move, `ring_before` its triangles' facing (filled
    // here when empty).
    std::vector<Facing> ring_before;
    bool try_move(int v, int face, const P3& target, double worst, double sum, double angle_floor) {
        const auto vi = static_cast<size_t>(v);
        const int begin = ring_start[vi], end = ring_start[vi + 1];
        const P3 here = m.nodes.p[vi];
        const double seed[2] = {m.node_uv[2 * vi], m.node_uv[2 * vi + 1]};
        capmesh_face_projection pr{};
        if (!CAPMESH_SUCCEEDED(k.project_near(face, target.data(), seed, &pr))) return false;
        const P3 p{pr.p[0], pr.p[1], pr.p[2]};
        double new_worst = 1, new_sum = 0;
        for (int r = begin; r < end; ++r) {
            const double g = gamma(ring[static_cast<size_t>(r)], v, p);
            new_worst = std::min(new_worst, g);
            new_sum += g;
        }
        if ((new_worst < worst && new_worst < kRelaxedWorst) || new_sum <= sum + kMinGain) return false;
        for (int r = begin; r < end; ++r) {
            const int tri = ring[static_cast<size_t>(r)];
            if (smallest_angle(tri, v, p) < angle_floor) return false;
            const P3 a = triangle_normal(tri, -1, here), b = triangle_normal(tri, v, p);
            if (dot(a, b) < kMaxTurnCos * norm(a) * norm(b)) return false;
        }
        if (ring_before.empty())
            for (int r = begin; r < end; ++r) ring_before.push_back(facing(ring[static_cast<size_t>(r)], -1, nullptr, here));
        if (!ring_faces_outward(v, begin, end, pr.uv, p, ring_before)) return false;
        m.nodes.p[vi] = p;
        forget_normals(v);
        m.node_uv[2 * vi] = pr.uv[0];
        m.node_uv[2 * vi + 1] = pr.uv[1];
        return true;
    }
};

}  // namespace

int slide_edge_nodes(const KernelView& k, std::vector<EdgeMesh>& edges, SurfaceMesh& mesh, int passes) {
    Slider s(k, edges, mesh);
    // A node is tried only when a node of its ring has moved since it was
    // last tried: the others would find what they found before. Face nodes,
    // which their face's optimizer left where it wanted them, are tried
    // only once an edge node beside them has moved (a face node's move
    // wakes only the edge nodes beside it: letting face nodes wake each
    // other cost A319 15 % more instructions for 0.0003 of the bearing's
    // mean gamma).
    std::vector<char> active(mesh.nodes.p.size(), 1), next(mesh.nodes.p.size(), 0);
    for (size_t v = 0; v < active.size(); ++v) active[v] = mesh.nodes.dim[v] != CAPMESH_FACE;
    auto moved = [&](int v) {
        const bool face_node = mesh.nodes.dim[static_cast<size_t>(v)] == CAPMESH_FACE;
        for (int r = s.ring_start[static_cast<size_t>(v)]; r < s.ring_start[static_cast<size_t>(v) + 1]; ++r)
            for (int w : mesh.triangles[static_cast<size_t>(s.ring[static_cast<size_t>(r)])])
                if (!face_node || mesh.nodes.dim[static_cast<size_t>(w)] != CAPMESH_FACE)
                    active[static_cast<size_t>(w)] = next[static_cast<size_t>(w)] = 1;  // later in this pass too
    };
    int moves = 0;
    for (int pass = 0; pass < passes; ++pass) {
        int moved_now = 0;
        for (size_t e = 0; e < edges.size(); ++e) {
            const EdgeMesh& em = edges[e];
            if (em.degenerate || em.nodes.size() < 3) continue;
            for (size_t i = 1; i + 1 < em.nodes.size(); ++i)
                if (active[static_cast<size_t>(em.nodes[i])] && s.slide(static_cast<int>(e), i)) {
                    moved(em.nodes[i]);
                    ++moved_now;
                }
        }
        for (size_t v = 0; v < mesh.nodes.p.size(); ++v)
            if (active[v] && s.smooth(static_cast<int>(v))) {
                moved(static_cast<int>(v));
                ++moved_now;
            }
        moves += moved_now;
        if (moved_now == 0) break;
        active.swap(next);
        std::fill(next.begin(), next.end(), 0);
    }
    return moves;
}

}  // namespace capmesh::mesher
