// The state of one face's advancing front (internal to the mesher): the
// directed front edges, the frozen triangles behind it, the priority queue
// and the operators that place points and build triangles. advancing_front.cpp
// runs it; singular_layer_builder.cpp seeds it with the layers of §4.2.
#pragma once

#include "advancing_front.h"
#include "constrained_triangulation.h"
#include "optimize_3d.h"
#include "predicates.h"
#include "geom/quality.h"
#include "geom/segment_grid.h"
#include "surface_eval.h"
#include "vector_growth.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <unordered_map>

namespace capmesh::mesher::front_detail {

// An existing vertex replaces the ideal point when its triangle is at least
// this good relative to the ideal triangle (reusing more eagerly leaves
// poorer elements that smoothing cannot repair).
constexpr double kReuseRatio = 0.5;
// A vertex closer than this (in units of the ideal side) to the ideal point
// must be used: a new point there would make a short edge.
constexpr double kTooClose = 0.6;
// A boundary or front edge of the triangle the ideal point falls in,
// closer than this to it, leaves no room for a new point either: in a wedge
// narrower than a sliver (the projection clamps a point beyond the far side
// onto it) the point would sit on that side's chord, two near-zero angles;
// the edge waits, for a vertex to use or for the background triangles.
constexpr double kTooCloseToEdge = 0.5 * kTooClose;
// The ideal point is projected again (at most kPlacementPasses times) while
// its height over the front edge is under kHeightReached of the one wanted.
constexpr int kPlacementPasses = 3;
constexpr double kHeightReached = 0.5;
constexpr double kRegularSine = 0.1;
// On a face with singular points a re-aimed triangle spans a bend of at most
// 120 degrees between its corners' normals. Such faces are often one skin
// wrapped round a thin edge (a blade round its leading edge), where a point
// aimed along the surface can come round onto the other side; a skin that
// ends at its leading edge (a wing's upper face) bends 90 degrees at most.
constexpr double kSingularFaceReaimBend = -0.5;
// A vertex is reused only if neither new edge is longer than this many target
// sizes or than the front edge itself: where two fronts met leaving a wide
// edge, a far vertex made a longer one, the next step a longer one still, and
// a strip of needles 6 sizes long crossed the torus at 10^5 triangles. (By
// the size, not the side: on a face smaller than the size, the side follows
// its short edges and the limit left its last triangle unbuilt.)
constexpr double kLongestReuse = 1.6;

struct FrontEdge {
    int layer;
    double length;
    int a, b;
    int tries;
    int rank;  // the layer, or 0 when ordering by length alone
    bool operator>(const FrontEdge& o) const { return rank != o.rank ? rank > o.rank : length > o.length; }
};

// The mesh's vertices in 3D, for the "close points" queries: an R-tree
// (Boost.Geometry), whose query looks at the vertices near the box it is
// asked about whatever the sizes around. (A hash grid cut by the global size
// looked at every vertex of 27 cells: 520 per query where the size was 1/20
// of the global one, and the front's time grew with the square of a fine
// region's vertex count.)
class VertexIndex {
public:
    void add(int v, const P3& p) { tree_.insert({Point(p[0], p[1], p[2]), v}); }
    // Calls f(v) for each vertex within the box of half-width `radius` around p.
    template <class F>
    void near(const P3& p, double radius, F&& f) const {
        const Box box(Point(p[0] - radius, p[1] - radius, p[2] - radius), Point(p[0] + radius, p[1] + radius, p[2] + radius));
        for (auto it = tree_.qbegin(boost::geometry::index::intersects(box)); it != tree_.qend(); ++it) f(it->second);
    }

private:
    using Point = boost::geometry::model::point<double, 3, boost::geometry::cs::cartesian>;
    using Box = boost::geometry::model::box<Point>;
    boost::geometry::index::rtree<std::pair<Point, int>, boost::geometry::index::quadratic<16>> tree_;
};

struct Front {
    const KernelView& k;
    FaceMesh& fm;
    const SizeField& sizes;
    const Gradation& gradation;
    std::set<std::pair<int, int>> edges;  // directed front edges, unmeshed region on the left
    // Built triangles are marked in the mesh (a flag in each triangle's
    // padding, cleared when its slot is reused). A built triangle's three
    // edges are constrained, so nothing swaps, splits or moves it while the
    // front runs. (Sorted vertex triples per slot cost 12 bytes a slot, a
    // set of them about 48 bytes a triangle.)
    std::set<std::pair<int, int>> boundary;
    VertexIndex grid;
    std::priority_queue<FrontEdge, std::vector<FrontEdge>, std::greater<>> queue;
    FrontStats stats;
    FrontOrder order = FrontOrder::layers;
    // How far ideal points are aimed again where the surface bends away (see
    // ideal_point): the cosine of the largest bend between the surface
    // normals at a re-aimed triangle's corners. -1 (any bend the corners
    // still face) on faces without singular points; on faces with them,
    // kSingularFaceReaimBend.
    double reaim_bend = -1;

