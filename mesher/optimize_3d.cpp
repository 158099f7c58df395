#include "optimize_3d.h"

#include "predicates.h"
#include "geom/quality.h"
#include "geom/surface_facing.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

namespace capmesh::mesher {

namespace {


P3 at(const FaceMesh& m, int v) { return m.xyz[static_cast<size_t>(v)]; }

double tri_quality(const FaceMesh& m, int a, int b, int c) { return gamma_quality(at(m, a), at(m, b), at(m, c)); }

}  // namespace

namespace {

// du x dv at vertex v, null where the surface is singular there or cannot
// be evaluated; kept in the mesh's cache with the uv it was evaluated at, so
// the front's and the optimizer's tests of the same corner evaluate it once
// per position.
const P3* corner_du_dv(const KernelView& k, const FaceMesh& m, int v) {
    // On a ridge the surface has a normal for each flank; the triangle's
    // other corners and its centre still test it.
    if (m.is_pinned(v)) return nullptr;
    const double* uv = m.uv.uv(v);
    auto& cache = m.corner_normals;
    if (static_cast<size_t>(v) >= cache.size()) cache.resize(std::max<size_t>(static_cast<size_t>(v) + 1, 2 * cache.size()));
    FaceMesh::CornerNormal& e = cache[static_cast<size_t>(v)];
    if (e.state == FaceMesh::CornerNormal::kUnknown || e.uv[0] != uv[0] || e.uv[1] != uv[1]) {
        e.uv = {uv[0], uv[1]};
        e.state = FaceMesh::CornerNormal::kSingular;
        capmesh_surface_eval s{};
        if (CAPMESH_SUCCEEDED(k.kernel().eval_face(k.model(), m.face, uv, 1, &s))) {
            const P3 du{s.du[0], s.du[1], s.du[2]}, dv{s.dv[0], s.dv[1], s.dv[2]};
            const double scale = norm(du) + norm(dv);
            e.n = cross(du, dv);
            if (norm(e.n) > 1e-6 * scale * scale) e.state = FaceMesh::CornerNormal::kRegular;
        }
    }
    return e.state == FaceMesh::CornerNormal::kRegular ? &e.n : nullptr;
}

// Corner normals (du x dv) within this angle of each other: the surface
// turns less than that between the triangle's corners.
constexpr double kNormalConeDeg = 30;
constexpr double kAreaScaleRatio = 1.5;

bool agrees(const KernelView& k, const FaceMesh& m, int a, int b, int c) {
    const P3 t = cross(sub(at(m, b), at(m, a)), sub(at(m, c), at(m, a)));
    // At the corners where the surface is regular (at a singular point the
    // normal is only a regularized average): near a pole or an apex a
    // triangle can span most of the period in uv while being small in 3D,
    // and its uv centroid then lies on the other side of the surface.
    // (Copied: the next corner's lookup may grow the cache.)
    std::optional<P3> corner[3];
    for (int i = 0; i < 3; ++i) {
        const P3* n = corner_du_dv(k, m, i == 0 ? a : i == 1 ? b : c);
        if (!n) continue;
        if (!(dot(t, *n) > 0)) return false;
        corner[i] = *n;
    }
    // Where the three corners are regular, their normals lie within
    // kNormalConeDeg of each other and the parametrization's area scale
    // |du x dv| differs between them by less than kAreaScaleRatio, the
    // triangle that faces all three faces the surface between them too: the
    // centre's normal is not evaluated. (A surface folded over itself
    // between the corners, as a patch whose derivative nearly vanishes
    // along a line, shows that scale collapse there.)
    static const double cone = std::cos(kNormalConeDeg * 3.14159265358979323846 / 180);
    if (corner[0] && corner[1] && corner[2]) {
        const double s0 = norm(*corner[0]), s1 = norm(*corner[1]), s2 = norm(*corner[2]);
        auto close = [&](int i, int j, double si, double sj) { return dot(*corner[i], *corner[j]) >= cone * si * sj; };
        const double lo = std::min({s0, s1, s2}), hi = std::max({s0, s1, s2});
        if (hi < kAreaScaleRatio * lo && close(0, 1, s0, s1) && close(1, 2, s1, s2) && close(0, 2, s0, s2)) return true;
    }
    // uv counter-clockwise is du x dv; the outward normal carries the sense.
    const double sense = m.sense;
    const double centre[2] = {(m.uv.uv(a)[0] + m.uv.uv(b)[0] + m.uv.uv(c)[0]) / 3,
                              (m.uv.uv(a)[1] + m.uv.uv(b)[1] + m.uv.uv(c)[1]) / 3};
    double n[3];
    return !(CAPMESH_SUCCEEDED(k.kernel().face_normal(k.model(), m.face, centre, n)) &&
             !(sense * (t[0] * n[0] + t[1] * n[1] + t[2] * n[2]) > 0));
}

// Which triangles a swap or a collapse may make in place of the ones it
// removes (`removed`, `made`).
enum class Replace {
    agreeing,  // only triangles that agree with the surface (agrees())
    // Also triangles that do not, no more of them than it removes, each
    // facing the surface at its closest point (the host's test). Where the
    // front gave up (on a strip bent through a right angle within a
    // triangle, no triangle of the vertices left has its corners' normals
    // on its side) it keeps the boundary's triangulation, needles of 2-4
    // degrees on propeller_and_shaft's blades, that nothing could change
    // otherwise. Elsewhere, where every triangle agrees, it is `agreeing`.
    no_more_disowned,
};

using Triple = std::array<int, 3>;

bool may_replace(const KernelView& k, const FaceMesh& m, std::span<const Triple> removed, std::span<const Triple> made,
                 Replace rule) {
    int disowned = 0;
    for (const auto& v : made) disowned += !agrees(k, m, v[0], v[1], v[2]);
    if (disowned == 0) return true;
    if (rule == Replace::agreeing) return false;
    for (const auto& v : removed) disowned -= !agrees(k, m, v[0], v[1], v[2]);
    if (disowned > 0) return false;
    return std::all_of(made.begin(), made.end(), [&](const Triple& v) { return agrees_at_closest_point(k, m, v[0], v[1], v[2]); });
}

}  // namespace

bool agrees_with_surface(const KernelView& k, const FaceMesh& m, int a, int b, int c) { return agrees(k, m, a, b, c); }

bool agrees_at_closest_point(const KernelView& k, const FaceMesh& m, int a, int b, int c) {
    // The host's test (geom/surface_facing.h), on the triangle as seen from
    // outside, seeded as the host seeds it: by the uv of its corners that are
    // the face's own nodes. A node on an edge carries no uv of this face in
    // the mesh the host judges; seeded by its uv here, a triangle of edge
    // nodes alone was judged on its own sheet where the host takes the
    // closest point, and a face the host finds inverted passed as clean.
    P3 pa = at(m, a), pb = at(m, b), pc = at(m, c);
    auto own = [&](int v) { return m.node[static_cast<size_t>(v)] < 0 ? m.uv.uv(v) : nullptr; };
    const double *ua = own(a), *ub = own(b), *uc = own(c);
    if (m.sense < 0) {
        std::swap(pb, pc);
        std::swap(ub, uc);
    }
    return triangle_facing(k, m.face, pa, pb, pc, {ua, ub, uc}).facing != Facing::against;
}

namespace {

// Below this minimum angle, a triangle's free vertices are moved to open it.
// Smoothing towards the centroid evens the ring's shapes on average; the few
// triangles it leaves under 40 degrees are what a solver sees as the worst.
constexpr double kAngleTargetDeg = 40;
// A ring whose smallest angle is within a few degrees of the target (from
// kAngleAllowanceFromDeg) may give a little of its gamma sum and of its
// worst gamma (not below kAngleGammaFloor) for a larger smallest angle: at a
// cylinder's corners the last degree cost 0.007 of a ring's sum, where
// Gmsh's front ends above 40. Further below, the shapes are set by the
// boundary (a blade's tip) and the trade would cost its mean quality.
constexpr double kAngleAllowanceFromDeg = 35;
constexpr double kAngleSumAllowance = 0.01, kAngleWorstAllowance = 0.03, kAngleGammaFloor = 0.8;
// Below this smallest angle, a ring may lose its interior vertex.
constexpr double kNeedleDeg = 15;
// Below this gamma, a triangle's free vertices are moved to even it.
constexpr double kGammaTarget = 0.9;
// The smallest angle a quality mesh keeps, and the passes a face holding a
// triangle under it gets beyond the ones asked for.
constexpr int kSliverPasses = 2;

// A move by a 3D vector w tangent at uv, landed on the surface: where the
// surface is regular, w maps to uv through the first fundamental form and
// one evaluation gives the point, at a fraction of a projection's cost;
// where it is singular (a pole, an apex), from + w is projected instead.
class TangentStep {
public:
    TangentStep(const KernelView& k, int face, const double uv[2], const P3& p) : k_(k), face_(face), p_(p) {
        uv_[0] = uv[0], uv_[1] = uv[1];
        if (!CAPMESH_SUCCEEDED(k.kernel().eval_face(k.model(), face, uv, 1, &here_))) return;
        const P3 du{here_.du[0], here_.du[1], here_.du[2]}, dv{here_.dv[0], here_.dv[1], here_.dv[2]};
        E_ = dot(du, du), F_ = dot(du, dv), G_ = dot(dv, dv), det_ = E_ * G_ - F_ * F_;
        if (!(det_ > 1e-6 * (E_ + G_) * (E_ + G_))) det_ = 0;
    }
    bool to(const P3& w, capmesh_face_projection& out) const {
        if (det_ > 0) {
            const double wu = w[0] * here_.du[0] + w[1] * here_.du[1] + w[2] * here_.du[2];
            const double wv = w[0] * here_.dv[0] + w[1] * here_.dv[1] + w[2] * here_.dv[2];
            out.uv[0] = uv_[0] + (G_ * wu - F_ * wv) / det_;
            out.uv[1] = uv_[1] + (E_ * wv - F_ * wu) / det_;
            capmesh_surface_eval there{};
            if (!CAPMESH_SUCCEEDED(k_.kernel().eval_face(k_.model(), face_, out.uv, 0, &there))) return false;
            out.p[0] = there.p[0], out.p[1] = there.p[1], out.p[2] = there.p[2];
            return true;
        }
        const double target[3] = {p_[0] + w[0], p_[1] + w[1], p_[2] + w[2]};
        return CAPMESH_SUCCEEDED(k_.project_near(face_, target, uv_, &out));
    }

private:
    const KernelView& k_;
    int face_;
    double uv_[2];
    P3 p_;
    capmesh_surface_eval here_{};
    double E_ = 0, F_ = 0, G_ = 0, det_ = 0;
};

// What a ring of triangles around a vertex is judged by.
struct RingScore {
    double min_angle = 180, min_gamma = 1, sum_gamma = 0;
};

// Whether a triangle has two copies of one point (a uv sliver along a
// collapsed side): no area in 3D, and not part of the surface mesh.
bool collapsed_triangle(const P3& a, const P3& b, const P3& c) { return a == b || b == c || c == a; }

RingScore ring_score(const FaceMesh& m, const std::vector<int>& ring) {
    RingScore r;
    for (int s : ring) {
        const auto& x = m.uv.tri(s);
        const P3 a = at(m, x.v[0]), b = at(m, x.v[1]), c = at(m, x.v[2]);
        if (collapsed_triangle(a, b, c)) continue;
        r.min_angle = std::min(r.min_angle, min_angle_deg(a, b, c));
        const double q = gamma_quality(a, b, c);
        r.min_gamma = std::min(r.min_gamma, q);
        r.sum_gamma += q;
    }
    return r;
}

// Moves interior vertex v by a pattern search in the tangent plane (eight
// directions, steps from a fifth of the shortest ring edge down to a
// twentieth), each position projected on the surface, keeping a position
// when `better(candidate, best so far)` holds. True when v moved.
template <class Better>
bool pattern_search(const KernelView& k, FaceMesh& m, int v, Better better) {
    TriMesh& t = m.uv;
    if (t.vertex_triangle(v) == TriMesh::kNone) return false;
    const auto ring = t.ring(v);
    bool closed = true;
    double shortest = 1e300;
    P3 normal{0, 0, 0};
    for (int s : ring) {
        const auto& x = t.tri(s);
        for (int i = 0; i < 3; ++i) {
            if (x.v[static_cast<size_t>(i)] != v) continue;
            closed = closed && x.nb[static_cast<size_t>((i + 1) % 3)] != TriMesh::kNone &&
                     x.nb[static_cast<size_t>((i + 2) % 3)] != TriMesh::kNone;
            shortest = std::min(shortest, norm(sub(at(m, x.v[static_cast<size_t>((i + 1) % 3)]), at(m, v))));
        }
        const P3 n = cross(sub(at(m, x.v[1]), at(m, x.v[0])), sub(at(m, x.v[2]), at(m, x.v[0])));
        for (int c = 0; c < 3; ++c) normal[static_cast<size_t>(c)] += n[static_cast<size_t>(c)];
    }
    if (!closed || !(norm(normal) > 0) || !(shortest < 1e300)) return false;
    RingScore best = ring_score(m, ring);
    // Tangent directions: any unit vector across the ring's mean normal.
    const P3 n = {normal[0] / norm(normal), normal[1] / norm(normal), normal[2] / norm(normal)};
    P3 t1 = std::abs(n[0]) < 0.9 ? cross(n, P3{1, 0, 0}) : cross(n, P3{0, 1, 0});
    t1 = {t1[0] / norm(t1), t1[1] / norm(t1), t1[2] / norm(t1)};
    const P3 t2 = cross(n, t1);
    const P3 start_p = at(m, v);
    const double start_uv[2] = {t.uv(v)[0], t.uv(v)[1]};
    auto place = [&](const double uv[2], const P3& p) {
        t.move_vertex(v, uv[0], uv[1]);
        m.xyz[static_cast<size_t>(v)] = p;
    };
    bool moved = false;
    int tries = 0;  // bounded: each try costs eight evaluations
    for (double step = 0.2 * shortest; step > 0.04 * shortest && tries < 16; ++tries) {
        const P3 from = at(m, v);
        const double from_uv[2] = {t.uv(v)[0], t.uv(v)[1]};
        double best_uv[2] = {from_uv[0], from_uv[1]};
        P3 best_p = from;
        bool improved = false;
        const TangentStep from_here(k, m.face, from_uv, from);
        for (int d = 0; d < 8; ++d) {
            const double a = d * M_PI / 4, cu = std::cos(a) * step, cv = std::sin(a) * step;
            const P3 w{cu * t1[0] + cv * t2[0], cu * t1[1] + cv * t2[1], cu * t1[2] + cv * t2[2]};
            capmesh_face_projection pr{};
            if (!from_here.to(w, pr)) continue;
            const P3 p{pr.p[0], pr.p[1], pr.p[2]};
            place(pr.uv, p);
            // The 3D score first: it needs no evaluation of the surface.
            const RingScore score = ring_score(m, ring);
            if (!better(score, best)) continue;
            bool valid = true;
            for (int s : ring) {
                const auto& x = t.tri(s);
                valid = valid && orient2d(t.uv(x.v[0]), t.uv(x.v[1]), t.uv(x.v[2])) > 0 &&
                        agrees(k, m, x.v[0], x.v[1], x.v[2]);
            }
            if (valid) {
                best = score;
                best_uv[0] = pr.uv[0], best_uv[1] = pr.uv[1];
                best_p = p;
                improved = true;
            }
        }
        place(best_uv, best_p);
        moved = moved || improved;
        if (!improved) step /= 2;
    }
    // The search checks triangles against the surface at their uv centroid
    // and corners; the finished mesh is judged at their 3D centroid's foot
    // point, which differs on a strongly curved patch. The final position
    // must pass that check too, or the vertex goes back (once per vertex
    // moved: a projection per ring triangle).
    if (moved)
        for (int s : ring) {
            const auto& x = t.tri(s);
            if (agrees_at_closest_point(k, m, x.v[0], x.v[1], x.v[2])) continue;
            place(start_uv, start_p);
            return false;
        }
    return moved;
}

// The interior vertices of the triangles that fail `weak`, each once.
template <class Weak>
std::vector<int> vertices_of_weak_triangles(const FaceMesh& m, Weak weak) {
    const TriMesh& t = m.uv;
    std::vector<int> candidates;
    for (int s = 0; s < t.triangle_slots(); ++s) {
        if (!t.alive(s)) continue;
        const auto& x = t.tri(s);
        if (!weak(at(m, x.v[0]), at(m, x.v[1]), at(m, x.v[2]))) continue;
        for (int v : x.v)
            if (m.movable(v)) candidates.push_back(v);
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    return candidates;
}

// Opens the triangles under kAngleTargetDeg: a move is kept when the ring's
// smallest angle grows and neither its worst gamma nor its gamma sum falls
// (a larger angle bought with a lower mean lowered the blade's tip below its
// goal).
int open_small_angles(const KernelView& k, FaceMesh& m) {
    int moves = 0;
    const auto weak = [](const P3& a, const P3& b, const P3& c) { return min_angle_deg(a, b, c) < kAngleTargetDeg; };
    for (int v : vertices_of_weak_triangles(m, weak)) {
        const auto ring = m.uv.ring(v);
        const RingScore floor = ring_score(m, ring);
        if (floor.min_angle >= kAngleTargetDeg) continue;
        const bool near_target = floor.min_angle >= kAngleAllowanceFromDeg;
        const double gamma_floor =
            near_target ? std::min(floor.min_gamma, std::max(floor.min_gamma - kAngleWorstAllowance, kAngleGammaFloor))
                        : floor.min_gamma;
        const double sum_floor = floor.sum_gamma - (near_target ? kAngleSumAllowance : 0);
        moves += pattern_search(k, m, v, [&](const RingScore& s, const RingScore& best) {
            return s.min_angle > best.min_angle + 0.01 && s.min_gamma >= gamma_floor && s.sum_gamma >= sum_floor;
        });
    }
    return moves;
}

// Raises the gamma of the triangles under kGammaTarget: a move is kept when
// the ring's gamma sum grows, its worst gamma does not fall, and its smallest
// angle does not fall below the lesser of what it was and kAngleTargetDeg.
// Centroid smoothing stops where the ring's mean shape is even, which on a
// face a few triangles across leaves the triangles at its boundary uneven.
int raise_low_gamma(const KernelView& k, FaceMesh& m) {
    int moves = 0;
    const auto weak = [](const P3& a, const P3& b, const P3& c) { return gamma_quality(a, b, c) < kGammaTarget; };
    for (int v : vertices_of_weak_triangles(m, weak)) {
        const RingScore floor = ring_score(m, m.uv.ring(v));
        const double angle_floor = std::min(floor.min_angle, kAngleTargetDeg);
        moves += pattern_search(k, m, v, [&](const RingScore& s, const RingScore& best) {
            return s.sum_gamma > best.sum_gamma + 1e-4 && s.min_gamma >= floor.min_gamma &&
                   s.min_angle >= angle_floor;
        });
    }
    return moves;
}

// The two triangles on edge i of triangle s: (c, a, b) in s, the edge
// a -> b, and (d, b, a) in its neighbour n. None at the face's border or on
// a constrained edge.
struct SwapQuad {
    int c, a, b, d, n;
};

std::optional<SwapQuad> swap_quad(const TriMesh& t, int s, int i) {
    const auto& x = t.tri(s);
    const int n = x.nb[static_cast<size_t>(i)];
    if (n == TriMesh::kNone) return std::nullopt;
    const int c = x.v[static_cast<size_t>(i)], a = x.v[static_cast<size_t>((i + 1) % 3)], b = x.v[static_cast<size_t>((i + 2) % 3)];
    if (t.constrained(a, b)) return std::nullopt;
    return SwapQuad{c, a, b, t.tri(n).v[static_cast<size_t>(t.edge_index(n, b, a))], n};
}

// Triangles the finished mesh's check finds against the surface (at the 3D
// centroid's foot point) get one chance to be swapped away: an edge swap is
// kept when both new triangles pass every check.
// `left`: the slots still failing afterwards, sorted.
int swap_out_inverted(const KernelView& k, FaceMesh& m, std::vector<int>& left) {
    TriMesh& t = m.uv;
    int swaps = 0;
    std::vector<int> failed;
    for (int s = 0; s < t.triangle_slots(); ++s) {
        if (!t.alive(s)) continue;
        {
            const auto& x = t.tri(s);
            if (agrees_at_closest_point(k, m, x.v[0], x.v[1], x.v[2])) continue;
        }
        failed.push_back(s);
        for (int i = 0; i < 3; ++i) {
            const auto q = swap_quad(t, s, i);
            if (!q) continue;
            const int a = q->a, b = q->b, c = q->c, d = q->d;
            if (orient2d(t.uv(c), t.uv(a), t.uv(d)) <= 0 || orient2d(t.uv(c), t.uv(d), t.uv(b)) <= 0) continue;
            if (!agrees(k, m, c, a, d) || !agrees(k, m, c, d, b)) continue;
            if (!agrees_at_closest_point(k, m, c, a, d) || !agrees_at_closest_point(k, m, c, d, b)) continue;
            if (t.swap(s, i)) {
                ++swaps;
                break;
            }
        }
    }
    // A swap makes two triangles that pass, in the slots of the two it
    // removed (either may be listed): those listed are checked again.
    left.clear();
    for (int s : failed) {
        if (!t.alive(s)) continue;
        const auto& x = t.tri(s);
        if (!agrees_at_closest_point(k, m, x.v[0], x.v[1], x.v[2])) left.push_back(s);
    }
    std::sort(left.begin(), left.end());
    left.erase(std::unique(left.begin(), left.end()), left.end());
    return swaps;
}

// Removes the interior vertices that smoothing cannot take out of a needle:
// a vertex the front left almost on the line between two of its neighbours
// (a 171 degree triangle on propeller_and_shaft) has no position that opens
// its ring. The ring is re-made around one of its neighbours
// (TriMesh::collapse) when every new triangle is positive in uv, faces the
// surface at its 3D centroid's foot point and is one `rule` lets through,
// and the smallest angle grows by a degree at least without the worst gamma
// falling.
int collapse_needles(const KernelView& k, FaceMesh& m, Replace rule) {
    TriMesh& t = m.uv;
    const auto weak = [](const P3& a, const P3& b, const P3& c) { return min_angle_deg(a, b, c) < kNeedleDeg; };
    int collapses = 0;
    for (int v : vertices_of_weak_triangles(m, weak)) {
        if (t.vertex_triangle(v) == TriMesh::kNone) continue;
        const auto ring = t.ring(v);
        const RingScore before = ring_score(m, ring);
        if (before.min_angle >= kNeedleDeg) continue;
        int best_tri = -1, best_edge = -1;
        double best_angle = before.min_angle + 1;
        std::vector<int> neighbours;
        for (int s : ring)
            for (int w : t.tri(s).v)
                if (w != v && std::find(neighbours.begin(), neighbours.end(), w) == neighbours.end()) neighbours.push_back(w);
        std::vector<Triple> removed, made;  // what the ring holds; what a collapse would make
        for (int s : ring)
            if (const Triple& w = t.tri(s).v; !collapsed_triangle(at(m, w[0]), at(m, w[1]), at(m, w[2]))) removed.push_back(w);
        for (int a : neighbours) {
            double angle = 180, worst_gamma = 1;
            bool valid = true;
            made.clear();
            for (size_t r = 0; r < ring.size() && valid; ++r) {
                std::array<int, 3> w = t.tri(ring[r]).v;
                if (std::find(w.begin(), w.end(), a) != w.end()) continue;
                for (int& q : w)
                    if (q == v) q = a;
                valid = orient2d(t.uv(w[0]), t.uv(w[1]), t.uv(w[2])) > 0;
                // A uv sliver along a collapsed side keeps its two copies of
                // the point: nothing to orient, nothing to measure.
                if (!valid || collapsed_triangle(at(m, w[0]), at(m, w[1]), at(m, w[2]))) continue;
                made.push_back(w);
                angle = std::min(angle, min_angle_deg(at(m, w[0]), at(m, w[1]), at(m, w[2])));
                worst_gamma = std::min(worst_gamma, tri_quality(m, w[0], w[1], w[2]));
            }
            if (!valid || !(angle > best_angle) || worst_gamma < before.min_gamma) continue;
            // The corners' check first (cached normals), the projections last.
            if (!may_replace(k, m, removed, made, rule)) continue;
            if (!std::all_of(made.begin(), made.end(), [&](const Triple& w) { return agrees_at_closest_point(k, m, w[0], w[1], w[2]); }))
                continue;
            for (int s : ring)
                for (int i = 0; i < 3; ++i)
                    if (t.tri(s).v[static_cast<size_t>((i + 1) % 3)] == a && t.tri(s).v[static_cast<size_t>((i + 2) % 3)] == v)
                        best_tri = s, best_edge = i;
            best_angle = angle;
        }
        if (best_tri >= 0 && t.collapse(best_tri, best_edge)) ++collapses;
    }
    return collapses;
}

// Whether swapping the quad's diagonal raises the worse gamma of its two
// triangles, keeps both positive in uv and makes only what `rule` allows.
bool swap_pays(const KernelView& k, const FaceMesh& m, const SwapQuad& q, Replace rule) {
    const TriMesh& t = m.uv;
    const double before = std::min(tri_quality(m, q.c, q.a, q.b), tri_quality(m, q.d, q.b, q.a));
    const double after = std::min(tri_quality(m, q.c, q.a, q.d), tri_quality(m, q.c, q.d, q.b));
    if (after <= before * 1.001) return false;
    if (orient2d(t.uv(q.c), t.uv(q.a), t.uv(q.d)) <= 0 || orient2d(t.uv(q.c), t.uv(q.d), t.uv(q.b)) <= 0) return false;
    const Triple removed[2] = {{q.c, q.a, q.b}, {q.d, q.b, q.a}}, made[2] = {{q.c, q.a, q.d}, {q.c, q.d, q.b}};
    return may_replace(k, m, removed, made, rule);
}

}  // namespace

int split_out_inverted(const KernelView& k, FaceMesh& m, std::vector<int>& left) {
    constexpr int kRounds = 6;
    // The face as it was, copied at the first split kept, to be put back
    // when the splits do not leave fewer failing triangles.
    std::optional<FaceMesh> start;
    const std::vector<int> start_left = left;
    auto fails = [&](int a, int b, int c) { return !agrees_at_closest_point(k, m, a, b, c); };
    // Takes the trial vertex, the last one added and used by no triangle, out of f.
    auto drop_trial = [](FaceMesh& f) {
        f.uv.pop_vertex();
        f.node.pop_back();
        f.xyz.pop_back();
    };
    auto fails_slot = [&](int s) { return fails(m.uv.tri(s).v[0], m.uv.tri(s).v[1], m.uv.tri(s).v[2]); };
    // A candidate point is tried as an unlinked vertex (the checks need only
    // its uv and 3D point); the mesh changes only for a split that is kept.
    int trial = -1;
    auto place = [&](const double uv[2], const double p[3]) {
        if (trial < 0) {
            trial = m.uv.add_vertex(uv[0], uv[1]);
            m.node.push_back(-1);
            m.xyz.push_back({p[0], p[1], p[2]});
        } else {
            m.uv.move_vertex(trial, uv[0], uv[1]);
            m.xyz[static_cast<size_t>(trial)] = {p[0], p[1], p[2]};
        }
        return trial;
    };
    int splits = 0;
    for (int round = 0; round < kRounds && !left.empty(); ++round) {
        std::vector<int> fresh;  // the slots of the triangles splits made
        for (int s : left) {
            if (!m.uv.alive(s) || !fails_slot(s)) continue;
            const auto x = m.uv.tri(s);
            auto corner = [&](int i) { return x.v[static_cast<size_t>(i % 3)]; };
            std::array<int, 3> by_length{0, 1, 2};
            auto length = [&](int i) { return norm(sub(at(m, corner(i + 1)), at(m, corner(i + 2)))); };
            std::sort(by_length.begin(), by_length.end(), [&](int i, int j) { return length(i) > length(j); });
            for (int i : by_length) {
                // Edge a-b of s (opposite c) and of its neighbour u (opposite d).
                const int c = corner(i), a = corner(i + 1), b = corner(i + 2);
                const int u = x.nb[static_cast<size_t>(i)];
                if (u == TriMesh::kNone || m.uv.constrained(a, b) || at(m, a) == at(m, b)) continue;
                const auto& y = m.uv.tri(u);
                const int d = y.v[static_cast<size_t>(m.uv.edge_index(u, b, a))];
                const int before = 1 + fails(y.v[0], y.v[1], y.v[2]);
                // The point: the surface's nearest to the 3D middle, or where
                // that falls outside the two triangles in uv (a fold of the
                // parametrization), the surface at the uv middle.
                const double mid_uv[2] = {0.5 * (m.uv.uv(a)[0] + m.uv.uv(b)[0]), 0.5 * (m.uv.uv(a)[1] + m.uv.uv(b)[1])};
                const P3 pa = at(m, a), pb = at(m, b);
                const P3 middle{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])};
                capmesh_face_projection pr{};
                capmesh_surface_eval ev{};
                bool kept = false;
                for (int which = 0; which < 2 && !kept; ++which) {
                    // The uv middle is evaluated only if the foot point fails.
                    if (which == 0 ? !CAPMESH_SUCCEEDED(k.project_near(m.face, middle.data(), mid_uv, &pr))
                                   : !CAPMESH_SUCCEEDED(k.kernel().eval_face(k.model(), m.face, mid_uv, 0, &ev)))
                        continue;
                    const int v = which == 0 ? place(pr.uv, pr.p) : place(mid_uv, ev.p);
                    const Triple made[4] = {{c, a, v}, {c, v, b}, {d, b, v}, {d, v, a}};
                    int after = 0;
                    bool positive = true;
                    for (const Triple& w : made) {
                        positive = positive && orient2d(m.uv.uv(w[0]), m.uv.uv(w[1]), m.uv.uv(w[2])) > 0;
                        if (!positive) break;
                        // A new triangle counts as good only if it also agrees
                        // at its corners: one standing across the surface is
                        // no repair, whichever sheet its middle projects to.
                        after += fails(w[0], w[1], w[2]) || !agrees(k, m, w[0], w[1], w[2]);
                    }
                    if (!positive || after > before) continue;
                    if (!start) {
                        start = m;
                        drop_trial(*start);
                    }
                    if (!m.uv.insert_on_edge(s, i, v)) continue;
                    trial = -1;
                    ++splits;
                    for (int r : m.uv.ring(v)) fresh.push_back(r);
                    kept = true;
                }
                if (kept) break;
            }
        }
        // The slots failing now: those listed that still fail, and any of
        // the new triangles that do (a split may leave one of its four).
        const bool split_any = !fresh.empty();
        fresh.insert(fresh.end(), left.begin(), left.end());
        std::sort(fresh.begin(), fresh.end());
        fresh.erase(std::unique(fresh.begin(), fresh.end()), fresh.end());
        left.clear();
        for (int s : fresh)
            if (m.uv.alive(s) && fails_slot(s)) left.push_back(s);
        if (!split_any) break;
    }
    if (trial >= 0) drop_trial(m);  // the last candidate, rejected
    if (left.size() >= start_left.size()) {
        if (start) m = std::move(*start);
        left = start_left;
        return 0;
    }
    return splits;
}

