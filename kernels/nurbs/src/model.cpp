#include "model.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace capmesh::nurbs {

Vec3 Model::edge_point(int edge, double t) const {
    const Edge& e = edges[static_cast<size_t>(edge)];
    if (e.curve) return e.curve->point(t);
    return vertices[static_cast<size_t>(e.v0)].p;
}

namespace {

std::string fmt(double x) {
    std::ostringstream s;
    s.precision(9);
    s << x;
    return s.str();
}

std::string idx(size_t i) { return "/" + std::to_string(i); }

// The JSON pointer of coedge c in the file layout /faces/F/loops/L/K.
struct CoedgePointers {
    std::vector<std::string> of;
    explicit CoedgePointers(const Model& m) : of(m.coedges.size()) {
        for (size_t f = 0; f < m.faces.size(); ++f)
            for (size_t l = 0; l < m.faces[f].loops.size(); ++l) {
                const Loop& loop = m.loops[static_cast<size_t>(m.faces[f].loops[l])];
                for (size_t k = 0; k < loop.coedges.size(); ++k)
                    of[static_cast<size_t>(loop.coedges[k])] = "/faces" + idx(f) + "/loops" + idx(l) + idx(k);
            }
    }
};

// Collapsed sides of the control net: a whole boundary row or column of poles
// at one point (within tol) is a side of the parameter rectangle that maps to
// one 3D point. Interior 2x2 blocks of coincident poles are collapsed points.
void find_singularities(Model& m, int face_index, double tol) {
    Face& face = m.faces[static_cast<size_t>(face_index)];
    const NurbsSurface& s = face.surface;
    const int nu = s.nu(), nv = s.nv();
    const double u0 = s.u_knots().start(), u1 = s.u_knots().end();
    const double v0 = s.v_knots().start(), v1 = s.v_knots().end();
    auto row_collapsed = [&](int i) {
        for (int j = 1; j < nv; ++j)
            if (distance(s.pole(i, j), s.pole(i, 0)) > tol) return false;
        return true;
    };
    auto column_collapsed = [&](int j) {
        for (int i = 1; i < nu; ++i)
            if (distance(s.pole(i, j), s.pole(0, j)) > tol) return false;
        return true;
    };
    auto add_side = [&](int side, Vec2 a, Vec2 b, const Vec3& p) {
        Singularity sg{Singularity::kCollapsedSide, face_index, -1, side, a, b, p};
        face.singularities.push_back(sg);
    };
    if (!s.u_knots().periodic()) {
        if (row_collapsed(0)) add_side(0, {{u0, v0}}, {{u0, v1}}, s.pole(0, 0));
        if (row_collapsed(nu - 1)) add_side(1, {{u1, v0}}, {{u1, v1}}, s.pole(nu - 1, 0));
    }
    if (!s.v_knots().periodic()) {
        if (column_collapsed(0)) add_side(2, {{u0, v0}}, {{u1, v0}}, s.pole(0, 0));
        if (column_collapsed(nv - 1)) add_side(3, {{u0, v1}}, {{u1, v1}}, s.pole(0, nv - 1));
    }
    // Greville abscissa of pole i: where its influence peaks.
    auto greville = [](const KnotVector& k, int i) {
        double sum = 0;
        for (int a = 1; a <= k.degree(); ++a) sum += k.knots()[static_cast<size_t>(i + a)];
        return sum / k.degree();
    };
    for (int i = 1; i + 2 < nu; ++i)
        for (int j = 1; j + 2 < nv; ++j) {
            const Vec3& p = s.pole(i, j);
            if (distance(s.pole(i + 1, j), p) <= tol && distance(s.pole(i, j + 1), p) <= tol &&
                distance(s.pole(i + 1, j + 1), p) <= tol) {
                const Vec2 uv{{0.5 * (greville(s.u_knots(), i) + greville(s.u_knots(), i + 1)),
                               0.5 * (greville(s.v_knots(), j) + greville(s.v_knots(), j + 1))}};
                face.singularities.push_back({Singularity::kCollapsedPoint, face_index, -1, -1, uv, uv,
                                              s.point(uv[0], uv[1])});
            }
        }
}

}  // namespace