    Front(const KernelView& kv, FaceMesh& m, const SizeField& s, const Gradation& g)
        : k(kv), fm(m), sizes(s), gradation(g) {}

    P3 p(int v) const { return fm.xyz[static_cast<size_t>(v)]; }
    double dist(int a, int b) const { return norm(sub(p(a), p(b))); }

    void push(int a, int b, int layer) {
        edges.insert({a, b});
        fm.uv.set_constrained(a, b);
        queue.push({layer, dist(a, b), a, b, 0, order == FrontOrder::layers ? layer : 0});
    }

    bool is_frozen(int t) const { return t >= 0 && t < fm.uv.triangle_slots() && fm.uv.marked(t); }
    void freeze(int t) { fm.uv.mark(t); }

    int add_point(const double uv[2], const double xyz[3]) {
        const int v = fm.uv.add_vertex(uv[0], uv[1]);
        reserve_one_more(fm.node);
        reserve_one_more(fm.xyz);
        fm.node.push_back(-1);
        fm.xyz.push_back({xyz[0], xyz[1], xyz[2]});
        return v;
    }

    // Tries to build the triangle (a, b, c) on the left of front edge a -> b.
    // `allow_collapsed`: the layers' triangles along a collapsed side, which
    // have two copies of the singular point, may be built too.
    bool build(int a, int b, int c, int layer, bool allow_collapsed = false) {
        if (orient2d(fm.uv.uv(a), fm.uv.uv(b), fm.uv.uv(c)) <= 0) return false;
        for (auto [x, y] : {std::pair{a, c}, std::pair{c, b}}) {
            if (fm.uv.constrained(x, y)) continue;
            if (!fm.uv.recover_edge(x, y)) return false;
        }
        int i;
        const int t = fm.uv.find_edge(a, b, &i);
        if (t == TriMesh::kNone || fm.uv.tri(t).v[static_cast<size_t>(i)] != c || is_frozen(t)) return false;
        // A triangle with two copies of a singular point has no area in 3D
        // (the uv sliver along a collapsed side): nothing to orient.
        const bool collapsed = dist(a, b) == 0 || dist(b, c) == 0 || dist(c, a) == 0;
        if (collapsed ? !allow_collapsed : !agrees_with_surface(k, fm, a, b, c)) return false;
        freeze(t);
        edges.erase({a, b});
        // The new triangle's other edges: close the front where it already
        // runs the other way, otherwise advance it (but never along a
        // collapsed side of the boundary, which needs no triangle).
        auto on_collapsed_boundary = [&](int x, int y) { return dist(x, y) == 0 && boundary.count({std::min(x, y), std::max(x, y)}); };
        if (edges.count({b, c})) edges.erase({b, c});
        else if (!on_collapsed_boundary(b, c)) push(c, b, layer + 1);
        if (edges.count({c, a})) edges.erase({c, a});
        else if (!on_collapsed_boundary(c, a)) push(a, c, layer + 1);
        fm.uv.set_constrained(a, c);
        fm.uv.set_constrained(c, b);
        ++stats.triangles;
        return true;
    }

