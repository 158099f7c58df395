#include "kernel_conformance.h"

#include "geom/face_domain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

namespace capmesh::host {

namespace {

using V3 = std::array<double, 3>;

double dist(const double* a, const double* b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
double len(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

std::string where_face(int f, double u, double v) {
    std::ostringstream s;
    s.precision(9);
    s << "face " << f << " at uv (" << u << ", " << v << ")";
    return s.str();
}
std::string where_edge(const char* what, int e, double t) {
    std::ostringstream s;
    s.precision(9);
    s << what << " " << e << " at t = " << t;
    return s.str();
}

// Records the worst deviation of one check.
struct Worst {
    CheckResult r;
    Worst(std::string name, std::string description, double limit, std::string unit) {
        r.name = std::move(name);
        r.description = std::move(description);
        r.limit = limit;
        r.unit = std::move(unit);
    }
    void see(double deviation, const std::string& where) {
        ++r.samples;
        if (std::isnan(deviation)) deviation = INFINITY;
        if (r.where.empty() || deviation > r.worst) {
            r.worst = deviation;
            r.where = where;
        }
    }
    CheckResult done(const std::string& skip_note = "") {
        if (r.samples == 0) {
            r.status = CheckResult::kSkip;
            r.note = skip_note.empty() ? "nothing to check in this model" : skip_note;
            r.where.clear();
        } else {
            r.status = r.worst <= r.limit ? CheckResult::kPass : CheckResult::kFail;
        }
        return r;
    }
};

struct Context {
    const KernelView& k;
    const capmesh_kernel& K;
    const capmesh_model* m;
    double diag;
    double tol;  // the model's tolerance, floored
};

double edge_tol(const Context& c, int e) { return std::max(c.k.tolerance({CAPMESH_EDGE, e}), c.tol); }
double face_tol(const Context& c, int f) { return std::max(c.k.tolerance({CAPMESH_FACE, f}), c.tol); }

// Interior samples of [a, b], avoiding the ends where one-sided geometry
// lives, and shifted off the simple fractions where knots sit (1/2, 1/4...).
std::vector<double> interior(double a, double b, int n) {
    std::vector<double> xs;
    for (int i = 0; i < n; ++i) xs.push_back(a + (b - a) * (i + 0.5 + 0.0137) / n);
    return xs;
}

// Of the central, forward and backward difference of f at x, the deviation
// closest to `exact`: at a knot where the second derivative jumps the kernel
// returns one side's value, which only a one-sided difference sees.
//
// Over a ladder of steps, the best: a knot span shorter than the step (a C1
// knot refined geometrically) needs a smaller one, rounding at a large
// parameter a larger one. No step goes under the rounding of x.
template <class F>
double fd_deviation(const F& f, double x, double h, double exact, double scale) {
    double best = INFINITY;
    const double floor = 1e-10 * std::max(std::abs(x), 1e-300);
    for (double k : {1.0, 1e-2, 1e-4, 1e2}) {
        const double step = std::max(h * k, floor);
        const double a = f(x - step), b = f(x), c = f(x + step);
        const double central = (c - a) / (2 * step), forward = (c - b) / step, backward = (b - a) / step;
        best = std::min({best, std::abs(central - exact), std::abs(forward - exact), std::abs(backward - exact)});
    }
    return best / scale;
}

CheckResult check_edge_derivatives(const Context& c) {
    Worst w("edge-derivatives", "edge first and second derivatives against finite differences", 1e-4, "relative");
    for (int e = 0; e < c.k.count(CAPMESH_EDGE); ++e) {
        const auto ei = c.k.edge(e);
        if (ei.degenerate) continue;
        // An edge shorter than its tolerance is a point as far as the model says.
        capmesh_curve_eval first{}, last{};
        if (CAPMESH_SUCCEEDED(c.K.eval_edge(c.m, e, ei.t_range[0], 0, &first)) &&
            CAPMESH_SUCCEEDED(c.K.eval_edge(c.m, e, ei.t_range[1], 0, &last)) && dist(first.p, last.p) <= edge_tol(c, e))
            continue;
        const double span = ei.t_range[1] - ei.t_range[0], h = 1e-6 * span;
        for (double t : interior(ei.t_range[0] + 2 * h, ei.t_range[1] - 2 * h, 5)) {
            capmesh_curve_eval d{};
            if (c.K.eval_edge(c.m, e, t, 2, &d) != CAPMESH_OK) {
                w.see(INFINITY, where_edge("edge", e, t) + ": eval_edge failed");
                continue;
            }
            const double s1 = len(d.d1) + 1e-300, s2 = len(d.d2) + len(d.d1) / span;
            double dev = 0;
            for (int i = 0; i < 3; ++i) {
                auto p = [&](double x) { return c.k.edge_point(e, x).p[i]; };
                auto d1 = [&](double x) { return c.k.edge_point(e, x, 1).d1[i]; };
                dev = std::max(dev, fd_deviation(p, t, h, d.d1[i], s1));
                dev = std::max(dev, fd_deviation(d1, t, h, d.d2[i], s2));
            }
            w.see(dev, where_edge("edge", e, t));
        }
    }
    return w.done();
}

CheckResult check_face_derivatives(const Context& c) {
    Worst w("face-derivatives", "face first and second derivatives against finite differences", 1e-4, "relative");
    for (int f = 0; f < c.k.count(CAPMESH_FACE); ++f) {
        const auto fi = c.k.face(f);
        const double su = fi.u_range[1] - fi.u_range[0], sv = fi.v_range[1] - fi.v_range[0];
        const double hu = 1e-6 * su, hv = 1e-6 * sv;
        for (double u : interior(fi.u_range[0], fi.u_range[1], 3))
            for (double v : interior(fi.v_range[0], fi.v_range[1], 3)) {
                capmesh_surface_eval d{};
                const double p[2] = {u, v};
                if (!CAPMESH_SUCCEEDED(c.K.eval_face(c.m, f, p, 2, &d))) {
                    w.see(INFINITY, where_face(f, u, v) + ": eval_face failed");
                    continue;
                }
                auto at = [&](double uu, double vv) {
                    const double x[2] = {uu, vv};
                    return c.k.face_point(f, x, 1);
                };
                // Scale each derivative by what is expected of it over the box.
                const double first = std::max(len(d.du) * su, len(d.dv) * sv) + 1e-300;
                double dev = 0;
                for (int i = 0; i < 3; ++i) {
                    dev = std::max(dev, fd_deviation([&](double x) { return at(x, v).p[i]; }, u, hu, d.du[i], first / su));
                    dev = std::max(dev, fd_deviation([&](double x) { return at(u, x).p[i]; }, v, hv, d.dv[i], first / sv));
                    dev = std::max(dev, fd_deviation([&](double x) { return at(x, v).du[i]; }, u, hu, d.duu[i], first / (su * su)));
                    dev = std::max(dev, fd_deviation([&](double x) { return at(u, x).dv[i]; }, v, hv, d.dvv[i], first / (sv * sv)));
                    dev = std::max(dev, fd_deviation([&](double x) { return at(u, x).du[i]; }, v, hv, d.duv[i], first / (su * sv)));
                }
                w.see(dev, where_face(f, u, v));
            }
    }
    return w.done();
}

CheckResult check_pcurves_on_edges(const Context& c) {
    Worst w("pcurve-on-edge", "for every coedge, the face at pcurve(t) is the edge at t", 1.0, "x tolerance");
    for (int co = 0; co < c.k.count(CAPMESH_COEDGE); ++co) {
        const auto ci = c.k.coedge(co);
        const auto ei = c.k.edge(ci.edge);
        // The entities' own tolerances (the model's, the largest of all,
        // would hide a pcurve far off a precise edge), and 32 samples: a
        // pcurve fitted through a few check points strays between them.
        const double own_edge = c.k.tolerance({CAPMESH_EDGE, ci.edge}), own_face = c.k.tolerance({CAPMESH_FACE, ci.face});
        const double limit = 2 * std::max(own_edge, own_face) + 1e-9 * c.diag;
        for (int s = 0; s <= 32; ++s) {
            const double t = ei.t_range[0] + (ei.t_range[1] - ei.t_range[0]) * s / 32.0;
            capmesh_pcurve_eval pc{};
            capmesh_curve_eval ce{};
            capmesh_surface_eval se{};
            if (!CAPMESH_SUCCEEDED(c.K.eval_pcurve(c.m, co, t, 0, &pc)) ||
                !CAPMESH_SUCCEEDED(c.K.eval_edge(c.m, ci.edge, t, 0, &ce)) ||
                !CAPMESH_SUCCEEDED(c.K.eval_face(c.m, ci.face, pc.uv, 0, &se))) {
                w.see(INFINITY, where_edge("coedge", co, t) + ": evaluation failed");
                continue;
            }
            w.see(dist(se.p, ce.p) / limit, where_edge("coedge", co, t) + " (edge " + std::to_string(ci.edge) + ", face " +
                                               std::to_string(ci.face) + ")");
        }
    }
    return w.done();
}

// The uv of a coedge's start or end, in its loop direction.
bool coedge_end(const Context& c, int co, bool at_end, double uv[2]) {
    const auto ci = c.k.coedge(co);
    const auto ei = c.k.edge(ci.edge);
    const bool high = (ci.sense > 0) == at_end;
    capmesh_pcurve_eval pc{};
    if (!CAPMESH_SUCCEEDED(c.K.eval_pcurve(c.m, co, ei.t_range[high ? 1 : 0], 0, &pc))) return false;
    uv[0] = pc.uv[0];
    uv[1] = pc.uv[1];
    return true;
}

CheckResult check_loops_closed(const Context& c) {
    Worst w("loops-closed", "each coedge ends in uv where the next one of its loop starts, up to a period", 1e-3,
            "of the face's uv extent");
    for (int l = 0; l < c.k.count(CAPMESH_LOOP); ++l) {
        const auto coedges = c.k.adjacent(CAPMESH_LOOP, l, CAPMESH_COEDGE);
        if (coedges.empty()) continue;
        const int f = c.k.coedge(coedges[0]).face;
        const auto fi = c.k.face(f);
        const double extent = std::max(fi.u_range[1] - fi.u_range[0], fi.v_range[1] - fi.v_range[0]);
        for (size_t i = 0; i < coedges.size(); ++i) {
            double a[2], b[2];
            const int next = coedges[(i + 1) % coedges.size()];
            if (!coedge_end(c, coedges[i], true, a) || !coedge_end(c, next, false, b)) {
                w.see(INFINITY, "loop " + std::to_string(l) + ": pcurve evaluation failed");
                continue;
            }
            double du = b[0] - a[0], dv = b[1] - a[1];
            if (fi.periodic_u && fi.period_u > 0) du -= fi.period_u * std::round(du / fi.period_u);
            if (fi.periodic_v && fi.period_v > 0) dv -= fi.period_v * std::round(dv / fi.period_v);
            const std::string where = "loop " + std::to_string(l) + " of face " + std::to_string(f) + ", after coedge " +
                                      std::to_string(coedges[i]);
            // A gap in uv that the surface maps within the vertex's tolerance
            // is closed: where the surface stretches (|du| small), a gap the
            // model allows is large in uv.
            capmesh_surface_eval sa{}, sb{};
            const auto ci = c.k.coedge(coedges[i]);
            const auto ei = c.k.edge(ci.edge);
            double vertex_tol = c.k.tolerance({CAPMESH_VERTEX, ci.sense > 0 ? ei.end_vertex : ei.start_vertex});
            if (!(vertex_tol > 0)) vertex_tol = edge_tol(c, ci.edge);
            if (CAPMESH_SUCCEEDED(c.K.eval_face(c.m, f, a, 0, &sa)) && CAPMESH_SUCCEEDED(c.K.eval_face(c.m, f, b, 0, &sb)) &&
                dist(sa.p, sb.p) <= 2 * std::max(vertex_tol, edge_tol(c, ci.edge)) + 1e-9 * c.diag) {
                w.see(0, where);
                continue;
            }
            w.see(std::hypot(du, dv) / extent, where);
        }
    }
    return w.done();
}

CheckResult check_projection(const Context& c) {
    Worst w("projection-round-trip",
            "points of each face, also next to its box sides (poles, seams), project back onto themselves", 1.0,
            "x tolerance");
    const double fractions[] = {1e-6, 1e-3, 0.25, 0.5, 0.75, 1 - 1e-3, 1 - 1e-6};
    for (int f = 0; f < c.k.count(CAPMESH_FACE); ++f) {
        const auto fi = c.k.face(f);
        const double limit = 10 * face_tol(c, f) + 1e-9 * c.diag;
        for (double a : fractions)
            for (double b : fractions) {
                const double uv[2] = {fi.u_range[0] + a * (fi.u_range[1] - fi.u_range[0]),
                                      fi.v_range[0] + b * (fi.v_range[1] - fi.v_range[0])};
                capmesh_surface_eval se{};
                if (!CAPMESH_SUCCEEDED(c.K.eval_face(c.m, f, uv, 0, &se))) continue;
                for (int seeded = 0; seeded < 2; ++seeded) {
                    capmesh_face_projection pr{};
                    const double seed[2] = {uv[0] + 0.01 * (fi.u_range[1] - fi.u_range[0]) * (a < 0.5 ? 1 : -1),
                                            uv[1] + 0.01 * (fi.v_range[1] - fi.v_range[0]) * (b < 0.5 ? 1 : -1)};
                    const std::string where = where_face(f, uv[0], uv[1]) + (seeded ? " (seeded)" : "");
                    if (!CAPMESH_SUCCEEDED(c.K.project_face(c.m, f, se.p, seeded ? seed : nullptr, &pr))) {
                        w.see(INFINITY, where + ": project_face failed");
                        continue;
                    }
                    const capmesh_surface_eval back = c.k.face_point(f, pr.uv);
                    const double su = 1e-9 * (fi.u_range[1] - fi.u_range[0]), sv = 1e-9 * (fi.v_range[1] - fi.v_range[0]);
                    const bool in_box = pr.uv[0] >= fi.u_range[0] - su && pr.uv[0] <= fi.u_range[1] + su &&
                                        pr.uv[1] >= fi.v_range[0] - sv && pr.uv[1] <= fi.v_range[1] + sv;
                    w.see(in_box ? dist(back.p, se.p) / limit : INFINITY, where + (in_box ? "" : ": uv outside the box"));
                }
            }
    }
    return w.done();
}

CheckResult check_degenerate_edges(const Context& c) {
    Worst w("degenerate-zero-length", "degenerate edges, and the surface along their pcurves, are one 3D point", 1.0,
            "x tolerance");
    for (int e = 0; e < c.k.count(CAPMESH_EDGE); ++e) {
        const auto ei = c.k.edge(e);
        if (!ei.degenerate) continue;
        // The edge's own point at its start: eval_vertex is vertex-positions' to check.
        capmesh_curve_eval first{};
        if (!CAPMESH_SUCCEEDED(c.K.eval_edge(c.m, e, ei.t_range[0], 0, &first))) {
            w.see(INFINITY, where_edge("edge", e, ei.t_range[0]) + ": eval_edge failed");
            continue;
        }
        const double* vertex = first.p;
        const double limit = 2 * edge_tol(c, e) + 1e-9 * c.diag;
        for (int s = 0; s <= 4; ++s) {
            const double t = ei.t_range[0] + (ei.t_range[1] - ei.t_range[0]) * s / 4.0;
            const capmesh_curve_eval ce = c.k.edge_point(e, t);
            w.see(dist(ce.p, vertex) / limit, where_edge("edge", e, t));
            for (int co : c.k.adjacent(CAPMESH_EDGE, e, CAPMESH_COEDGE)) {
                capmesh_pcurve_eval pc{};
                if (!CAPMESH_SUCCEEDED(c.K.eval_pcurve(c.m, co, t, 0, &pc))) continue;
                const capmesh_surface_eval se = c.k.face_point(c.k.coedge(co).face, pc.uv);
                w.see(dist(se.p, vertex) / limit, where_edge("coedge", co, t) + " of degenerate edge " + std::to_string(e));
            }
        }
    }
    return w.done("no degenerate edges in this model");
}

CheckResult check_seams(const Context& c) {
    Worst w("seam-one-period-apart", "the two coedges of a seam have pcurves one period apart on a periodic face",
            1e-6, "of the period");
    for (int co = 0; co < c.k.count(CAPMESH_COEDGE); ++co) {
        const auto ci = c.k.coedge(co);
        if (ci.seam_partner <= co) continue;  // each pair once
        const auto fi = c.k.face(ci.face);
        const auto ei = c.k.edge(ci.edge);
        if (!fi.periodic_u && !fi.periodic_v) {
            w.see(INFINITY, "coedges " + std::to_string(co) + " and " + std::to_string(ci.seam_partner) +
                                ": a seam on face " + std::to_string(ci.face) + ", which is not reported periodic");
            continue;
        }
        for (int s = 0; s <= 4; ++s) {
            const double t = ei.t_range[0] + (ei.t_range[1] - ei.t_range[0]) * s / 4.0;
            const capmesh_pcurve_eval a = c.k.pcurve_point(co, t), b = c.k.pcurve_point(ci.seam_partner, t);
            const double du = b.uv[0] - a.uv[0], dv = b.uv[1] - a.uv[1];
            // One of the two directions differs by exactly a period, the other not at all.
            double best = INFINITY;
            if (fi.periodic_u)
                best = std::min(best, (std::abs(std::abs(du) - fi.period_u) + std::abs(dv)) / fi.period_u);
            if (fi.periodic_v)
                best = std::min(best, (std::abs(std::abs(dv) - fi.period_v) + std::abs(du)) / fi.period_v);
            w.see(best, where_edge("seam coedge", co, t) + " and its partner " + std::to_string(ci.seam_partner));
        }
    }
    return w.done("no seams in this model");
}

CheckResult check_orientation(const Context& c) {
    Worst w("closed-shell-volume",
            "normals agree with face orientation: every closed shell has a positive volume, a void's a negative one",
            0.0, "-volume / bbox volume");
    for (int s = 0; s < c.k.count(CAPMESH_SHELL); ++s) {
        const auto faces = c.k.adjacent(CAPMESH_SHELL, s, CAPMESH_FACE);
        // Closed: every non-degenerate edge of the shell is used twice within it.
        std::map<int, int> uses;
        for (int f : faces)
            for (int co : c.k.adjacent(CAPMESH_FACE, f, CAPMESH_COEDGE)) {
                const auto ci = c.k.coedge(co);
                if (!c.k.edge(ci.edge).degenerate) ++uses[ci.edge];
            }
        bool closed = !uses.empty();
        for (const auto& [e, n] : uses) closed = closed && n == 2;
        if (!closed) continue;
        // V = 1/3 of the flux of p through the shell, over the trimmed faces.
        double volume = 0;
        const int n = 48;
        for (int f : faces) {
            const auto fi = c.k.face(f);
            const geom::FaceDomain domain(c.k, f, 16);
            const double hu = (fi.u_range[1] - fi.u_range[0]) / n, hv = (fi.v_range[1] - fi.v_range[0]) / n;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    const double uv[2] = {fi.u_range[0] + (i + 0.5) * hu, fi.v_range[0] + (j + 0.5) * hv};
                    if (!domain.contains({uv[0], uv[1]})) continue;
                    capmesh_surface_eval d{};
                    if (!CAPMESH_SUCCEEDED(c.K.eval_face(c.m, f, uv, 1, &d))) continue;
                    // The face's orientation: sense times du x dv (face_normal
                    // is normal-agrees-with-sense's to check).
                    const double cx = d.du[1] * d.dv[2] - d.du[2] * d.dv[1], cy = d.du[2] * d.dv[0] - d.du[0] * d.dv[2],
                                 cz = d.du[0] * d.dv[1] - d.du[1] * d.dv[0];
                    volume += fi.sense * (d.p[0] * cx + d.p[1] * cy + d.p[2] * cz) * hu * hv / 3;
                }
        }
        double box[6];
        if (!CAPMESH_SUCCEEDED(c.K.bounding_box(c.m, {CAPMESH_SHELL, s}, box))) {
            w.see(INFINITY, "shell " + std::to_string(s) + ": bounding_box failed");
            continue;
        }
        const double box_volume = std::max((box[3] - box[0]) * (box[4] - box[1]) * (box[5] - box[2]), 1e-300);
        // A region's inner shells bound its voids: their faces point into
        // the cavity, so their volume is negative. The outer shell is the
        // region's shell of the largest box.
        bool void_shell = false;
        for (int r : c.k.adjacent(CAPMESH_SHELL, s, CAPMESH_REGION))
            for (int other : c.k.adjacent(CAPMESH_REGION, r, CAPMESH_SHELL)) {
                double b[6];
                if (other == s || !CAPMESH_SUCCEEDED(c.K.bounding_box(c.m, {CAPMESH_SHELL, other}, b))) continue;
                void_shell = void_shell || (b[3] - b[0]) * (b[4] - b[1]) * (b[5] - b[2]) > box_volume;
            }
        std::ostringstream where;
        where << "shell " << s << " (" << faces.size() << " faces" << (void_shell ? ", a void" : "") << "): volume " << volume;
        // A shell that encloses nothing (a sheet held twice, both ways) says
        // nothing of its orientation: its volume is rounding.
        const double relative = (void_shell ? volume : -volume) / box_volume;
        w.see(std::abs(relative) < 1e-9 ? 0.0 : relative, where.str());
        w.r.note += (w.r.note.empty() ? "" : "; ") + where.str();
    }
    return w.done("no closed shell in this model");
}

// Away from singular points, where du x dv is a fair fraction of |du| |dv|.
CheckResult check_normals(const Context& c) {
    Worst w("normal-sense", "face_normal is sense * (du x dv), normalized, away from singular points", 1e-6,
            "|difference|");
    for (int f = 0; f < c.k.count(CAPMESH_FACE); ++f) {
        const auto fi = c.k.face(f);
        for (double u : interior(fi.u_range[0], fi.u_range[1], 4))
            for (double v : interior(fi.v_range[0], fi.v_range[1], 4)) {
                const double uv[2] = {u, v};
                capmesh_surface_eval d{};
                double n[3];
                if (!CAPMESH_SUCCEEDED(c.K.eval_face(c.m, f, uv, 1, &d)) || !CAPMESH_SUCCEEDED(c.K.face_normal(c.m, f, uv, n))) {
                    w.see(INFINITY, where_face(f, u, v) + ": eval_face or face_normal failed");
                    continue;
                }
                const double x[3] = {d.du[1] * d.dv[2] - d.du[2] * d.dv[1], d.du[2] * d.dv[0] - d.du[0] * d.dv[2],
                                     d.du[0] * d.dv[1] - d.du[1] * d.dv[0]};
                const double lx = len(x);
                if (!(lx > 1e-6 * len(d.du) * len(d.dv))) continue;
                const double e[3] = {fi.sense * x[0] / lx, fi.sense * x[1] / lx, fi.sense * x[2] / lx};
                w.see(dist(e, n), where_face(f, u, v));
            }
    }
    return w.done();
}

CheckResult check_loop_orientation(const Context& c) {
    Worst w("loop-orientation", "the outer loop of each face runs counter-clockwise in uv and its holes clockwise", 0,
            "-signed area / area");
    for (int f = 0; f < c.k.count(CAPMESH_FACE); ++f) {
        const auto loops = c.k.adjacent(CAPMESH_FACE, f, CAPMESH_LOOP);
        const geom::FaceDomain domain(c.k, f);
        for (size_t i = 0; i < loops.size() && i < domain.loops().size(); ++i) {
            const double area = domain.signed_area(i);
            if (area == 0) continue;  // a loop around a period encloses nothing in uv
            const double sign = i == 0 ? 1 : -1;
            w.see(-sign * area / std::abs(area), "loop " + std::to_string(loops[i]) + " of face " + std::to_string(f) +
                                                     (i == 0 ? " (outer)" : " (a hole)"));
        }
    }
    return w.done("no loop closes in uv in this model");
}

CheckResult check_pcurve_directions(const Context& c) {
    Worst w("pcurve-direction",
            "each pcurve's derivative maps onto the edge's direction, and each coedge starts, by its sense, where the one "
            "before it in its loop ends",
            30, "deg");
    for (int co = 0; co < c.k.count(CAPMESH_COEDGE); ++co) {
        const auto ci = c.k.coedge(co);
        const auto ei = c.k.edge(ci.edge);
        if (ei.degenerate) continue;
        for (double t : interior(ei.t_range[0], ei.t_range[1], 5)) {
            capmesh_pcurve_eval pc{};
            capmesh_curve_eval ce{};
            capmesh_surface_eval se{};
            if (!CAPMESH_SUCCEEDED(c.K.eval_pcurve(c.m, co, t, 1, &pc)) ||
                !CAPMESH_SUCCEEDED(c.K.eval_edge(c.m, ci.edge, t, 1, &ce)) ||
                !CAPMESH_SUCCEEDED(c.K.eval_face(c.m, ci.face, pc.uv, 1, &se))) {
                w.see(INFINITY, where_edge("coedge", co, t) + ": evaluation failed");
                continue;
            }
            const double mapped[3] = {se.du[0] * pc.d1[0] + se.dv[0] * pc.d1[1], se.du[1] * pc.d1[0] + se.dv[1] * pc.d1[1],
                                      se.du[2] * pc.d1[0] + se.dv[2] * pc.d1[1]};
            // Directions only: a pcurve's parameter follows the edge's within
            // the tolerance in position, not in speed.
            const double lm = len(mapped), lc = len(ce.d1);
            if (!(lm > 0 && lc > 0)) continue;
            const double cosine = (mapped[0] * ce.d1[0] + mapped[1] * ce.d1[1] + mapped[2] * ce.d1[2]) / (lm * lc);
            w.see(std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / M_PI,
                  where_edge("coedge", co, t) + " (edge " + std::to_string(ci.edge) + ")");
        }
    }
    for (int l = 0; l < c.k.count(CAPMESH_LOOP); ++l) {
        const auto coedges = c.k.adjacent(CAPMESH_LOOP, l, CAPMESH_COEDGE);
        for (size_t i = 0; i < coedges.size(); ++i) {
            const auto a = c.k.coedge(coedges[i]), b = c.k.coedge(coedges[(i + 1) % coedges.size()]);
            const auto ea = c.k.edge(a.edge), eb = c.k.edge(b.edge);
            const int a_end = a.sense > 0 ? ea.end_vertex : ea.start_vertex, b_start = b.sense > 0 ? eb.start_vertex : eb.end_vertex;
            w.see(a_end == b_start ? 0 : INFINITY, "loop " + std::to_string(l) + ": coedge " + std::to_string(coedges[i]) +
                                                       " ends at vertex " + std::to_string(a_end) + ", the next starts at " +
                                                       std::to_string(b_start));
        }
    }
    return w.done();
}

CheckResult check_vertices(const Context& c) {
    Worst w("vertex-positions", "eval_vertex is where each of its edges, and each coedge's pcurve on its face, begins or ends",
            1.0, "x tolerance");
    for (int e = 0; e < c.k.count(CAPMESH_EDGE); ++e) {
        const auto ei = c.k.edge(e);
        const double limit = 2 * edge_tol(c, e) + 1e-9 * c.diag;
        for (int end = 0; end < 2; ++end) {
            const int v = end ? ei.end_vertex : ei.start_vertex;
            const double t = ei.t_range[end];
            double p[3];
            capmesh_curve_eval ce{};
            if (!CAPMESH_SUCCEEDED(c.K.eval_vertex(c.m, v, p)) || !CAPMESH_SUCCEEDED(c.K.eval_edge(c.m, e, t, 0, &ce))) {
                w.see(INFINITY, "vertex " + std::to_string(v) + " of edge " + std::to_string(e) + ": evaluation failed");
                continue;
            }
            w.see(dist(p, ce.p) / limit, "vertex " + std::to_string(v) + " against " + where_edge("edge", e, t));
            for (int co : c.k.adjacent(CAPMESH_EDGE, e, CAPMESH_COEDGE)) {
                capmesh_pcurve_eval pc{};
                capmesh_surface_eval se{};
                if (!CAPMESH_SUCCEEDED(c.K.eval_pcurve(c.m, co, t, 0, &pc)) ||
                    !CAPMESH_SUCCEEDED(c.K.eval_face(c.m, c.k.coedge(co).face, pc.uv, 0, &se)))
                    continue;
                const double face_limit = 2 * std::max(edge_tol(c, e), face_tol(c, c.k.coedge(co).face)) + 1e-9 * c.diag;
                w.see(dist(p, se.p) / face_limit, "vertex " + std::to_string(v) + " against " + where_edge("coedge", co, t));
            }
        }
    }
    return w.done();
}

CheckResult check_boxes(const Context& c) {
    Worst w("bounding-box", "the boxes of the model, its faces, edges and vertices contain their sampled points", 1.0,
            "x tolerance");
    double model_box[6];
    if (!CAPMESH_SUCCEEDED(c.K.bounding_box(c.m, {CAPMESH_MODEL, 0}, model_box))) {
        const auto info = c.k.info();
        std::copy(info.bbox, info.bbox + 6, model_box);
    }
    // How far p lies outside the box, over the tolerance.
    auto outside = [&](const double* box, const double* p, double limit) {
        double d = 0;
        for (int i = 0; i < 3; ++i) d = std::max({d, box[i] - p[i], p[i] - box[i + 3]});
        return d / limit;
    };
    // Each entity's box, asked for once (a tight box can cost the kernel).
    std::map<std::pair<int, int>, std::optional<std::array<double, 6>>> boxes;
    auto see = [&](capmesh_entity entity, const double* p, double limit, const std::string& where) {
        auto [it, added] = boxes.try_emplace({entity.kind, entity.index});
        if (added) {
            std::array<double, 6> box;
            if (CAPMESH_SUCCEEDED(c.K.bounding_box(c.m, entity, box.data()))) it->second = box;
        }
        if (!it->second) {
            w.see(INFINITY, where + ": bounding_box failed");
            return;
        }
        w.see(std::max(outside(it->second->data(), p, limit), outside(model_box, p, limit)), where);
    };
    for (int v = 0; v < c.k.count(CAPMESH_VERTEX); ++v) {
        double p[3];
        if (CAPMESH_SUCCEEDED(c.K.eval_vertex(c.m, v, p))) see({CAPMESH_VERTEX, v}, p, c.tol + 1e-9 * c.diag, "vertex " + std::to_string(v));
    }
    for (int e = 0; e < c.k.count(CAPMESH_EDGE); ++e) {
        const auto ei = c.k.edge(e);
        for (int s = 0; s <= 8; ++s) {
            const double t = ei.t_range[0] + (ei.t_range[1] - ei.t_range[0]) * s / 8.0;
            capmesh_curve_eval ce{};
            if (CAPMESH_SUCCEEDED(c.K.eval_edge(c.m, e, t, 0, &ce)))
                see({CAPMESH_EDGE, e}, ce.p, 2 * edge_tol(c, e) + 1e-9 * c.diag, where_edge("edge", e, t));
        }
    }
    // Face points: along the pcurves, and inside the loops where they all
    // close in uv, away from them by a fiftieth of the extent (the polygons
    // are samples of the trimming curves).
    const int n = 8;
    for (int f = 0; f < c.k.count(CAPMESH_FACE); ++f) {
        const auto fi = c.k.face(f);
        const double limit = 2 * face_tol(c, f) + 1e-9 * c.diag;
        const geom::FaceDomain domain(c.k, f);
        for (const auto& loop : domain.loops())
            for (const auto& uv : loop) {
                capmesh_surface_eval se{};
                if (CAPMESH_SUCCEEDED(c.K.eval_face(c.m, f, uv.data(), 0, &se)))
                    see({CAPMESH_FACE, f}, se.p, limit, where_face(f, uv[0], uv[1]) + " (on a loop)");
            }
        const double margin = 0.02 * std::max(fi.u_range[1] - fi.u_range[0], fi.v_range[1] - fi.v_range[0]);
        for (double u : interior(fi.u_range[0], fi.u_range[1], n))
            for (double v : interior(fi.v_range[0], fi.v_range[1], n)) {
                const bool inside = domain.contains({u, v});
                const double nearest = domain.distance_to_loops({u, v});
                if (!inside || nearest < margin) continue;
                const double uv[2] = {u, v};
                capmesh_surface_eval se{};
                if (CAPMESH_SUCCEEDED(c.K.eval_face(c.m, f, uv, 0, &se))) see({CAPMESH_FACE, f}, se.p, limit, where_face(f, u, v));
            }
    }
    return w.done();
}

}  // namespace

std::vector<CheckResult> check_kernel(const KernelView& k) {
    const auto info = k.info();
    const double diag = std::sqrt(std::pow(info.bbox[3] - info.bbox[0], 2) + std::pow(info.bbox[4] - info.bbox[1], 2) +
                                  std::pow(info.bbox[5] - info.bbox[2], 2));
    const Context c{k, k.kernel(), k.model(), std::max(diag, 1e-300), std::max(info.tolerance, 1e-12 * diag)};
    // A kernel call a check cannot go on without fails that check, naming the call.
    auto guarded = [&](CheckResult (*check)(const Context&), const char* name) {
        try {
            return check(c);
        } catch (const KernelFailure& f) {
            CheckResult r;
            r.name = name;
            r.description = "stopped by a failed kernel call";
            r.status = CheckResult::kFail;
            r.worst = INFINITY;
            r.where = f.what();
            return r;
        }
    };
    return {guarded(check_edge_derivatives, "edge-derivatives"), guarded(check_face_derivatives, "face-derivatives"),
            guarded(check_pcurves_on_edges, "pcurve-on-edge"),   guarded(check_loops_closed, "loops-closed"),
            guarded(check_projection, "projection-round-trip"),  guarded(check_degenerate_edges, "degenerate-zero-length"),
            guarded(check_seams, "seam-one-period-apart"),       guarded(check_orientation, "closed-shell-volume"),
            guarded(check_normals, "normal-sense"),              guarded(check_loop_orientation, "loop-orientation"),
            guarded(check_pcurve_directions, "pcurve-direction"), guarded(check_vertices, "vertex-positions"),
            guarded(check_boxes, "bounding-box")};
}

}  // namespace capmesh::host
