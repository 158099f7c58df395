#include "edge_discretization.h"
#include "surface_ridges.h"

#include "geom/corner_angles.h"
#include "geom/quality.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <thread>
#include <cmath>

namespace capmesh::mesher {

double turn_limited_size(double kappa) {
    constexpr double kMaxTurnRad = kMaxTurnDeg * 3.14159265358979323846 / 180;
    return kappa > 0 ? kMaxTurnRad / kappa : 1e300;
}

double edge_point_size(const KernelView& k, const SizeField& sizes, int edge, double t) {
    const capmesh_kernel& K = k.kernel();
    const capmesh_curve_eval c = k.edge_point(edge, t, 2);
    const double speed = std::sqrt(c.d1[0] * c.d1[0] + c.d1[1] * c.d1[1] + c.d1[2] * c.d1[2]);
    double h = sizes.h_max();
    // The edge's own curvature refines it like a face's would, and however
    // large the size, a curve turns by at most kMaxTurnDeg per segment.
    if (speed > 0 && K.edge_curvature) {
        double kappa = 0;
        if (CAPMESH_SUCCEEDED(K.edge_curvature(k.model(), edge, t, &kappa))) {
            h = std::min(h, std::max(sizes.curvature_size(kappa), sizes.h_min()));
            h = std::min(h, std::max(turn_limited_size(kappa), kTurnFloor * sizes.h()));
        }
    }
    bool any_face = false;
    for (int co : k.adjacent(CAPMESH_EDGE, edge, CAPMESH_COEDGE)) {
        const auto ci = k.coedge(co);
        capmesh_pcurve_eval pc{};
        if (!CAPMESH_SUCCEEDED(K.eval_pcurve(k.model(), co, t, 0, &pc))) continue;
        capmesh_curvature kc{};
        const bool has_k = K.face_curvature && K.face_curvature(k.model(), ci.face, pc.uv, &kc) == CAPMESH_OK;
        h = std::min(h, sizes.direction_size(ci.face, edge, c.p, has_k ? &kc : nullptr, c.d1));
        any_face = true;
    }
    if (!any_face) h = std::min(h, sizes.direction_size(-1, edge, c.p, nullptr, c.d1));
    return h;
}

namespace {

// A face corner sharper than kSharpWedgeDeg, seen from one of its two edges.
// Across a wedge of angle a, at arc length d from its apex, the face is
// w = 2 sin(a / 2) d wide: with segments of the global size there, every
// triangle in the wedge is as thin as the wedge. Graded as w grows, only the
// apex triangle keeps the corner's angle (see grade_into_wedges).
struct WedgeEnd {
    bool at_start = false;  // the apex is the edge's start vertex
    double width_per_length = 0;  // 2 sin(a / 2)
};
constexpr double kSharpWedgeDeg = 40;

std::vector<std::vector<WedgeEnd>> sharp_wedge_ends(const KernelView& k, const std::vector<FaceCorner>& corners,
                                                    int edge_count) {
    std::vector<std::vector<WedgeEnd>> out(static_cast<size_t>(edge_count));
    const double pi = std::acos(-1.0);
    for (const FaceCorner& c : corners) {
        if (!(c.angle_deg < kSharpWedgeDeg && c.angle_deg >= kCuspDeg)) continue;
        // A corner two faces share between the same two edges (a knife-edge
        // wing tip, both skins) is left alone: there the skins nearly touch,
        // and graded rows squeezed into both fold the front.
        if (faces_at_corner(corners, c) > 1) continue;
        // A wedge shorter than the size is graded too: left at the size, a
        // blade's tip cap held two triangles of 6 degrees; graded, 30 over
        // 9 (the blade beside it takes the finer sizes near its tip).
        if (c.edge_in < 0 || c.edge_out < 0 || c.edge_in >= edge_count || c.edge_out >= edge_count) continue;
        const double w = 2 * std::sin(c.angle_deg * pi / 360);
        for (int e : {c.edge_in, c.edge_out}) {
            if (e < 0 || e >= edge_count) continue;
            const auto ei = k.edge(e);
            if (ei.closed || ei.start_vertex == ei.end_vertex) continue;  // which end is ambiguous
            const bool at_start = ei.start_vertex == c.vertex;
            if (!at_start && ei.end_vertex != c.vertex) continue;
            auto& ends = out[static_cast<size_t>(e)];
            const auto same = std::find_if(ends.begin(), ends.end(), [&](const WedgeEnd& x) { return x.at_start == at_start; });
            if (same == ends.end()) ends.push_back({at_start, w});
            else same->width_per_length = std::min(same->width_per_length, w);
        }
    }
    return out;
}

// A corner whose two curves bend towards each other: a lens's blunt end,
// such as a blade's rounded tip cap. The corner is wide, but a few sizes
// from it the face is much narrower than the corner's angle promises, and
// the triangle at the corner (the vertex and the first node of each curve)
// is as thin as the chords from the vertex to those nodes make it: the
// angle at the vertex between the chords to the points of both curves at
// the same arc length from it.
struct ClosingEnd {
    bool at_start = false;
    std::vector<double> s, chord_angle_deg;  // arc length from the vertex; the angle there
};
// The first segment ends before that angle falls under kClosingDeg; corners
// under kClosingCornerDeg are sized at their vertex instead (feature_size.h).
constexpr double kClosingDeg = 12;
constexpr int kClosingSamples = 48;

// Points of an edge by arc length from one of its ends, out to its middle
// or just past `reach`.
struct ArcSamples {
    std::vector<double> s;
    std::vector<std::array<double, 3>> p;
    // The point at arc length `at` (linear between samples), or false beyond the samples.
    bool at(double arc, std::array<double, 3>& out) const {
        if (s.empty() || arc > s.back()) return false;
        const size_t i = static_cast<size_t>(std::lower_bound(s.begin(), s.end(), arc) - s.begin());
        if (i == 0) {
            out = p[0];
            return true;
        }
        const double f = (arc - s[i - 1]) / std::max(s[i] - s[i - 1], 1e-300);
        for (int d = 0; d < 3; ++d) out[static_cast<size_t>(d)] = p[i - 1][static_cast<size_t>(d)] + f * (p[i][static_cast<size_t>(d)] - p[i - 1][static_cast<size_t>(d)]);
        return true;
    }
};

ArcSamples arc_samples(const KernelView& k, int e, bool from_start, double reach) {
    ArcSamples out;
    const auto ei = k.edge(e);
    const double t0 = ei.t_range[0], t1 = ei.t_range[1];
    double arc = 0;
    for (int i = 0; i <= kClosingSamples; ++i) {
        const double f = 0.5 * i / kClosingSamples;
        capmesh_curve_eval cv{};
        if (!CAPMESH_SUCCEEDED(k.kernel().eval_edge(k.model(), e, from_start ? t0 + f * (t1 - t0) : t1 - f * (t1 - t0), 0, &cv))) break;
        const std::array<double, 3> q{cv.p[0], cv.p[1], cv.p[2]};
        if (!out.p.empty())
            arc += std::sqrt(std::pow(q[0] - out.p.back()[0], 2) + std::pow(q[1] - out.p.back()[1], 2) + std::pow(q[2] - out.p.back()[2], 2));
        out.s.push_back(arc);
        out.p.push_back(q);
        if (arc > reach) break;
    }
    return out;
}

std::vector<std::vector<ClosingEnd>> closing_ends(const KernelView& k, const std::vector<FaceCorner>& corners,
                                                  int edge_count, double h) {
    std::vector<std::vector<ClosingEnd>> out(static_cast<size_t>(edge_count));
    const double pi = std::acos(-1.0);
    auto end_at = [&](int e, int vertex) {  // 1: starts there, 0: ends there, -1: neither or both
        const auto ei = k.edge(e);
        if (ei.closed || ei.start_vertex == ei.end_vertex) return -1;  // which end is ambiguous
        return ei.start_vertex == vertex ? 1 : ei.end_vertex == vertex ? 0 : -1;
    };
    for (const FaceCorner& c : corners) {
        if (!(c.angle_deg >= kClosingCornerDeg) || c.edge_in < 0 || c.edge_out < 0 || c.edge_in >= edge_count ||
            c.edge_out >= edge_count || c.edge_in == c.edge_out)
            continue;
        const int in_end = end_at(c.edge_in, c.vertex), out_end = end_at(c.edge_out, c.vertex);
        if (in_end < 0 || out_end < 0) continue;
        // Out to the global size (no first segment is longer) or the edges' middles.
        const ArcSamples a = arc_samples(k, c.edge_in, in_end == 1, h), b = arc_samples(k, c.edge_out, out_end == 1, h);
        if (a.s.size() < 2 || b.s.size() < 2) continue;
        ClosingEnd end;
        const std::array<double, 3>& apex = a.p[0];
        for (size_t i = 1; i < a.s.size(); ++i) {
            std::array<double, 3> q{};
            if (!b.at(a.s[i], q)) break;
            double u[3], v[3], uu = 0, vv = 0, uv = 0;
            for (size_t d = 0; d < 3; ++d) {
                u[d] = a.p[i][d] - apex[d];
                v[d] = q[d] - apex[d];
                uu += u[d] * u[d];
                vv += v[d] * v[d];
                uv += u[d] * v[d];
            }
            if (!(uu > 0 && vv > 0)) break;
            end.s.push_back(a.s[i]);
            end.chord_angle_deg.push_back(std::acos(std::clamp(uv / std::sqrt(uu * vv), -1.0, 1.0)) * 180 / pi);
        }
        if (end.s.empty()) continue;
        // The same chords seen from both edges.
        end.at_start = in_end == 1;
        out[static_cast<size_t>(c.edge_in)].push_back(end);
        end.at_start = out_end == 1;
        out[static_cast<size_t>(c.edge_out)].push_back(std::move(end));
    }
    return out;
}

// Where the first segment out of a closing corner ends: before the chord
// angle falls under kClosingDeg, when it does so within r0 (the size at the
// vertex); 0 when it never does, or does at once (a thin corner).
double closing_reach(double r0, const std::vector<ClosingEnd>& ends, bool at_start) {
    double reach = 0;
    for (const ClosingEnd& c : ends) {
        if (c.at_start != at_start) continue;
        for (size_t i = 0; i < c.s.size() && c.s[i] < r0; ++i) {
            if (c.chord_angle_deg[i] < kClosingDeg) {
                if (i > 0) reach = reach > 0 ? std::min(reach, c.s[i - 1]) : c.s[i - 1];
                break;
            }
        }
    }
    return reach;
}

// Each edge's ends at cusps, one per end (the first cusp found there).
std::vector<std::vector<CuspEnd>> cusp_ends(const std::vector<Cusp>& cusps, int edge_count) {
    std::vector<std::vector<CuspEnd>> out(static_cast<size_t>(edge_count));
    for (const Cusp& c : cusps)
        for (const auto& [e, end] : {std::pair{c.corner.edge_in, &c.along_in}, std::pair{c.corner.edge_out, &c.along_out}}) {
            if (!*end) continue;
            auto& ends = out[static_cast<size_t>(e)];
            const bool at_start = (*end)->at_start;
            if (std::none_of(ends.begin(), ends.end(), [at_start](const CuspEnd& x) { return x.at_start == at_start; }))
                ends.push_back(**end);
        }
    return out;
}

// Sizes along an edge out of a cusp: the first segment reaches to where the
// gap to the other curve is tan(kCuspNextDeg) of the size there (r0, the
// size at the vertex), so that one sliver, the corner's own, is left
// instead of a row of them; not further than kCuspReach r0.
// Returns which ends (start, end) it lengthened.
std::array<bool, 2> reach_past_cusps(std::vector<double>& h, const std::vector<double>& s, const std::vector<CuspEnd>& ends) {
    std::array<bool, 2> reached{};
    for (const CuspEnd& c : ends) {
        const size_t apex = c.at_start ? 0 : h.size() - 1;
        const double r0 = h[apex];
        const double reach = cusp_reach(c, r0);
        if (!(reach > r0) || reach > kCuspReach * r0) continue;  // already past it, or never
        for (size_t i = 0; i < h.size(); ++i) {
            const double d = c.at_start ? s[i] : s.back() - s[i];
            if (d < reach) h[i] = std::max(h[i], reach);
        }
        reached[c.at_start ? 0 : 1] = true;
    }
    return reached;
}

// Sizes along an edge into a sharp wedge: the first segment keeps the size
// at the apex (r0), and from there to kWedgeReach r0 the size follows the
// wedge's width, so that each triangle across it is near equilateral: the
// segments grow geometrically, by 2 sin(a / 2) / (sqrt(3) / 2) per segment.
// The reach is bounded because the edge's other faces take these sizes too
// (a blade's tip cap is such a wedge: graded along its whole length, the
// blade beside it got sizes a quarter of its own).
constexpr double kWedgeReach = 6;
void grade_into_wedges(std::vector<double>& h, const std::vector<double>& s, const std::vector<WedgeEnd>& ends,
                       double h_min, double ratio) {
    if (ends.empty()) return;
    const double across = 2 / std::sqrt(3.0);  // side of the equilateral triangle across a unit width
    std::vector<double> keep(h.size(), 0);     // apex segments, kept as they are
    for (const WedgeEnd& w : ends) {
        const size_t apex = w.at_start ? 0 : h.size() - 1;
        const double r0 = h[apex];
        for (size_t i = 0; i < h.size(); ++i) {
            const double d = w.at_start ? s[i] : s.back() - s[i];
            if (d < r0) keep[i] = std::max(keep[i], h[i]);
            else if (d <= kWedgeReach * r0) h[i] = std::min(h[i], std::max(across * w.width_per_length * d, h_min));
        }
    }
    // Graded again beyond the reach; the apex segments are restored after.
    for (size_t i = 1; i < h.size(); ++i) h[i] = std::min(h[i], h[i - 1] + (ratio - 1) * (s[i] - s[i - 1]));
    for (size_t i = h.size() - 1; i-- > 0;) h[i] = std::min(h[i], h[i + 1] + (ratio - 1) * (s[i + 1] - s[i]));
    for (size_t i = 0; i < h.size(); ++i)
        if (keep[i] > 0) h[i] = keep[i];
}

// The integral n(t) of ds / h sampled along one edge.
struct EdgeSamples {
    std::vector<double> t, n, h;
    int segments = 1;
    bool forced = false;
    std::array<bool, 2> cusp_reach{};  // see EdgeMesh
    std::vector<double> targets;  // n at the interior nodes, when not evenly spaced (closing corners)
};

// The edge sampled at `count` + 1 even parameters: sizes (before the
// gradation along it) and arc lengths.
struct RawSamples {
    std::vector<double> t, h, s;
    std::vector<std::array<double, 3>> p;
};

// Near a small size source (a refinement box at a vertex, a short edge or a
// thin strip beside a long edge) the size can fall far below the even
// sampling step, and n(t) interpolated across the step would spread the
// nodes evenly there (a box at a cone's apex gave its seam evenly spaced
// nodes). An interval longer than kStepPerSize of the smaller size at its
// ends is halved where the size changes across it by more than kSizeJump
// (at most kMostExtraSamples per edge). Where the size is about even, the
// interpolation is exact enough, and those edges keep their nodes.
constexpr double kStepPerSize = 0.25, kSizeJump = 1.5;
constexpr int kMostExtraSamples = 4096;

void refine_where_sizes_fall(const KernelView& k, const SizeField& sizes, const Gradation& gradation, int e,
                             RawSamples& r) {
    struct Sample {
        double t;
        std::array<double, 3> p;
        double h;  // the size field's (what sample_edge then grades)
        double g;  // h graded along the edge: what the interval is judged by
    };
    const double slope = std::max(sizes.options().gradation - 1, 0.0);
    auto chord = [](const Sample& a, const Sample& b) {
        return std::sqrt(std::pow(a.p[0] - b.p[0], 2) + std::pow(a.p[1] - b.p[1], 2) + std::pow(a.p[2] - b.p[2], 2));
    };
    auto between = [&](const Sample& a, const Sample& b) {
        const double t = 0.5 * (a.t + b.t);
        const capmesh_curve_eval c = k.edge_point(e, t);
        Sample m{t, {c.p[0], c.p[1], c.p[2]}, edge_point_size(k, sizes, e, t), 0};
        if (sizes.options().gradation > 1) m.h = gradation.apply(m.p.data(), m.h);
        m.g = m.h;
        if (slope > 0) m.g = std::min({m.g, a.g + slope * chord(a, m), b.g + slope * chord(m, b)});
        return m;
    };
    auto coarse = [&](const Sample& a, const Sample& b) {
        const double lo = std::min(a.g, b.g), hi = std::max(a.g, b.g), length = chord(a, b);
        return length > kStepPerSize * lo && hi > kSizeJump * lo;
    };
    std::vector<Sample> in(r.t.size());
    for (size_t i = 0; i < r.t.size(); ++i) in[i] = Sample{r.t[i], r.p[i], r.h[i], r.h[i]};
    if (slope > 0) {
        for (size_t i = 1; i < in.size(); ++i) in[i].g = std::min(in[i].g, in[i - 1].g + slope * (r.s[i] - r.s[i - 1]));
        for (size_t i = in.size() - 1; i-- > 0;) in[i].g = std::min(in[i].g, in[i + 1].g + slope * (r.s[i + 1] - r.s[i]));
    }
    bool any = false;
    for (size_t i = 1; i < in.size() && !any; ++i) any = coarse(in[i - 1], in[i]);
    if (!any) return;
    std::vector<Sample> out{in.front()};
    int extra = 0;
    // Emits the samples after a up to b, halving [a, b] while it is coarse.
    auto split = [&](auto&& self, const Sample& a, const Sample& b, int depth) -> void {
        if (depth < 30 && extra < kMostExtraSamples && coarse(a, b)) {
            const Sample m = between(a, b);
            ++extra;
            self(self, a, m, depth + 1);
            self(self, m, b, depth + 1);
            return;
        }
        out.push_back(b);
    };
    for (size_t i = 1; i < in.size(); ++i) split(split, in[i - 1], in[i], 0);
    r.t.resize(out.size());
    r.h.resize(out.size());
    r.p.resize(out.size());
    r.s.assign(out.size(), 0.0);
    for (size_t i = 0; i < out.size(); ++i) {
        r.t[i] = out[i].t;
        r.h[i] = out[i].h;
        r.p[i] = out[i].p;
        if (i > 0) r.s[i] = r.s[i - 1] + chord(out[i - 1], out[i]);
    }
}

RawSamples raw_samples(const KernelView& k, const SizeField& sizes, const Gradation& gradation, int e,
                       const capmesh_edge_info& ei, int count) {
    RawSamples r;
    r.t.resize(static_cast<size_t>(count) + 1);
    r.h.resize(static_cast<size_t>(count) + 1);
    r.s.assign(static_cast<size_t>(count) + 1, 0.0);
    r.p.resize(static_cast<size_t>(count) + 1);
    std::array<double, 3> previous{};
    const double t0 = ei.t_range[0], t1 = ei.t_range[1];
    for (size_t i = 0; i <= static_cast<size_t>(count); ++i) {
        r.t[i] = t0 + (t1 - t0) * static_cast<double>(i) / count;
        const capmesh_curve_eval c = k.edge_point(e, r.t[i]);
        const std::array<double, 3> p{c.p[0], c.p[1], c.p[2]};
        r.p[i] = p;
        r.h[i] = edge_point_size(k, sizes, e, r.t[i]);
        if (sizes.options().gradation > 1) r.h[i] = gradation.apply(p.data(), r.h[i]);
        if (i > 0)
            r.s[i] = r.s[i - 1] + std::sqrt(std::pow(p[0] - previous[0], 2) + std::pow(p[1] - previous[1], 2) +
                                            std::pow(p[2] - previous[2], 2));
        previous = p;
    }
    return r;
}

// Kinks of an edge's curve: where its tangent turns by kRidgeTurnDeg or more
// within 2 kRidgeHalfWidth sizes of arc (a C0 knot, or a section's leading
// edge far sharper than the size), as a ridge of a face turns
// (surface_ridges.h). A face's ridge ends on its boundary at such a point,
// and the edge needs a node there for the ridge's mesh edges to reach. Found
// on the samples' chords, each located by bisection on the tangent halfway
// between the two flanks'. Parameters, increasing, half a size at least from
// the ends. Lines, circles and ellipses have none.
std::vector<double> curve_kinks(const KernelView& k, int e, const capmesh_edge_info& ei, const RawSamples& r) {
    std::vector<double> out;
    if (ei.curve == CAPMESH_GEOM_LINE || ei.curve == CAPMESH_GEOM_CIRCLE || ei.curve == CAPMESH_GEOM_ELLIPSE) return out;
    const size_t n = r.t.size();
    if (n < 3) return out;
    auto chord = [&](size_t a) {  // unit direction of chord a (sample a to a + 1)
        P3 d{r.p[a + 1][0] - r.p[a][0], r.p[a + 1][1] - r.p[a][1], r.p[a + 1][2] - r.p[a][2]};
        const double l = norm(d);
        return l > 0 ? P3{d[0] / l, d[1] / l, d[2] / l} : P3{0, 0, 0};
    };
    auto tangent = [&](double t) {
        const capmesh_curve_eval c = k.edge_point(e, t, 1);
        const P3 d{c.d1[0], c.d1[1], c.d1[2]};
        const double l = norm(d);
        return l > 0 ? P3{d[0] / l, d[1] / l, d[2] / l} : P3{0, 0, 0};
    };
    // hot[i]: sample i lies between two chords that turn as a kink does.
    std::vector<char> hot(n, 0);
    for (size_t a = 0; a + 2 < n; ++a) {
        const P3 da = chord(a);
        for (size_t b = a + 1; b + 1 < n; ++b) {
            const double window = 2 * kRidgeHalfWidth * std::min(r.h[a + 1], r.h[b]);
            if (b > a + 1 && r.s[b] - r.s[a + 1] > window) break;
            if (angle_between(da, chord(b)) >= kRidgeTurnDeg)
                for (size_t i = a + 1; i <= b; ++i) hot[i] = 1;
        }
    }
    for (const auto& [first, last] : flag_runs(hot, 1, n - 2)) {
        // The flanks: the chords before and after the run.
        const size_t a = first - 1, b = last;
        const P3 da = chord(a), db = chord(b);
        const double whole = angle_between(da, db);
        if (whole < kRidgeTurnDeg) continue;
        const P3 d{da[0] - db[0], da[1] - db[1], da[2] - db[2]};
        double lo = r.t[a], hi = r.t[b + 1];
        for (int it = 0; it < 60 && hi - lo > 1e-12 * (ei.t_range[1] - ei.t_range[0]); ++it) {
            const double mid = 0.5 * (lo + hi);
            (dot(tangent(mid), d) > 0 ? lo : hi) = mid;
        }
        const double t = 0.5 * (lo + hi);
        const capmesh_curve_eval c = k.edge_point(e, t, 1);
        const double speed = std::sqrt(c.d1[0] * c.d1[0] + c.d1[1] * c.d1[1] + c.d1[2] * c.d1[2]);
        const double h = std::min(r.h[a + 1], r.h[b]);
        if (!(speed > 0)) continue;
        // Most of the turn within the window: a sparsely sampled bend turns
        // as much from chord to chord.
        const double dt = kRidgeHalfWidth * h / speed;
        if (angle_between(tangent(std::max(t - dt, ei.t_range[0])), tangent(std::min(t + dt, ei.t_range[1]))) < kRidgeConcentration * whole)
            continue;
        // Arc length to the ends, by the samples.
        const size_t j = static_cast<size_t>(std::lower_bound(r.t.begin(), r.t.end(), t) - r.t.begin());
        const double arc = r.s[std::min(j, n - 1)];
        if (arc < 0.5 * h || r.s.back() - arc < 0.5 * h) continue;
        out.push_back(t);
    }
    return out;
}

// Samples per target size along an edge, and the bounds of their count: a
// short edge needs few (most of a model's edges are a few sizes long), and
// sizes vary slowly along an edge (by the gradation at most, between
// curvature changes), so ten per size integrate n(t) well.
constexpr int kSamplesPerSize = 10;
constexpr int kFewestSamples = 32;
constexpr int kMostSamples = 200;

EdgeSamples sample_edge(const KernelView& k, const SizeField& sizes, const Gradation& gradation, int e,
                        const capmesh_edge_info& ei, const std::vector<WedgeEnd>& wedges, const std::vector<CuspEnd>& cusps,
                        const std::vector<ClosingEnd>& closing) {
    const double ratio = sizes.options().gradation;
    RawSamples raw = raw_samples(k, sizes, gradation, e, ei, kFewestSamples);
    const double smallest = std::max(*std::min_element(raw.h.begin(), raw.h.end()), sizes.h_min());
    // Graded into a sharp wedge, sizes fall towards the apex far below the
    // sampled ones: such an edge keeps the most samples.
    const double wanted = wedges.empty() ? std::ceil(kSamplesPerSize * raw.s.back() / smallest) : kMostSamples;
    if (wanted > kFewestSamples)
        raw = raw_samples(k, sizes, gradation, e, ei, static_cast<int>(std::min<double>(wanted, kMostSamples)));
    refine_where_sizes_fall(k, sizes, gradation, e, raw);
    const std::vector<double> kinks = curve_kinks(k, e, ei, raw);
    EdgeSamples out;
    out.t = std::move(raw.t);
    out.h = std::move(raw.h);
    const std::vector<double>& s = raw.s;
    out.n.assign(out.t.size(), 0.0);
    // Gradation along the edge, both ways.
    if (ratio > 1) {
        for (size_t i = 1; i < out.h.size(); ++i) out.h[i] = std::min(out.h[i], out.h[i - 1] + (ratio - 1) * (s[i] - s[i - 1]));
        for (size_t i = out.h.size() - 1; i-- > 0;) out.h[i] = std::min(out.h[i], out.h[i + 1] + (ratio - 1) * (s[i + 1] - s[i]));
    }
    // After the gradation pass, which would shrink the apex segment too.
    if (ratio > 1) grade_into_wedges(out.h, s, wedges, sizes.h_min(), ratio);
    out.cusp_reach = reach_past_cusps(out.h, s, cusps);
    for (size_t i = 1; i < out.n.size(); ++i)
        out.n[i] = out.n[i - 1] + 0.5 * (s[i] - s[i - 1]) * (1 / out.h[i - 1] + 1 / out.h[i]);
    const double total = out.n.back();
    // Round, then keep total / N inside [1/sqrt2, sqrt2] where the edge allows it.
    out.segments = std::max(1, static_cast<int>(std::lround(total)));
    if (total / out.segments > std::sqrt(2.0)) ++out.segments;
    if (out.segments > 1 && total / out.segments < 1 / std::sqrt(2.0)) --out.segments;
    // Out of a closing corner the first node sits at the reach, and the
    // rest of the edge is split evenly (one segment at least).
    const std::array<double, 2> reach{closing_reach(out.h.front(), closing, true), closing_reach(out.h.back(), closing, false)};
    if ((reach[0] > 0 || reach[1] > 0) && reach[0] + reach[1] < 0.8 * s.back() && !ei.closed) {
        auto n_at = [&](double arc) {
            const size_t i = static_cast<size_t>(std::lower_bound(s.begin(), s.end(), arc) - s.begin());
            if (i == 0) return out.n.front();
            if (i >= s.size()) return out.n.back();
            return out.n[i - 1] + (arc - s[i - 1]) / std::max(s[i] - s[i - 1], 1e-300) * (out.n[i] - out.n[i - 1]);
        };
        const double n0 = reach[0] > 0 ? n_at(reach[0]) : 0, n1 = reach[1] > 0 ? n_at(s.back() - reach[1]) : total;
        // As many segments as the sizes ask for in all: the two curves of a
        // lens then split alike, whatever their lengths beyond the reaches.
        const int middle = std::max(1, out.segments - (reach[0] > 0) - (reach[1] > 0));
        if (reach[0] > 0) out.targets.push_back(n0);
        for (int q = 1; q < middle; ++q) out.targets.push_back(n0 + (n1 - n0) * q / middle);
        if (reach[1] > 0) out.targets.push_back(n1);
        out.segments = static_cast<int>(out.targets.size()) + 1;
    }
    // A node on every kink: the pieces between kinks (and the closing
    // reaches) get their sizes' share of segments each, one at least.
    if (!kinks.empty()) {
        auto n_at_t = [&](double t) {
            const size_t i = static_cast<size_t>(std::lower_bound(out.t.begin(), out.t.end(), t) - out.t.begin());
            if (i == 0) return out.n.front();
            if (i >= out.t.size()) return out.n.back();
            return out.n[i - 1] + (t - out.t[i - 1]) / std::max(out.t[i] - out.t[i - 1], 1e-300) * (out.n[i] - out.n[i - 1]);
        };
        const bool reach_start = !out.targets.empty() && reach[0] > 0, reach_end = !out.targets.empty() && reach[1] > 0;
        std::vector<double> fixed{0};
        if (reach_start) fixed.push_back(out.targets.front());
        for (double t : kinks) {
            const double nk = n_at_t(t);
            if (nk > fixed.back() && (!reach_end || nk < out.targets.back())) fixed.push_back(nk);
        }
        if (reach_end) fixed.push_back(out.targets.back());
        fixed.push_back(total);
        std::vector<double> targets;
        for (size_t p = 1; p < fixed.size(); ++p) {
            const bool reach_piece = (reach_start && p == 1) || (reach_end && p + 1 == fixed.size());
            const int count = reach_piece ? 1 : std::max(1, static_cast<int>(std::lround(fixed[p] - fixed[p - 1])));
            for (int q = 1; q < count; ++q) targets.push_back(fixed[p - 1] + (fixed[p] - fixed[p - 1]) * q / count);
            if (p + 1 < fixed.size()) targets.push_back(fixed[p]);
        }
        out.targets = std::move(targets);
        out.segments = static_cast<int>(out.targets.size()) + 1;
    }
    if (ei.closed && out.segments < 3) {  // a closed edge needs a real polygon
        out.segments = 3;
        out.targets.clear();
        out.forced = true;
    }
    return out;
}

}  // namespace

std::vector<EdgeMesh> discretize_edges(const KernelView& k, const SizeField& sizes, Gradation& gradation,
                                       NodeTable& nodes, const ModelCorners& model_corners, int threads) {
    const std::vector<FaceCorner>& corners = model_corners.all;
    const int nv = k.count(CAPMESH_VERTEX), ne = k.count(CAPMESH_EDGE);
    // A vertex or edge the kernel fails on fails only the faces it bounds
    // (EdgeMesh::error): its reason is kept, the other edges are meshed.
    std::vector<std::string> vertex_error(static_cast<size_t>(nv));
    for (int v = 0; v < nv; ++v) {
        std::array<double, 3> p{};
        try {
            p = k.vertex_point(v);
        } catch (const KernelFailure& f) {
            vertex_error[static_cast<size_t>(v)] = f.what();
        }
        nodes.add(p, CAPMESH_VERTEX, v, 0);
    }
    std::vector<EdgeMesh> meshes(static_cast<size_t>(ne));
    std::vector<EdgeSamples> samples(static_cast<size_t>(ne));
    std::vector<capmesh_edge_info> infos(static_cast<size_t>(ne));
    const auto wedges = sharp_wedge_ends(k, corners, ne);
    const auto cusps = cusp_ends(model_corners.cusps, ne);
    const auto closing = closing_ends(k, corners, ne, sizes.h());
    for (int e = 0; e < ne; ++e) infos[static_cast<size_t>(e)] = k.edge(e);
    // Sampling is most of the time here, and each edge's samples depend only
    // on the edge and the gradation sources added before (read-only now).
    std::atomic<int> next{0};
    std::vector<std::string> failure(static_cast<size_t>(ne));
    auto sample = [&] {
        for (int e = next++; e < ne; e = next++) {
            if (infos[static_cast<size_t>(e)].degenerate) continue;
            try {
                samples[static_cast<size_t>(e)] =
                    sample_edge(k, sizes, gradation, e, infos[static_cast<size_t>(e)], wedges[static_cast<size_t>(e)],
                                cusps[static_cast<size_t>(e)], closing[static_cast<size_t>(e)]);
            } catch (const KernelFailure& f) {
                failure[static_cast<size_t>(e)] = f.what();
            }
        }
    };
    const int workers = k.kernel().thread_safety == CAPMESH_THREAD_CONCURRENT_QUERIES ? std::min(threads, ne) : 1;
    if (workers > 1) {
        std::vector<std::thread> pool;
        for (int w = 0; w < workers; ++w) pool.emplace_back(sample);
        for (auto& t : pool) t.join();
    } else {
        sample();
    }
    for (int e = 0; e < ne; ++e)
        for (int v : {infos[static_cast<size_t>(e)].start_vertex, infos[static_cast<size_t>(e)].end_vertex})
            if (v >= 0 && v < nv && failure[static_cast<size_t>(e)].empty() && !vertex_error[static_cast<size_t>(v)].empty())
                failure[static_cast<size_t>(e)] = vertex_error[static_cast<size_t>(v)];
    // Every loop needs at least 3 boundary nodes: give more segments to the
    // longest edge of a loop that would have fewer.
    for (int l = 0; l < k.count(CAPMESH_LOOP); ++l) {
        int count = 0, longest = -1;
        for (int co : k.adjacent(CAPMESH_LOOP, l, CAPMESH_COEDGE)) {
            const int e = k.coedge(co).edge;
            if (infos[static_cast<size_t>(e)].degenerate || !failure[static_cast<size_t>(e)].empty()) continue;
            count += samples[static_cast<size_t>(e)].segments;
            if (longest < 0 || samples[static_cast<size_t>(e)].n.back() > samples[static_cast<size_t>(longest)].n.back()) longest = e;
        }
        if (longest >= 0 && count < 3) {
            samples[static_cast<size_t>(longest)].segments += 3 - count;
            samples[static_cast<size_t>(longest)].targets.clear();
            samples[static_cast<size_t>(longest)].forced = true;
        }
    }
    for (int e = 0; e < ne; ++e) {
        capmesh_edge_info& ei = infos[static_cast<size_t>(e)];
        EdgeMesh& m = meshes[static_cast<size_t>(e)];
        m.degenerate = ei.degenerate != 0;
        m.error = failure[static_cast<size_t>(e)];
        if (!m.error.empty()) continue;
        const size_t nodes_before = nodes.p.size();
        try {
        const double t0 = ei.t_range[0], t1 = ei.t_range[1];
        // An edge without vertices (some closed curves in STEP/IGES) gets a node of its own.
        if (ei.start_vertex < 0) {
            const capmesh_curve_eval c = k.edge_point(e, t0);
            ei.start_vertex = ei.end_vertex = nodes.add({c.p[0], c.p[1], c.p[2]}, CAPMESH_EDGE, e, t0);
        }
        if (m.degenerate) {
            m.t = {t0, t1};
            m.nodes = {ei.start_vertex, ei.start_vertex};
            m.size = {sizes.h(), sizes.h()};
            m.target = m.size;
            continue;
        }
        const EdgeSamples& es = samples[static_cast<size_t>(e)];
        m.forced = es.forced;
        for (const WedgeEnd& w : wedges[static_cast<size_t>(e)]) m.wedge_apex[w.at_start ? 0 : 1] = true;
        m.cusp_reach = es.cusp_reach;
        const double total = es.n.back();
        m.t.push_back(t0);
        m.nodes.push_back(ei.start_vertex);
        m.size.push_back(es.h.front());
        size_t j = 1;
        for (int q = 1; q < es.segments; ++q) {
            const double target = es.targets.empty() ? total * q / es.segments : es.targets[static_cast<size_t>(q - 1)];
            while (j < es.n.size() - 1 && es.n[j] < target) ++j;
            const double f = (target - es.n[j - 1]) / std::max(es.n[j] - es.n[j - 1], 1e-300);
            const double t = es.t[j - 1] + f * (es.t[j] - es.t[j - 1]);
            const capmesh_curve_eval c = k.edge_point(e, t);
            m.t.push_back(t);
            m.nodes.push_back(nodes.add({c.p[0], c.p[1], c.p[2]}, CAPMESH_EDGE, e, t));
            m.size.push_back(es.h[j - 1] + f * (es.h[j] - es.h[j - 1]));
        }
        m.t.push_back(t1);
        m.nodes.push_back(ei.end_vertex);
        m.size.push_back(es.h.back());
        m.target = m.size;
        // A node's size is at most its segments' lengths: a short edge is a
        // small feature, and gradation grows the faces' sizes away from it.
        auto length = [&](size_t i, size_t i2) {
            const auto& a = nodes.p[static_cast<size_t>(m.nodes[i])];
            const auto& b = nodes.p[static_cast<size_t>(m.nodes[i2])];
            return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
        };
        for (size_t i = 0; i < m.nodes.size(); ++i) {
            if (i > 0) m.size[i] = std::min(m.size[i], length(i - 1, i));
            if (i + 1 < m.nodes.size()) m.size[i] = std::min(m.size[i], length(i, i + 1));
            gradation.add(nodes.p[static_cast<size_t>(m.nodes[i])].data(), std::max(m.size[i], sizes.h_min()));
        }
        } catch (const KernelFailure& f) {
            m = EdgeMesh{};
            m.error = f.what();
            nodes.truncate(nodes_before);
        }
    }
    return meshes;
}

}  // namespace capmesh::mesher