MaybeProblem finalize_model(Model& m) {
    const double tol = m.tolerance;
    auto problem = [](std::string where, std::string what) { return Problem{std::move(where), std::move(what)}; };
    const auto nvert = m.vertices.size(), nedge = m.edges.size();

    for (size_t v = 0; v < nvert; ++v)
        if (!is_finite(m.vertices[v].p))
            return problem("/vertices" + idx(v) + "/point", "the point has a NaN or infinite coordinate");

    // Edges: references, curves, ranges, end points, zero length.
    for (size_t e = 0; e < nedge; ++e) {
        Edge& edge = m.edges[e];
        const std::string at = "/edges" + idx(e);
        for (int which = 0; which < 2; ++which) {
            const int v = which == 0 ? edge.v0 : edge.v1;
            if (v < 0 || static_cast<size_t>(v) >= nvert)
                return problem(at + "/vertices" + idx(static_cast<size_t>(which)),
                               "vertex " + std::to_string(v) + " does not exist (the model has " +
                                   std::to_string(nvert) + " vertices)");
        }
        if (!(edge.t1 > edge.t0) || !std::isfinite(edge.t0) || !std::isfinite(edge.t1))
            return problem(at + "/range", "the range [" + fmt(edge.t0) + ", " + fmt(edge.t1) + "] is empty or not finite");
        if (edge.degenerate) {
            if (edge.v0 != edge.v1)
                return problem(at + "/vertices", "a degenerate edge has one vertex, not two different ones");
            continue;
        }
        if (!edge.curve) return problem(at, "an edge that is not degenerate needs a 'curve'");
        const Curve3& c = *edge.curve;
        if (auto p = c.validate()) return problem(at + "/curve" + p->where, p->what);
        const double slack = 1e-12 * std::max(1.0, std::abs(c.end() - c.start()));
        if (!c.knots().periodic() && (edge.t0 < c.start() - slack || edge.t1 > c.end() + slack))
            return problem(at + "/range", "the range [" + fmt(edge.t0) + ", " + fmt(edge.t1) +
                                              "] leaves the curve's domain [" + fmt(c.start()) + ", " + fmt(c.end()) + "]");
        const double g0 = distance(c.point(edge.t0), m.vertices[static_cast<size_t>(edge.v0)].p);
        const double g1 = distance(c.point(edge.t1), m.vertices[static_cast<size_t>(edge.v1)].p);
        if (g0 > tol)
            return problem(at + "/vertices/0", "the curve starts " + fmt(g0) + " away from vertex " +
                                                   std::to_string(edge.v0) + " (tolerance " + fmt(tol) + ")");
        if (g1 > tol)
            return problem(at + "/vertices/1", "the curve ends " + fmt(g1) + " away from vertex " +
                                                   std::to_string(edge.v1) + " (tolerance " + fmt(tol) + ")");
        if (arc_length(c, edge.t0, edge.t1) <= tol) edge.degenerate = true;  // zero 3D length
    }

    // Faces, loops and coedges: references, surfaces, pcurves.
    const CoedgePointers ptr(m);
    for (size_t f = 0; f < m.faces.size(); ++f) {
        Face& face = m.faces[f];
        const std::string at = "/faces" + idx(f);
        if (auto p = face.surface.validate()) return problem(at + "/surface" + p->where, p->what);
        {
            // Closed directions: the surface meets itself across the parameter domain.
            const NurbsSurface& s = face.surface;
            bool cu = true, cv = true;
            for (int j = 0; j < s.nv(); ++j) cu = cu && distance(s.pole(0, j), s.pole(s.nu() - 1, j)) <= tol;
            for (int i = 0; i < s.nu(); ++i) cv = cv && distance(s.pole(i, 0), s.pole(i, s.nv() - 1)) <= tol;
            face.closed_u = s.u_knots().periodic() || cu;
            face.closed_v = s.v_knots().periodic() || cv;
        }
        if (face.loops.empty()) return problem(at + "/loops", "a face needs at least one loop");
        const KnotVector &ku = face.surface.u_knots(), &kv = face.surface.v_knots();
        double box[4] = {1e300, -1e300, 1e300, -1e300};
        for (int l : face.loops) {
            const Loop& loop = m.loops[static_cast<size_t>(l)];
            if (loop.coedges.empty()) return problem(at + "/loops", "a loop needs at least one coedge");
            for (int c : loop.coedges) {
                Coedge& co = m.coedges[static_cast<size_t>(c)];
                const std::string cat = ptr.of[static_cast<size_t>(c)];
                if (co.edge < 0 || static_cast<size_t>(co.edge) >= nedge)
                    return problem(cat + "/edge", "edge " + std::to_string(co.edge) + " does not exist (the model has " +
                                                      std::to_string(nedge) + " edges)");
                if (co.sense != 1 && co.sense != -1) return problem(cat + "/sense", "the sense must be 1 or -1");
                if (auto p = co.pcurve.validate()) return problem(cat + "/pcurve" + p->where, p->what);
                const Edge& edge = m.edges[static_cast<size_t>(co.edge)];
                const double slack = 1e-12 * std::max(1.0, edge.t1 - edge.t0);
                if (!co.pcurve.knots().periodic() &&
                    (co.pcurve.start() > edge.t0 + slack || co.pcurve.end() < edge.t1 - slack))
                    return problem(cat + "/pcurve", "the pcurve's domain [" + fmt(co.pcurve.start()) + ", " +
                                                        fmt(co.pcurve.end()) + "] does not cover the edge range [" +
                                                        fmt(edge.t0) + ", " + fmt(edge.t1) + "]");
                for (const auto& pole : co.pcurve.poles()) {
                    box[0] = std::min(box[0], pole[0]);
                    box[1] = std::max(box[1], pole[0]);
                    box[2] = std::min(box[2], pole[1]);
                    box[3] = std::max(box[3], pole[1]);
                }
                // The pcurve must lie on its edge in 3D.
                for (int s = 0; s <= 8; ++s) {
                    const double t = edge.t0 + (edge.t1 - edge.t0) * s / 8.0;
                    const Vec2 uv = co.pcurve.point(t);
                    const double gap = distance(face.surface.point(uv[0], uv[1]), m.edge_point(co.edge, t));
                    if (!(gap <= tol))
                        return problem(cat + "/pcurve", "the pcurve does not lie on edge " + std::to_string(co.edge) +
                                                            ": at t = " + fmt(t) + " they are " + fmt(gap) +
                                                            " apart in 3D (tolerance " + fmt(tol) + ")");
                }
            }
            // Each coedge must end where the next one starts.
            const double extent = std::max(ku.end() - ku.start(), kv.end() - kv.start());
            for (size_t k = 0; k < loop.coedges.size(); ++k) {
                const Coedge& a = m.coedges[static_cast<size_t>(loop.coedges[k])];
                const Coedge& b = m.coedges[static_cast<size_t>(loop.coedges[(k + 1) % loop.coedges.size()])];
                const Edge &ea = m.edges[static_cast<size_t>(a.edge)], &eb = m.edges[static_cast<size_t>(b.edge)];
                const Vec2 end = a.pcurve.point(a.sense > 0 ? ea.t1 : ea.t0);
                const Vec2 start = b.pcurve.point(b.sense > 0 ? eb.t0 : eb.t1);
                // On a closed surface a loop may close up to a period (no seam edge).
                Vec2 d = start - end;
                if (face.closed_u) d[0] -= ku.period() * std::round(d[0] / ku.period());
                if (face.closed_v) d[1] -= kv.period() * std::round(d[1] / kv.period());
                const double gap = norm(d);
                if (gap > 1e-7 * extent)
                    return problem(ptr.of[static_cast<size_t>(loop.coedges[k])],
                                   "the loop is open: this coedge ends at (" + fmt(end[0]) + ", " + fmt(end[1]) +
                                       ") in uv but the next one starts at (" + fmt(start[0]) + ", " + fmt(start[1]) +
                                       ")");
            }
        }
        auto clamp_box = [](double& a, double& b, const KnotVector& k) {
            if (k.periodic()) return;
            a = std::max(a, k.start());
            b = std::min(b, k.end());
        };
        clamp_box(box[0], box[1], ku);
        clamp_box(box[2], box[3], kv);
        face.box = {box[0], box[1], box[2], box[3]};
    }

    // Derived topology: edge uses, seam partners.
    for (auto& e : m.edges) e.coedges.clear();
    for (size_t c = 0; c < m.coedges.size(); ++c) {
        m.coedges[c].seam_partner = -1;
        m.edges[static_cast<size_t>(m.coedges[c].edge)].coedges.push_back(static_cast<int>(c));
    }
    for (const auto& e : m.edges)
        for (size_t a = 0; a < e.coedges.size(); ++a)
            for (size_t b = a + 1; b < e.coedges.size(); ++b) {
                Coedge &ca = m.coedges[static_cast<size_t>(e.coedges[a])], &cb = m.coedges[static_cast<size_t>(e.coedges[b])];
                if (ca.face == cb.face && !e.degenerate) {
                    ca.seam_partner = e.coedges[b];
                    cb.seam_partner = e.coedges[a];
                }
            }

    // Shells: given, or one per set of faces connected through shared edges.
    if (m.shells.empty() && !m.faces.empty()) {
        std::vector<int> parent(m.faces.size());
        std::iota(parent.begin(), parent.end(), 0);
        auto find = [&](int x) {
            while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
            return x;
        };
        for (const auto& e : m.edges)
            for (size_t a = 1; a < e.coedges.size(); ++a)
                parent[static_cast<size_t>(find(m.coedges[static_cast<size_t>(e.coedges[a])].face))] =
                    find(m.coedges[static_cast<size_t>(e.coedges[0])].face);
        std::vector<int> shell_of_root(m.faces.size(), -1);
        for (size_t f = 0; f < m.faces.size(); ++f) {
            int& s = shell_of_root[static_cast<size_t>(find(static_cast<int>(f)))];
            if (s < 0) {
                s = static_cast<int>(m.shells.size());
                m.shells.push_back({});
            }
            m.shells[static_cast<size_t>(s)].faces.push_back(static_cast<int>(f));
        }
    }
    for (auto& f : m.faces) f.shell = -1;
    for (size_t s = 0; s < m.shells.size(); ++s) {
        m.shells[s].region = -1;
        for (size_t k = 0; k < m.shells[s].faces.size(); ++k) {
            const int f = m.shells[s].faces[k];
            if (f < 0 || static_cast<size_t>(f) >= m.faces.size())
                return problem("/shells" + idx(s) + "/faces" + idx(k), "face " + std::to_string(f) + " does not exist");
            m.faces[static_cast<size_t>(f)].shell = static_cast<int>(s);
        }
    }
    for (size_t r = 0; r < m.regions.size(); ++r)
        for (size_t k = 0; k < m.regions[r].shells.size(); ++k) {
            const int s = m.regions[r].shells[k];
            if (s < 0 || static_cast<size_t>(s) >= m.shells.size())
                return problem("/regions" + idx(r) + "/shells" + idx(k), "shell " + std::to_string(s) + " does not exist");
            m.shells[static_cast<size_t>(s)].region = static_cast<int>(r);
        }

    // Singularities the kernel can state exactly.
    for (size_t f = 0; f < m.faces.size(); ++f) {
        Face& face = m.faces[f];
        face.singularities.clear();
        for (int l : face.loops)
            for (int c : m.loops[static_cast<size_t>(l)].coedges) {
                const Coedge& co = m.coedges[static_cast<size_t>(c)];
                const Edge& e = m.edges[static_cast<size_t>(co.edge)];
                if (!e.degenerate) continue;
                face.singularities.push_back({Singularity::kDegenerateEdge, static_cast<int>(f), co.edge, -1,
                                              co.pcurve.point(e.t0), co.pcurve.point(e.t1),
                                              m.vertices[static_cast<size_t>(e.v0)].p});
            }
        find_singularities(m, static_cast<int>(f), tol);
    }
    return std::nullopt;
}

}  // namespace capmesh::nurbs