// A smoothing move under this share of its ring's reach counts as none.
constexpr double kStillMove = 1e-4;

OptimizeStats optimize_face_mesh(const KernelView& k, FaceMesh& m, int passes) {
    OptimizeStats stats;
    TriMesh& t = m.uv;
    // A face still holding a sliver after its passes gets up to
    // kSliverPasses more: a blade skin's triangle at a tip cap's sharp end
    // opened from 9.9 to 11 degrees in two more, where running six passes
    // everywhere cost a tenth more time for the same mean gamma.
    // (A triangle on a collapsed side, two copies of the pole, is no sliver:
    // it is not part of the surface mesh.)
    auto has_sliver = [&] {
        for (int s = 0; s < t.triangle_slots(); ++s) {
            if (!t.alive(s)) continue;
            const P3 a = at(m, t.tri(s).v[0]), b = at(m, t.tri(s).v[1]), c = at(m, t.tri(s).v[2]);
            if (!collapsed_triangle(a, b, c) && min_angle_deg(a, b, c) < kSmallAngleDeg) return true;
        }
        return false;
    };
    // Each pass revisits only what the one before changed: an edge whose
    // four corners stayed put keeps its swap decision, and a vertex whose
    // ring stayed put would go back to the same centroid. The first pass
    // sees everything; a pass that changes nothing ends the loop.
    std::vector<char> dirty(static_cast<size_t>(t.vertex_count()), 1), next(dirty.size(), 0);
    auto touch = [&](int v) {
        if (v >= 0 && static_cast<size_t>(v) < next.size()) next[static_cast<size_t>(v)] = 1;
    };
    auto is_dirty = [&](int v) { return v >= 0 && static_cast<size_t>(v) < dirty.size() && dirty[static_cast<size_t>(v)]; };
    for (int pass = 0; pass < passes || (passes > 0 && pass < passes + kSliverPasses && has_sliver()); ++pass) {
        int changed = 0;
        // Swaps: improve the worse of the two triangles sharing an edge, also
        // among the triangles the front left disowned (Replace).
        for (int s = 0; s < t.triangle_slots(); ++s) {
            for (int i = 0; i < 3; ++i) {
                if (!t.alive(s)) break;
                const auto q = swap_quad(t, s, i);
                if (!q || q->n < s) continue;  // each edge once
                if (!is_dirty(q->a) && !is_dirty(q->b) && !is_dirty(q->c) && !is_dirty(q->d)) continue;
                if (!swap_pays(k, m, *q, Replace::no_more_disowned)) continue;
                if (t.swap(s, i)) {
                    ++stats.swaps;
                    ++changed;
                    for (int w : {q->a, q->b, q->c, q->d}) touch(w);
                }
            }
        }
        // Smoothing of interior vertices towards the 3D centroid of their ring.
        for (int v = 0; v < t.vertex_count(); ++v) {
            if (!m.movable(v) || t.vertex_triangle(v) == TriMesh::kNone) continue;
            if (!is_dirty(v)) continue;
            const auto ring = t.ring(v);
            P3 centre{0, 0, 0};
            int count = 0;
            double worst = 1, sum_before = 0;
            bool closed = true;
            for (int s : ring) {
                const auto& x = t.tri(s);
                const double q = tri_quality(m, x.v[0], x.v[1], x.v[2]);
                worst = std::min(worst, q);
                sum_before += q;
                for (int i = 0; i < 3; ++i) {
                    if (x.v[static_cast<size_t>(i)] == v) {
                        // The edges through v must all be interior (v is inside the face).
                        closed = closed && x.nb[static_cast<size_t>((i + 1) % 3)] != TriMesh::kNone &&
                                 x.nb[static_cast<size_t>((i + 2) % 3)] != TriMesh::kNone;
                        continue;
                    }
                    const P3 p = at(m, x.v[static_cast<size_t>(i)]);
                    for (int c = 0; c < 3; ++c) centre[static_cast<size_t>(c)] += p[static_cast<size_t>(c)];
                    ++count;
                }
            }
            if (!closed || count == 0) continue;
            for (auto& c : centre) c /= count;
            capmesh_face_projection pr{};
            const double seed[2] = {t.uv(v)[0], t.uv(v)[1]};
            if (!CAPMESH_SUCCEEDED(k.project_near(m.face, centre.data(), seed, &pr))) continue;
            const double old_uv[2] = {seed[0], seed[1]};
            const P3 old_p = at(m, v);
            t.move_vertex(v, pr.uv[0], pr.uv[1]);
            m.xyz[static_cast<size_t>(v)] = {pr.p[0], pr.p[1], pr.p[2]};
            double after = 1, sum_after = 0;
            for (int s : ring) {
                const auto& x = t.tri(s);
                const double q = tri_quality(m, x.v[0], x.v[1], x.v[2]);
                after = std::min(after, q);
                sum_after += q;
            }
            // Keep the move when the worst triangle does not get worse, or
            // when the ring gets better on average and its worst stays good;
            // only such a move is checked against the surface (the check
            // evaluates the normal at every ring triangle).
            const bool better = after >= worst || (after >= kGoodGamma && sum_after > sum_before);
            bool valid = better;
            for (size_t r = 0; r < ring.size() && valid; ++r) {
                const auto& x = t.tri(ring[r]);
                valid = orient2d(t.uv(x.v[0]), t.uv(x.v[1]), t.uv(x.v[2])) > 0 &&
                        agrees(k, m, x.v[0], x.v[1], x.v[2]);
            }
            if (!valid) {
                t.move_vertex(v, old_uv[0], old_uv[1]);
                m.xyz[static_cast<size_t>(v)] = old_p;
            } else {
                ++stats.moves;
                // A move too small to change any decision (a vertex back at
                // the centroid it already had) wakes nothing up.
                double scale = 0;
                for (int r : ring)
                    for (int w : t.tri(r).v) scale = std::max(scale, norm(sub(at(m, w), old_p)));
                if (norm(sub(at(m, v), old_p)) > kStillMove * scale) {
                    ++changed;
                    for (int r : ring)
                        for (int w : t.tri(r).v) touch(w);
                }
            }
        }
        dirty.swap(next);
        std::fill(next.begin(), next.end(), 0);
        if (changed == 0) break;
    }
    if (passes > 0)
        for (int sweep = 0; sweep < 3; ++sweep) {
            const int moved = open_small_angles(k, m);
            stats.moves += moved;
            if (moved == 0) break;
        }
    if (passes > 0)
        for (int sweep = 0; sweep < 3; ++sweep) {
            const int moved = raise_low_gamma(k, m);
            stats.moves += moved;
            if (moved == 0) break;
        }
    // Agreeing collapses first: taking the first collapse that pays, a ring
    // among disowned triangles could otherwise take a worse one (a plane's
    // 12.8 degree triangle opened only to 25.1 where 38.3 was there).
    if (passes > 0) stats.moves += collapse_needles(k, m, Replace::agreeing);
    if (passes > 0) stats.moves += collapse_needles(k, m, Replace::no_more_disowned);
    if (passes > 0) {
        stats.swaps += swap_out_inverted(k, m, stats.against_at_closest);
        if (!stats.against_at_closest.empty()) stats.moves += split_out_inverted(k, m, stats.against_at_closest);
        stats.closest_checked = true;
    }
    return stats;
}

}  // namespace capmesh::mesher
