#include "model_optimizer.h"

#include "shared_chords.h"

#include "geom/quality.h"
#include "geom/surface_facing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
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

using Tri = std::array<int, 3>;

// The ring-move primitive (one test for every move of a node), the flip of
// an edge beside repaired chords, and the one cache of the faces' outward
// normals at the nodes, over the whole model's mesh.
struct ModelOptimizer {
    const KernelView& k;
    std::vector<EdgeMesh>& edges;
    SurfaceMesh& m;
    std::vector<int> ring_start, ring;                      // node -> triangles
    std::vector<std::vector<std::pair<int, int>>> coedges;  // edge -> (face, coedge)
    std::set<std::pair<int, int>> along_edges;              // the mesh edges on model edges, for flips (filled once)

    ModelOptimizer(const KernelView& kv, std::vector<EdgeMesh>& e, SurfaceMesh& mesh) : k(kv), edges(e), m(mesh) {
        index_rings();
        cache.face_node.resize(m.nodes.p.size());
        coedges.resize(edges.size());
        for (int c = 0; c < k.count(CAPMESH_COEDGE); ++c) {
            const capmesh_coedge_info ci = k.coedge(c);
            if (ci.edge >= 0 && static_cast<size_t>(ci.edge) < coedges.size()) coedges[static_cast<size_t>(ci.edge)].push_back({ci.face, c});
        }
    }