    // The ideal point for front edge a -> b, projected onto the surface;
    // `side` is the new edges' length, `size` the target size there.
    bool ideal_point(int a, int b, double uv_out[2], P3& p_out, double& side, double& size) const {
        const double* ua = fm.uv.uv(a);
        const double* ub = fm.uv.uv(b);
        const double mid[2] = {0.5 * (ua[0] + ub[0]), 0.5 * (ua[1] + ub[1])};
        const capmesh_surface_eval s = eval_surface(k, fm.face, mid, 1);
        const double h = face_point_size(k, sizes, gradation, fm.face, mid);
        size = h;
        const P3 pa = p(a), pb = p(b);
        const P3 m{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])};
        const double ab = norm(sub(pb, pa));
        if (!(ab > 0)) return false;
        // The left of a -> b in uv, mapped to 3D through the Jacobian, then
        // made orthogonal to a -> b.
        const double left_uv[2] = {-(ub[1] - ua[1]), ub[0] - ua[0]};
        P3 left{s.du[0] * left_uv[0] + s.dv[0] * left_uv[1], s.du[1] * left_uv[0] + s.dv[1] * left_uv[1],
                s.du[2] * left_uv[0] + s.dv[2] * left_uv[1]};
        const P3 e = sub(pb, pa);
        const double proj = dot(left, e) / (ab * ab);
        for (int c = 0; c < 3; ++c) left[static_cast<size_t>(c)] -= proj * e[static_cast<size_t>(c)];
        const double ln = norm(left);
        if (!(ln > 0)) return false;
        side = std::clamp(h, 0.6 * ab, 1.6 * ab);
        const double height = std::sqrt(std::max(side * side - 0.25 * ab * ab, 0.1 * ab * ab));
        const P3 target{m[0] + left[0] / ln * height, m[1] + left[1] / ln * height, m[2] + left[2] / ln * height};
        // Seed: the uv midpoint moved to the left by the height, to the first order.
        const double jl = std::sqrt(std::pow(s.du[0] * left_uv[0] + s.dv[0] * left_uv[1], 2) +
                                    std::pow(s.du[1] * left_uv[0] + s.dv[1] * left_uv[1], 2) +
                                    std::pow(s.du[2] * left_uv[0] + s.dv[2] * left_uv[1], 2));
        const double step = jl > 0 ? height / jl : 0;
        const double seed[2] = {mid[0] + left_uv[0] * step, mid[1] + left_uv[1] * step};
        capmesh_face_projection pr{};
        if (!CAPMESH_SUCCEEDED(k.project_near(fm.face, target.data(), seed, &pr))) return false;
        // Where the surface bends away within the triangle (a skin rounding
        // into a blade's tip cap), the projection lands far short of the
        // height: aim again along the surface's own direction, from the
        // edge's midpoint through the projected point, so that the chord
        // height is the one wanted.
        for (int pass = 0; pass < kPlacementPasses; ++pass) {
            P3 across = sub(P3{pr.p[0], pr.p[1], pr.p[2]}, m);
            const double along = dot(across, e) / (ab * ab);
            for (int c = 0; c < 3; ++c) across[static_cast<size_t>(c)] -= along * e[static_cast<size_t>(c)];
            const double reached = norm(across);
            if (!(reached > 0) || reached >= kHeightReached * height) break;
            const P3 aim{m[0] + across[0] / reached * height, m[1] + across[1] / reached * height,
                         m[2] + across[2] / reached * height};
            capmesh_face_projection again{};
            if (!CAPMESH_SUCCEEDED(k.project_near(fm.face, aim.data(), pr.uv, &again))) break;
            // Only as far as the triangle still faces the way the surface
            // does at its three corners (past a bend of 90 degrees it cannot)
            // over a bend between them of at most `reaim_bend`, and only
            // where the surface is regular there: near a collapsed side
            // du x dv vanishes and says nothing (§4.2's layers place the
            // points there).
            const P3 q{again.p[0], again.p[1], again.p[2]};
            const P3 t = cross(e, sub(q, pa));
            P3 corner[3];
            auto faces_along = [&](const double* uv, P3& unit) {
                const capmesh_surface_eval se = eval_surface(k, fm.face, uv, 1);
                const P3 du{se.du[0], se.du[1], se.du[2]}, dv{se.dv[0], se.dv[1], se.dv[2]};
                const P3 n = cross(du, dv);
                const double nn = norm(n);
                if (!(nn > kRegularSine * norm(du) * norm(dv)) || !(dot(t, n) > 0)) return false;
                unit = {n[0] / nn, n[1] / nn, n[2] / nn};
                return true;
            };
            if (!faces_along(ua, corner[0]) || !faces_along(ub, corner[1]) || !faces_along(again.uv, corner[2])) break;
            if (dot(corner[0], corner[1]) < reaim_bend || dot(corner[0], corner[2]) < reaim_bend ||
                dot(corner[1], corner[2]) < reaim_bend)
                break;
            pr = again;
        }
        uv_out[0] = pr.uv[0];
        uv_out[1] = pr.uv[1];
        p_out = {pr.p[0], pr.p[1], pr.p[2]};
        return true;
    }

    void step(FrontEdge fe) {
        const int a = fe.a, b = fe.b;
        double uv[2];
        P3 ideal;
        double side = 0, size = 0;
        if (!ideal_point(a, b, uv, ideal, side, size)) {
            postpone(fe);
            return;
        }
        // Candidates: vertices near the ideal point, ranked by the quality of
        // the triangle they make with a -> b.
        std::vector<std::pair<double, int>> candidates;
        bool too_close = false;
        ++stats.searches;
        grid.near(ideal, side, [&](int v) {
            ++stats.visited;
            if (v == a || v == b || fm.uv.vertex_triangle(v) == TriMesh::kNone) return;
            const double d = norm(sub(p(v), ideal));
            if (d > 0.9 * side) return;
            if (orient2d(fm.uv.uv(a), fm.uv.uv(b), fm.uv.uv(v)) <= 0) return;
            if (d < kTooClose * side) too_close = true;
            candidates.push_back({gamma_quality(p(a), p(b), p(v)), v});
        });
        keep_nearest_copies(candidates, uv);
        std::sort(candidates.rbegin(), candidates.rend());
        // Without a point too close to the ideal one, an existing vertex is
        // only worth it when its triangle is nearly as good as the ideal one.
        const double ideal_quality = gamma_quality(p(a), p(b), ideal);
        const double longest = std::max(kLongestReuse * size, dist(a, b));
        for (const auto& [q, v] : candidates) {
            if (!too_close && q < kReuseRatio * ideal_quality) break;
            if (std::max(dist(a, v), dist(b, v)) > longest) continue;
            if (build(a, b, v, fe.layer)) {
                ++stats.reused;
                return;
            }
        }
        if (!too_close) {
            int where = -1;
            const int t = fm.uv.locate(uv, fm.uv.vertex_triangle(a), &where);
            if (t != TriMesh::kNone && !crowds_an_edge(t, ideal, a, b, kTooCloseToEdge * side)) {
                const int v = insert_located(t, where, uv, ideal);
                if (v >= 0 && build(a, b, v, fe.layer)) return;
            }
        }
        postpone(fe);
    }

    // Of the uv copies of one boundary node among `candidates` (the two sides
    // of a seam, the points of a collapsed side), only the one nearest to
    // `uv` in the parametric plane: all copies sit at the same 3D point and
    // rank alike, and the far one makes a triangle across the whole period
    // in uv (a sphere's cap whose front took the seam's other copy spanned
    // its whole width, and the edges under it were left to the background).
    void keep_nearest_copies(std::vector<std::pair<double, int>>& candidates, const double uv[2]) const {
        auto uv_distance = [&](int v) { return std::hypot(fm.uv.uv(v)[0] - uv[0], fm.uv.uv(v)[1] - uv[1]); };
        std::erase_if(candidates, [&](const std::pair<double, int>& c) {
            const int node = fm.node[static_cast<size_t>(c.second)];
            if (node < 0) return false;
            return std::any_of(candidates.begin(), candidates.end(), [&](const std::pair<double, int>& o) {
                if (o.second == c.second || fm.node[static_cast<size_t>(o.second)] != node) return false;
                const double d = uv_distance(o.second), e = uv_distance(c.second);
                return d < e || (d == e && o.second < c.second);
            });
        });
    }

    // Whether a constrained edge (the boundary, or the front) of triangle t,
    // where the ideal point x falls, other than a -> b, passes within `limit` of x.
    bool crowds_an_edge(int t, const P3& x, int a, int b, double limit) const {
        const auto& tri = fm.uv.tri(t);
        for (int i = 0; i < 3; ++i) {
            const int u = tri.v[static_cast<size_t>((i + 1) % 3)], w = tri.v[static_cast<size_t>((i + 2) % 3)];
            if ((u == a && w == b) || (u == b && w == a) || !fm.uv.constrained(u, w)) continue;
            // An edge out of a or b crowds only a wedge already thinner than
            // a sliver there: at a wider corner the point near it is the
            // ordinary way to close the corner.
            const int shared = u == a || u == b ? u : w == a || w == b ? w : -1;
            if (shared >= 0) {
                const int other_end = shared == u ? w : u, other_front = shared == a ? b : a;
                if (angle_at(p(shared), p(other_end), p(other_front)) >= kSmallAngleDeg) continue;
            }
            if (point_segment_distance(x, p(u), p(w)) < limit) return true;
        }
        return false;
    }

    // A new vertex at uv (3D point xyz), inserted where the mesh is not yet
    // frozen; the search for its triangle starts at vertex `hint`. -1 when
    // it falls in a frozen triangle, outside, or on a constrained edge.
    int insert_point(const double uv[2], const P3& xyz, int hint) {
        int where = -1;
        const int t = fm.uv.locate(uv, fm.uv.vertex_triangle(hint), &where);
        return t == TriMesh::kNone ? -1 : insert_located(t, where, uv, xyz);
    }
    // The same, uv already located in triangle t (`where` as TriMesh::locate says).
    int insert_located(int t, int where, const double uv[2], const P3& xyz) {
        if (where >= 3 || is_frozen(t)) return -1;
        const bool on_edge = where >= 0;
        const auto& x = fm.uv.tri(t);
        if (on_edge && fm.uv.constrained(x.v[static_cast<size_t>((where + 1) % 3)], x.v[static_cast<size_t>((where + 2) % 3)]))
            return -1;
        const int v = add_point(uv, xyz.data());
        const bool inserted = on_edge ? fm.uv.insert_on_edge(t, where, v) : fm.uv.insert_in_face(t, v);
        if (!inserted) return -1;  // the vertex stays unused, outside every triangle
        grid.add(v, xyz);
        ++stats.new_points;
        delaunay_swaps_around(fm.uv, v);
        return v;
    }

    void postpone(FrontEdge fe) {
        ++stats.postponed;
        if (++fe.tries > 3) return;  // left to the background mesh
        fe.layer += 2;
        if (order == FrontOrder::layers) fe.rank = fe.layer;
        else fe.length *= 2;  // shortest first: a postponed edge waits behind its peers
        queue.push(fe);
    }
};


}  // namespace capmesh::mesher::front_detail
