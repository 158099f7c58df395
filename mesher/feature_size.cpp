#include "feature_size.h"

#include "edge_discretization.h"
#include "geom/corner_angles.h"
#include "geom/quality.h"
#include "geom/segment_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <optional>
#include <unordered_map>

namespace capmesh::mesher {

namespace {

using Point = std::array<double, 3>;

double distance(const Point& a, const Point& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// An edge sampled at steps of at most a quarter of the size (finer out of
// cusps: strip_gaps).
struct EdgeSamples {
    std::vector<double> t;
    std::vector<Point> p;
    std::vector<double> s;  // arc length from the start
    int v0 = -1, v1 = -1;
    bool closed = false;
    // The arc length from sample i to arc length t (the shorter way round on
    // a closed edge).
    double arc_to(size_t i, double at) const {
        const double d = std::abs(s[i] - at);
        return closed ? std::min(d, s.back() - d) : d;
    }
};

EdgeSamples sample(const KernelView& k, int e, const capmesh_edge_info& ei, double step) {
    auto at = [&](double t) {
        const capmesh_curve_eval c = k.edge_point(e, t);
        return Point{c.p[0], c.p[1], c.p[2]};
    };
    const double t0 = ei.t_range[0], t1 = ei.t_range[1];
    // A coarse pass for the length, then the real samples.
    double length = 0;
    Point previous = at(t0);
    for (int i = 1; i <= 64; ++i) {
        const Point p = at(t0 + (t1 - t0) * i / 64.0);
        length += distance(previous, p);
        previous = p;
    }
    const int n = std::clamp(static_cast<int>(std::ceil(length / step)), 8, 1024);
    EdgeSamples out;
    out.v0 = ei.start_vertex;
    out.v1 = ei.end_vertex;
    out.closed = ei.closed != 0;
    for (int i = 0; i <= n; ++i) {
        out.t.push_back(t0 + (t1 - t0) * i / n);
        out.p.push_back(at(t0 + (t1 - t0) * i / n));
        out.s.push_back(i == 0 ? 0.0 : out.s.back() + distance(out.p[out.p.size() - 2], out.p.back()));
    }
    return out;
}

const double kStripSide = 2 / std::sqrt(3.0);
// A strip narrower than this many minimum sizes is not resolved (the
// verdict forces triangles in one under half the minimum size; the margin
// covers the gap measured here on chords between samples, there at the
// triangles).
const double kUnresolvedStrip = 0.4;

// The nearest vertex `a` shares with `b` from sample i of `a`, and the arc
// length to it; vertex -1 when they share none.
struct SharedVertex {
    int vertex = -1;
    double arc = 1e300;
};
bool ends_at(const EdgeSamples& b, int v) { return v >= 0 && (v == b.v0 || v == b.v1); }
SharedVertex nearest_shared_vertex(const EdgeSamples& a, size_t i, const EdgeSamples& b) {
    SharedVertex out;
    if (ends_at(b, a.v0)) out = {a.v0, a.s[i]};
    if (ends_at(b, a.v1) && a.s.back() - a.s[i] < out.arc) out = {a.v1, a.s.back() - a.s[i]};
    return out;
}

// Two curves sharing a vertex are close near it by construction: a corner,
// and grading into it gains nothing (its angle bounds the elements there; the
// wedges of edge_discretization grade a sharp one). Two open curves sharing
// both ends bound a lens, such as a wing's root or tip section: away from its
// ends (the arc to the nearer end over kLensEndArc times their distance) and
// where it is not thinner than kLensMinWidth of the size, the gap between
// them is a strip like any other. A cusp (a corner under kCuspDeg: the
// curves leave it tangent) has no angle to bound anything, and no wedge to
// grade; where its first segment cannot reach past the thin part
// (cusp_reachable), its gap is, away from it by the same arc, a strip
// however thin.
const double kLensEndArc = 5, kLensMinWidth = 0.1;

bool in_corner(const EdgeSamples& a, size_t i, const EdgeSamples& b, double d, double h, int cusp_vertex) {
    const SharedVertex nearest = nearest_shared_vertex(a, i, b);
    if (nearest.vertex < 0) return false;
    if (nearest.arc <= kLensEndArc * d) return true;
    if (nearest.vertex == cusp_vertex) return false;
    const bool lens = a.v0 != a.v1 && ends_at(b, a.v0) && ends_at(b, a.v1);
    return !lens || d < kLensMinWidth * h;
}

// A sharp corner holds one triangle at its vertex, whose other corners are
// the first nodes of its two edges. Where the edges bend towards each other
// (the skins of an airfoil at its trailing edge), the chords to those nodes
// meet at less than the tangents do, by about (k1 + k2) d / 2 at a distance
// d: under kSmallAngleDeg, and sharper than the corner that would excuse it.
// The corner is then a size source: the largest d, halving from the size,
// whose chords meet within kCornerChordSlackDeg of the corner, or at
// kSmallAngleDeg and that slack, whichever is less. Corners from
// kClosingCornerDeg on are the closing ends of edge_discretization.
constexpr double kCornerChordSlackDeg = 0.5 * kForcedCornerSlackDeg;
constexpr int kMostHalvings = 12;

struct CornerSource {
    Point at;
    double size;
};

std::optional<CornerSource> sharp_corner_source(const KernelView& k, const FaceCorner& c, double h) {
    struct Side {
        double t_vertex, t_far;
        Point vertex;
        double reach;  // the far end's distance from the vertex
    };
    auto point = [&](int e, double t) {
        const capmesh_curve_eval p = k.edge_point(e, t);
        return Point{p.p[0], p.p[1], p.p[2]};
    };
    auto side = [&](int e) -> std::optional<Side> {
        const auto ei = k.edge(e);
        if (ei.closed || ei.start_vertex == ei.end_vertex || ei.degenerate) return std::nullopt;  // which end is ambiguous
        const bool at_start = ei.start_vertex == c.vertex;
        if (!at_start && ei.end_vertex != c.vertex) return std::nullopt;
        Side s{at_start ? ei.t_range[0] : ei.t_range[1], at_start ? ei.t_range[1] : ei.t_range[0], {}, 0};
        s.vertex = point(e, s.t_vertex);
        s.reach = distance(point(e, s.t_far), s.vertex);
        return s;
    };
    // The point of edge e at distance d from the vertex, d at most the reach.
    auto at_distance = [&](int e, const Side& s, double d) {
        double near = s.t_vertex, far = s.t_far;
        for (int i = 0; i < 40; ++i) {
            const double t = 0.5 * (near + far);
            (distance(point(e, t), s.vertex) < d ? near : far) = t;
        }
        return point(e, 0.5 * (near + far));
    };
    if (c.edge_in < 0 || c.edge_out < 0 || c.edge_in == c.edge_out) return std::nullopt;
    const auto a = side(c.edge_in), b = side(c.edge_out);
    if (!a || !b) return std::nullopt;
    // The first nodes are no further than the size or the nearer far end,
    // and may be anywhere nearer (other sources set them): the chords are
    // compared at one distance on both edges, at every halving, and the
    // source is the distance inside the nearest one where they fail (the
    // edges may bend towards each other near the vertex and away further
    // out).
    const double start = std::min({h, a->reach, b->reach});
    const double wanted = std::min(c.angle_deg - kCornerChordSlackDeg, kSmallAngleDeg + kCornerChordSlackDeg);
    bool failed = false, last_failed = false;
    double d = start;
    for (int i = 0; i <= kMostHalvings; ++i, d *= 0.5) {
        const Point pa = at_distance(c.edge_in, *a, d), pb = at_distance(c.edge_out, *b, d);
        last_failed = angle_at(a->vertex, pa, pb) < wanted;
        failed = failed || last_failed;
        if (failed && !last_failed) break;  // the first distance inside the nearest failure
    }
    if (failed && !last_failed) return CornerSource{a->vertex, d};
    return std::nullopt;  // none fail, or they still fail 2^-12 of the way in
}

// A face's curves (each usable edge once), their samples and their gaps.
struct FaceStrips {
    std::vector<int> edges;
    std::vector<EdgeSamples> curves;
    std::vector<std::vector<double>> gaps;
};

// The gap from every sample of a face's curves to the nearest other curve
// of the face (h where none is nearer). The nearest point is on a segment
// between samples, not a sample: samples are h/4 apart, and a curve passing
// a vertex at h/100 would otherwise count as up to h/8 away. Each sample of
// a strip is a size source, and between two of them the gradation lets the
// size grow by its slope per unit length: where that makes the size midway
// more than kStripMidwayGrowth times the strip's (a strip 0.005 h wide and
// 100 h long got segments of 0.04 h where it asks for 0.01 h), and out of a cusp
// where the strip's size changes by more than kStripSizeJump between two
// samples further apart than kStripStepPerSize of the smaller size, or the
// strip becomes resolved between them (the gap grows from 0 within a step),
// the interval is halved and the gaps found again, at most kMostStripRounds
// times.
constexpr double kStripStepPerSize = 0.5, kStripSizeJump = 1.5;
// Midway between two samples of a strip, the size at most this many times
// the strip's: a triangle across the strip then has angles of 30 degrees.
constexpr double kStripMidwayGrowth = 3;
constexpr int kMostStripRounds = 12;
constexpr size_t kMostStripSamples = 1 << 16;
// `face` holds the face's curves, their samples as an earlier call left
// them, and the gaps it found; `stale` marks the curves whose gaps are to be
// found (all of them the first time).
void strip_gaps(const KernelView& k, FaceStrips& face, const std::vector<char>& stale,
                const std::map<std::pair<int, int>, int>& cusps, double h, double floor, double slope) {
    const std::vector<int>& edge_of = face.edges;
    std::vector<EdgeSamples>& curves = face.curves;
    std::vector<std::vector<double>>& gaps = face.gaps;
    gaps.resize(curves.size());
    auto size_for = [&](double g) { return g < h ? std::max(g * kStripSide, floor) : h; };
    auto resolved = [&](double g) { return g >= kUnresolvedStrip * floor; };
    size_t extra = 0;
    // After the first round only the gaps a split can change are found
    // again: every sample of a curve that was split (its arc lengths moved),
    // and the samples of the others within h of a chord that was split or
    // made (no farther chord counts).
    std::vector<char> split_curve = stale;
    std::vector<std::array<Point, 2>> moved_chords;
    std::vector<char> at_cusp(curves.size(), 0);  // the curve is one of a cusp's two
    for (size_t c = 0; c < curves.size(); ++c)
        for (const auto& cusp : cusps) at_cusp[c] |= cusp.first.first == edge_of[c] || cusp.first.second == edge_of[c];
    for (int round = 0;; ++round) {
        SegmentGrid grid(h), moved(h);
        std::vector<std::pair<size_t, size_t>> segment_of;  // grid id -> (curve, first sample of the segment)
        for (size_t c = 0; c < curves.size(); ++c)
            for (size_t i = 0; i + 1 < curves[c].p.size(); ++i) {
                grid.add(curves[c].p[i], curves[c].p[i + 1], static_cast<uint32_t>(segment_of.size()));
                segment_of.push_back({c, i});
            }
        for (const auto& [a, b] : moved_chords) moved.add(a, b, 0);
        for (size_t c = 0; c < curves.size(); ++c) {
            const EdgeSamples& s = curves[c];
            if (split_curve[c]) gaps[c].assign(s.p.size(), h);
            for (size_t i = 0; i < s.p.size(); ++i) {
                if (!split_curve[c]) {
                    bool near_moved = false;
                    moved.within(s.p[i], h, [&](uint32_t, double, double) { near_moved = true; });
                    if (!near_moved) continue;
                }
                double& nearest = gaps[c][i];
                nearest = h;
                grid.within(s.p[i], h, [&](uint32_t g, double d, double along) {
                    if (d >= nearest) return;
                    const auto [c2, j] = segment_of[grid.segments()[g].id];
                    const auto& s2 = curves[c2];
                    const double arc2 = s2.s[j] + along * (s2.s[j + 1] - s2.s[j]);
                    // Curves meeting at a vertex count away from it
                    // (in_corner). The same curve counts where it folds back
                    // (the arc between is much longer than the chord: a small
                    // hole).
                    if (c2 == c) {
                        if (s.arc_to(i, arc2) <= 1.5 * d + 1e-9 * s.s.back()) return;
                    } else {
                        const auto cusp = cusps.find(std::minmax(edge_of[c], edge_of[c2]));
                        if (in_corner(s, i, s2, d, h, cusp == cusps.end() ? -1 : cusp->second)) return;
                    }
                    nearest = d;
                });
            }
        }
        std::fill(split_curve.begin(), split_curve.end(), 0);
        moved_chords.clear();
        if (round == kMostStripRounds) break;
        bool split = false;
        for (size_t c = 0; c < curves.size() && extra < kMostStripSamples; ++c) {
            EdgeSamples& s = curves[c];
            EdgeSamples out;
            out.v0 = s.v0, out.v1 = s.v1, out.closed = s.closed;
            for (size_t i = 0; i < s.p.size(); ++i) {
                if (i > 0) {
                    const double a = size_for(gaps[c][i - 1]), b = size_for(gaps[c][i]);
                    const double lo = std::min(a, b), hi = std::max(a, b);
                    const double length = distance(s.p[i - 1], s.p[i]);
                    const bool jumps = hi > kStripSizeJump * lo || resolved(gaps[c][i - 1]) != resolved(gaps[c][i]);
                    auto strip = [&](double g) { return g < h && resolved(g); };
                    const bool sparse = slope > 0 && strip(gaps[c][i - 1]) && strip(gaps[c][i]) &&
                                        0.5 * length * slope > (kStripMidwayGrowth - 1) * lo;
                    if (((at_cusp[c] && jumps && length > kStripStepPerSize * lo) || sparse) && extra < kMostStripSamples) {
                        const double t = 0.5 * (s.t[i - 1] + s.t[i]);
                        std::optional<Point> middle;
                        try {
                            const capmesh_curve_eval m = k.edge_point(edge_of[c], t);
                            middle = Point{m.p[0], m.p[1], m.p[2]};
                        } catch (const KernelFailure&) {
                            // left unsplit: the edge's own sampling fails it, with the reason
                        }
                        if (middle) {
                            moved_chords.push_back({s.p[i - 1], s.p[i]});
                            moved_chords.push_back({s.p[i - 1], *middle});
                            moved_chords.push_back({*middle, s.p[i]});
                            split_curve[c] = 1;
                            out.t.push_back(t);
                            out.s.push_back(out.s.back() + distance(out.p.back(), *middle));
                            out.p.push_back(*middle);
                            ++extra;
                            split = true;
                        }
                    }
                }
                out.t.push_back(s.t[i]);
                out.s.push_back(out.s.empty() ? 0.0 : out.s.back() + distance(out.p.back(), s.p[i]));
                out.p.push_back(s.p[i]);
            }
            s = std::move(out);
        }
        if (!split) break;
    }
}

}  // namespace

FeatureSizeStats add_feature_sizes(const KernelView& k, const SizeField& sizes, Gradation& gradation,
                                   const ModelCorners& corners) {
    FeatureSizeStats stats;
    if (!gradation.enabled()) return stats;
    const double h = sizes.h_max(), floor = sizes.h_min();
    const double slope = std::max(sizes.options().gradation - 1, 0.0);
    const int ne = k.count(CAPMESH_EDGE);
    std::vector<EdgeSamples> edges(static_cast<size_t>(ne));
    std::vector<bool> usable(static_cast<size_t>(ne), false);
    auto add = [&](const Point& p, double d) {
        gradation.add(p.data(), std::max(d, floor));
        ++stats.sources;
        stats.smallest = stats.smallest > 0 ? std::min(stats.smallest, d) : d;
    };
    for (int e = 0; e < ne; ++e) {
        const capmesh_edge_info ei = k.edge(e);
        if (ei.degenerate) continue;
        try {
            edges[static_cast<size_t>(e)] = sample(k, e, ei, h / 4);
        } catch (const KernelFailure&) {
            continue;  // its sampling for meshing fails the edge, with the reason
        }
        usable[static_cast<size_t>(e)] = true;
        // A short edge is a feature of its own length at both ends.
        const EdgeSamples& s = edges[static_cast<size_t>(e)];
        if (s.s.back() < h) {
            add(s.p.front(), s.s.back());
            add(s.p.back(), s.s.back());
        }
        // A tightly curved edge is a feature too: its faces grade towards it
        // (the size at which a segment turns by kMaxTurnDeg).
        double kappa = 0;
        if (k.kernel().edge_curvature)
            for (size_t i = 0; i < s.p.size(); ++i)
                if (CAPMESH_SUCCEEDED(k.kernel().edge_curvature(k.model(), e, s.t[i], &kappa)))
                    if (const double turn = turn_limited_size(kappa); turn < h) add(s.p[i], std::max(turn, kTurnFloor * h));
    }
    // Sharp corners whose chords meet at less than the corner (see
    // sharp_corner_source). A corner two faces share between the same two
    // edges (a knife-edge tip, both skins) is judged by half its angle and
    // left alone.
    for (const FaceCorner& c : corners.all) {
        if (!(c.angle_deg >= kCuspDeg && c.angle_deg < kClosingCornerDeg)) continue;
        if (faces_at_corner(corners.all, c) > 1) continue;
        try {
            if (const auto source = sharp_corner_source(k, c, h)) add(source->at, source->size);
        } catch (const KernelFailure&) {
            continue;  // the edge's own sampling fails it, with the reason
        }
    }
    // Across a strip of width w, equilateral triangles have sides w / (sqrt(3)
    // / 2). A strip narrower than half the minimum size is not resolved: its
    // triangles are slivers at any size, and more of them at a smaller one
    // (two curves that touch along a length); the sources beside it, where
    // it is wider, grade the size down towards it.
    auto add_strip_sources = [&](const EdgeSamples& s, const std::vector<double>& g) {
        for (size_t i = 0; i < g.size(); ++i)
            if (g[i] < h && g[i] >= kUnresolvedStrip * floor) add(s.p[i], std::min(h, g[i] * kStripSide));
    };
    // The edges of face f that could be sampled, each once.
    auto usable_face_edges = [&](int f) {
        std::vector<int> out;
        for (int l : k.adjacent(CAPMESH_FACE, f, CAPMESH_LOOP))
            for (int co : k.adjacent(CAPMESH_LOOP, l, CAPMESH_COEDGE)) {
                const int e = k.coedge(co).edge;
                if (e >= 0 && e < ne && usable[static_cast<size_t>(e)] && std::find(out.begin(), out.end(), e) == out.end())
                    out.push_back(e);
            }
        return out;
    };
    // Per face: every sample's gap to another curve of the face (strip_gaps)
    // is a size source. The faces with cusps keep their samples and gaps for
    // the cusp pass below.
    std::set<int> cusp_faces;
    for (const Cusp& cusp : corners.cusps) cusp_faces.insert(cusp.corner.face);
    std::map<int, FaceStrips> kept;
    for (int f = 0; f < k.count(CAPMESH_FACE); ++f) {
        FaceStrips strips{usable_face_edges(f), {}, {}};
        for (int e : strips.edges) strips.curves.push_back(edges[static_cast<size_t>(e)]);
        strip_gaps(k, strips, std::vector<char>(strips.curves.size(), 1), {}, h, floor, slope);
        for (size_t c = 0; c < strips.curves.size(); ++c) add_strip_sources(strips.curves[c], strips.gaps[c]);
        if (cusp_faces.count(f)) kept[f] = std::move(strips);
    }
    // Cusps whose first segment cannot reach past the thin part at the size
    // their tip now has (cusp_reachable): their faces' gaps again, with the
    // cusp's curves as a strip away from its tip, as sources along them.
    std::map<int, std::map<std::pair<int, int>, int>> cusps_of_face;  // face -> (edge, edge) -> the vertex where they leave each other tangent
    for (const Cusp& cusp : corners.cusps) {
        const FaceCorner& c = cusp.corner;
        if (cusp.failed || !usable[static_cast<size_t>(c.edge_in)] || !usable[static_cast<size_t>(c.edge_out)]) continue;
        try {
            double r0 = h;
            for (int e : {c.edge_in, c.edge_out}) {
                const auto ei = k.edge(e);
                const double t = ei.start_vertex == c.vertex ? ei.t_range[0] : ei.t_range[1];
                const capmesh_curve_eval p = k.edge_point(e, t);
                r0 = std::min(r0, gradation.apply(p.p, edge_point_size(k, sizes, e, t)));
            }
            if (!cusp_reachable(cusp, r0)) cusps_of_face[c.face][std::minmax(c.edge_in, c.edge_out)] = c.vertex;
        } catch (const KernelFailure&) {
            continue;  // the edges' own sampling fails them, with the reason
        }
    }
    // Only the cusp curves' gaps change (in_corner), and the samples the
    // first pass added stay.
    for (const auto& [f, cusps] : cusps_of_face) {
        std::set<int> cusp_edges;
        for (const auto& [pair, vertex] : cusps) cusp_edges.insert({pair.first, pair.second});
        FaceStrips& strips = kept.at(f);
        std::vector<char> stale(strips.curves.size());
        for (size_t c = 0; c < stale.size(); ++c) stale[c] = cusp_edges.count(strips.edges[c]) ? 1 : 0;
        strip_gaps(k, strips, stale, cusps, h, floor, slope);
        for (size_t c = 0; c < strips.curves.size(); ++c)
            if (stale[c]) add_strip_sources(strips.curves[c], strips.gaps[c]);
    }
    return stats;
}

}  // namespace capmesh::mesher