    // Node -> triangles, again after flips have changed them.
    void index_rings() {
        const size_t nodes = m.nodes.p.size();
        ring_start.assign(nodes + 1, 0);
        for (const auto& t : m.triangles)
            for (int v : t) ++ring_start[static_cast<size_t>(v) + 1];
        for (size_t n = 0; n < nodes; ++n) ring_start[n + 1] += ring_start[n];
        ring.resize(static_cast<size_t>(ring_start[nodes]));
        std::vector<int> fill(ring_start.begin(), ring_start.end() - 1);
        for (size_t t = 0; t < m.triangles.size(); ++t)
            for (int v : m.triangles[t]) ring[static_cast<size_t>(fill[static_cast<size_t>(v)]++)] = static_cast<int>(t);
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

    // Does triangle x of `face` face the way its surface does? The host's
    // test (geom/surface_facing.h), which the nodes' normals alone do not
    // settle on a strongly curved patch, seeded by the uv its nodes have on
    // the face.
    bool centroid_agrees(const Tri& x, int face, int moved, const double* at_moved, const P3& p_moved) const {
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

    P3 triangle_normal(const Tri& x, int moved, const P3& p_moved) const {
        const P3 a = position(x[0], moved, p_moved), b = position(x[1], moved, p_moved), c = position(x[2], moved, p_moved);
        return cross(sub(b, a), sub(c, a));
    }

    const Tri& tri(int t) const { return m.triangles[static_cast<size_t>(t)]; }
    int face_of(int t) const { return m.triangle_face[static_cast<size_t>(t)]; }

    struct Facing {
        int agrees = 0;     // bit i: the triangle faces the outward normal at node i
        int known = 0;      // bit i: node i has an outward normal on the face
        bool flat = false;  // every node's normal known and within 30 degrees of the triangle's
    };

    Facing facing(const Tri& x, int face, int moved, const double* at_moved, const P3& p_moved) const {
        const P3 tn = triangle_normal(x, moved, p_moved);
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

    // Does a triangle that faced its surface as `was` (at no node, for a new
    // triangle) still face it now? At every node it faced before, and at
    // one at least if it faced one; and, unless the nodes' normals all lie
    // within 30 degrees of it, at its centroid's closest point (the host's
    // test).
    bool still_faces(const Tri& x, int face, int moved, const double* at_moved, const P3& p, const Facing& was) const {
        const Facing now = facing(x, face, moved, at_moved, p);
        if (now.known == 0 || (was.agrees & ~now.agrees) != 0 || (now.agrees == 0 && was.agrees != 0)) return false;
        return now.flat || centroid_agrees(x, face, moved, at_moved, p);
    }

    double smallest_angle(const Tri& x, int moved, const P3& p_moved) const {
        return min_angle_deg(position(x[0], moved, p_moved), position(x[1], moved, p_moved), position(x[2], moved, p_moved));
    }

    double gamma(const Tri& x, int moved, const P3& p_moved) const {
        return gamma_quality(position(x[0], moved, p_moved), position(x[1], moved, p_moved), position(x[2], moved, p_moved));
    }

    // A node's ring before a move: what every move of it is measured against.
    struct Ring {
        int v = -1, begin = 0, end = 0;
        P3 here{};
        double worst = 1, sum = 0, angle_floor = 180;
        std::vector<Facing> facing;  // in ring order, filled by the first move that gets that far
    };

    Ring ring_of(int v) const {
        Ring r;
        const auto vi = static_cast<size_t>(v);
        r.v = v;
        r.begin = ring_start[vi];
        r.end = ring_start[vi + 1];
        r.here = m.nodes.p[vi];
        double angle = 180;
        for (int i = r.begin; i < r.end; ++i) {
            const Tri& x = tri(ring[static_cast<size_t>(i)]);
            const double g = gamma(x, -1, r.here);
            r.worst = std::min(r.worst, g);
            r.sum += g;
            angle = std::min(angle, smallest_angle(x, -1, r.here));
        }
        r.angle_floor = std::min(angle, kAngleTarget);
        return r;
    }

    // The ring-move primitive: the test of every move of a node, v to p (at
    // `at`: its t on its edge, its uv on its face). The move is kept when
    // the ring's gamma sum grows past `floor_sum`, its worst gamma does not
    // fall or stays above 0.7, its smallest angle stays above the lesser of
    // what it was and 40 degrees, no triangle turns by more than 30 degrees,
    // and each still faces its surface (still_faces). Returns the ring's new
    // gamma sum, or -1 when the move is refused. The normal tests last: they
    // evaluate the surfaces.
    double move_gain(Ring& r, const P3& p, const double* at, double floor_sum) const {
        double new_worst = 1, new_sum = 0;
        for (int i = r.begin; i < r.end; ++i) {
            const double g = gamma(tri(ring[static_cast<size_t>(i)]), r.v, p);
            new_worst = std::min(new_worst, g);
            new_sum += g;
        }
        if ((new_worst < r.worst && new_worst < kRelaxedWorst) || new_sum <= floor_sum) return -1;
        for (int i = r.begin; i < r.end; ++i) {
            const Tri& x = tri(ring[static_cast<size_t>(i)]);
            if (smallest_angle(x, r.v, p) < r.angle_floor) return -1;
            const P3 a = triangle_normal(x, -1, r.here), b = triangle_normal(x, r.v, p);
            if (dot(a, b) < kMaxTurnCos * norm(a) * norm(b)) return -1;
        }
        if (r.facing.empty())
            for (int i = r.begin; i < r.end; ++i) {
                const int t = ring[static_cast<size_t>(i)];
                r.facing.push_back(facing(tri(t), face_of(t), -1, nullptr, r.here));
            }
        for (int i = r.begin; i < r.end; ++i) {
            const int t = ring[static_cast<size_t>(i)];
            if (!still_faces(tri(t), face_of(t), r.v, at, p, r.facing[static_cast<size_t>(i - r.begin)])) return -1;
        }
        return new_sum;
    }

    // |log| of a segment's length over its target: 0 is on target.
    static double band_distance(double length, double target) {
        const double ratio = length / target;
        if (ratio >= kBandLow && ratio <= kBandHigh) return 0;
        return ratio < kBandLow ? std::log(kBandLow / ratio) : std::log(ratio / kBandHigh);
    }

    // Node i of edge e: tries the steps towards both neighbours and keeps
    // the best that passes the ring-move test, and keeps the two segments
    // along the edge within their band or no further out than they were.
    bool slide(int e, size_t i) {
        EdgeMesh& em = edges[static_cast<size_t>(e)];
        const int v = em.nodes[i];
        const auto vi = static_cast<size_t>(v);
        if (m.nodes.dim[vi] != CAPMESH_EDGE || ring_start[vi] == ring_start[vi + 1]) return false;
        Ring r = ring_of(v);
        const P3& prev = m.nodes.p[static_cast<size_t>(em.nodes[i - 1])];
        const P3& next = m.nodes.p[static_cast<size_t>(em.nodes[i + 1])];
        const double target_prev = 0.5 * (em.target[i - 1] + em.target[i]);
        const double target_next = 0.5 * (em.target[i] + em.target[i + 1]);
        const double band_before = band_distance(norm(sub(r.here, prev)), target_prev) + band_distance(norm(sub(r.here, next)), target_next);
        double best_sum = r.sum + kMinGain, best_t = 0;
        P3 best_p{};
        bool found = false;
        for (const size_t toward : {i - 1, i + 1})
            for (const double step : kSteps) {
                const double t = em.t[i] + step * (em.t[toward] - em.t[i]);
                capmesh_curve_eval c{};
                if (!CAPMESH_SUCCEEDED(k.kernel().eval_edge(k.model(), e, t, 0, &c))) continue;
                const P3 p{c.p[0], c.p[1], c.p[2]};
                const double band_after = band_distance(norm(sub(p, prev)), target_prev) + band_distance(norm(sub(p, next)), target_next);
                if (band_after > band_before + 1e-12) continue;
                const double sum = move_gain(r, p, &t, best_sum);
                if (sum < 0) continue;
                best_sum = sum;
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
    // its neighbours (else half way there), under the ring-move test.
    bool smooth(int v) {
        const auto vi = static_cast<size_t>(v);
        if (m.nodes.dim[vi] != CAPMESH_FACE || ring_start[vi + 1] - ring_start[vi] < 3) return false;
        const int face = m.nodes.entity[vi];
        Ring r = ring_of(v);
        P3 centre{0, 0, 0};
        int count = 0;
        for (int i = r.begin; i < r.end; ++i) {
            const int t = ring[static_cast<size_t>(i)];
            if (face_of(t) != face) return false;
            for (int w : tri(t)) {
                if (w == v) continue;
                for (int c = 0; c < 3; ++c) centre[static_cast<size_t>(c)] += m.nodes.p[static_cast<size_t>(w)][static_cast<size_t>(c)];
                ++count;
            }
        }
        for (auto& c : centre) c /= count;
        const double seed[2] = {m.node_uv[2 * vi], m.node_uv[2 * vi + 1]};
        for (const double step : {1.0, 0.5}) {
            P3 target;
            for (size_t c = 0; c < 3; ++c) target[c] = r.here[c] + step * (centre[c] - r.here[c]);
            capmesh_face_projection pr{};
            if (!CAPMESH_SUCCEEDED(k.project_near(face, target.data(), seed, &pr))) continue;
            const P3 p{pr.p[0], pr.p[1], pr.p[2]};
            if (move_gain(r, p, pr.uv, r.sum + kMinGain) < 0) continue;
            m.nodes.p[vi] = p;
            forget_normals(v);
            m.node_uv[2 * vi] = pr.uv[0];
            m.node_uv[2 * vi + 1] = pr.uv[1];
            return true;
        }
        return false;
    }

    // Flips, within one face, the edges of the triangles that hold a node of
    // `region` where that raises the pair's smallest angle: never an edge
    // along a model edge, never onto an edge the model's mesh already has
    // (on this face or another), never turning a new triangle against
    // either old one's normal or against its surface (still_faces). Returns
    // the number of flips; the rings are indexed again after any.
    int flip_around(const std::vector<char>& region) {
        auto in_region = [&](const Tri& x) { return region[static_cast<size_t>(x[0])] || region[static_cast<size_t>(x[1])] || region[static_cast<size_t>(x[2])]; };
        auto has_edge = [&](int a, int b) {
            for (int i = ring_start[static_cast<size_t>(a)]; i < ring_start[static_cast<size_t>(a) + 1]; ++i) {
                const Tri& x = tri(ring[static_cast<size_t>(i)]);
                if (x[0] == b || x[1] == b || x[2] == b) return true;
            }
            return false;
        };
        if (along_edges.empty())
            for (const auto& s : m.segments) along_edges.insert({std::min(s[0], s[1]), std::max(s[0], s[1])});
        // The triangles holding a node of the region, in the order of the
        // model's list: those of the region's rings.
        std::vector<int> candidates;
        for (size_t v = 0; v < region.size(); ++v)
            if (region[v])
                for (int i = ring_start[v]; i < ring_start[v + 1]; ++i) candidates.push_back(ring[static_cast<size_t>(i)]);
        std::sort(candidates.begin(), candidates.end());
        candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
        std::vector<char> touched(m.triangles.size(), 0);
        int flips = 0;
        for (const int candidate : candidates) {
            const size_t t1 = static_cast<size_t>(candidate);
            if (touched[t1] || !in_region(m.triangles[t1])) continue;
            for (size_t c = 0; c < 3 && !touched[t1]; ++c) {
                const Tri x = m.triangles[t1];
                const int p = x[c], q = x[(c + 1) % 3], r = x[(c + 2) % 3];
                if (along_edges.count({std::min(p, q), std::max(p, q)})) continue;
                // The other triangle on p -> q, running q -> p on the same face.
                int t2 = -1, s = -1;
                for (int i = ring_start[static_cast<size_t>(q)]; i < ring_start[static_cast<size_t>(q) + 1] && t2 < 0; ++i) {
                    const int u = ring[static_cast<size_t>(i)];
                    if (static_cast<size_t>(u) == t1 || face_of(u) != face_of(static_cast<int>(t1)) || touched[static_cast<size_t>(u)]) continue;
                    const Tri& y = tri(u);
                    for (size_t d = 0; d < 3; ++d)
                        if (y[d] == q && y[(d + 1) % 3] == p) t2 = u, s = y[(d + 2) % 3];
                }
                if (t2 < 0 || r == s || has_edge(r, s)) continue;
                const Tri u1 = {r, p, s}, u2 = {s, q, r};
                const P3 n1 = triangle_normal(x, -1, {}), n2 = triangle_normal(tri(t2), -1, {});
                const P3 both = {n1[0] + n2[0], n1[1] + n2[1], n1[2] + n2[2]};
                const P3 v1 = triangle_normal(u1, -1, {}), v2 = triangle_normal(u2, -1, {});
                if (!(dot(v1, n1) > 0 && dot(v1, n2) > 0 && dot(v2, n1) > 0 && dot(v2, n2) > 0 && dot(v1, both) > 0)) continue;
                if (std::min(smallest_angle(u1, -1, {}), smallest_angle(u2, -1, {})) <=
                    std::min(smallest_angle(x, -1, {}), smallest_angle(tri(t2), -1, {})) + 1e-6)
                    continue;
                const int face = face_of(t2);
                if (!still_faces(u1, face, -1, nullptr, {}, {}) || !still_faces(u2, face, -1, nullptr, {}, {})) continue;
                m.triangles[t1] = u1;
                m.triangles[static_cast<size_t>(t2)] = u2;
                touched[t1] = touched[static_cast<size_t>(t2)] = 1;
                ++flips;
            }
        }
        if (flips > 0) index_rings();
        return flips;
    }
};

// The face nodes of the triangles that hold one of the nodes `added` by the
// chord splits: where the splits left thin triangles.
std::vector<char> repair_region(const SurfaceMesh& m, const std::vector<int>& added) {
    std::vector<char> is_added(m.nodes.p.size(), 0), region(m.nodes.p.size(), 0);
    for (int n : added) is_added[static_cast<size_t>(n)] = 1;
    for (const auto& x : m.triangles)
        if (is_added[static_cast<size_t>(x[0])] || is_added[static_cast<size_t>(x[1])] || is_added[static_cast<size_t>(x[2])])
            for (int n : x)
                if (m.nodes.dim[static_cast<size_t>(n)] == CAPMESH_FACE) region[static_cast<size_t>(n)] = 1;
    return region;
}

}  // namespace

ModelRepairs optimize_model(const KernelView& k, std::vector<EdgeMesh>& edges, SurfaceMesh& mesh, const ModelPasses& how) {
    ModelRepairs done;
    const std::vector<int> added = split_shared_chords(k, mesh);
    for (int n : added) {
        const int face = mesh.nodes.entity[static_cast<size_t>(n)];
        for (auto& f : mesh.faces)
            if (f.face == face) ++f.chord_splits;
    }
    done.chord_splits = static_cast<int>(added.size());
    if (!how.slide_edges && added.empty()) return done;
    ModelOptimizer s(k, edges, mesh);
    // A node is tried only when a node of its ring has moved since it was
    // last tried: the others would find what they found before. Face nodes,
    // which their face's optimizer left where it wanted them, are tried
    // only once an edge node beside them has moved (a face node's move
    // wakes only the edge nodes beside it: letting face nodes wake each
    // other cost A319 15 % more instructions for 0.0003 of the bearing's
    // mean gamma), or while they are in the region a chord split left.
    std::vector<char> region = repair_region(mesh, added);
    std::vector<char> active(mesh.nodes.p.size(), 0), next(mesh.nodes.p.size(), 0);
    for (size_t v = 0; v < active.size(); ++v) active[v] = (how.slide_edges && mesh.nodes.dim[v] != CAPMESH_FACE) || region[v];
    auto moved = [&](int v) {
        const bool face_node = mesh.nodes.dim[static_cast<size_t>(v)] == CAPMESH_FACE;
        for (int r = s.ring_start[static_cast<size_t>(v)]; r < s.ring_start[static_cast<size_t>(v) + 1]; ++r)
            for (int w : mesh.triangles[static_cast<size_t>(s.ring[static_cast<size_t>(r)])]) {
                const bool edge_node = mesh.nodes.dim[static_cast<size_t>(w)] != CAPMESH_FACE;
                if ((edge_node && how.slide_edges) || (!face_node && !edge_node) || region[static_cast<size_t>(w)])
                    active[static_cast<size_t>(w)] = next[static_cast<size_t>(w)] = 1;  // later in this pass too
            }
    };
    for (int pass = 0; pass < how.passes; ++pass) {
        int changed = 0;
        if (!added.empty()) {
            const int flips = s.flip_around(region);
            done.flips += flips;
            changed += flips;
            if (flips > 0) {
                region = repair_region(mesh, added);
                for (size_t v = 0; v < region.size(); ++v) active[v] = active[v] || region[v];
            }
        }
        if (how.slide_edges)
            for (size_t e = 0; e < edges.size(); ++e) {
                const EdgeMesh& em = edges[e];
                if (em.degenerate || em.nodes.size() < 3) continue;
                for (size_t i = 1; i + 1 < em.nodes.size(); ++i)
                    if (active[static_cast<size_t>(em.nodes[i])] && s.slide(static_cast<int>(e), i)) {
                        moved(em.nodes[i]);
                        ++changed;
                        ++done.moves;
                    }
            }
        for (size_t v = 0; v < mesh.nodes.p.size(); ++v)
            if (active[v] && s.smooth(static_cast<int>(v))) {
                moved(static_cast<int>(v));
                ++changed;
                ++done.moves;
            }
        if (changed == 0) break;
        active.swap(next);
        std::fill(next.begin(), next.end(), 0);
    }
    return done;
}

}  // namespace capmesh::mesher
