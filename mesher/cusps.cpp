#include "cusps.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace capmesh::mesher {

namespace {

// The next triangle out of the tip has at least this angle.
constexpr double kCuspNextDeg = 15;
constexpr int kCuspSamples = 48;

// The gap out of cusp corner c along edge e, to `other`; nullopt where e
// does not end at c's vertex unambiguously.
std::optional<CuspEnd> cusp_end(const KernelView& k, const FaceCorner& c, int e, int other, double h) {
    const auto ei = k.edge(e);
    if (ei.closed || ei.start_vertex == ei.end_vertex) return std::nullopt;  // which end is ambiguous
    const bool at_start = ei.start_vertex == c.vertex;
    if (!at_start && ei.end_vertex != c.vertex) return std::nullopt;
    // The gap, sampled out to the reach at the global size (the finest
    // sizes are no larger) or the edge's far end: an edge shorter than the
    // reach must reach as far as its partner does, or the corner's triangle
    // joins two first nodes at different distances, a second sliver.
    CuspEnd end;
    end.at_start = at_start;
    const double t0 = ei.t_range[0], t1 = ei.t_range[1];
    // Past the partner's far end the distance to it is no longer the gap
    // across the face (the face goes on along another curve): the samples
    // stop where the nearest point of the partner is that end.
    const auto oi = k.edge(other);
    const double far_end = oi.start_vertex == c.vertex ? oi.t_range[1] : oi.t_range[0];
    const double partner_tolerance = 1e-9 * std::abs(oi.t_range[1] - oi.t_range[0]);
    std::array<double, 3> previous{};
    double arc = 0, seed = 0;
    bool seeded = false;
    for (int i = 0; i <= 2 * kCuspSamples; ++i) {
        const double f = 0.5 * i / kCuspSamples;
        capmesh_curve_eval cv{};
        if (!CAPMESH_SUCCEEDED(k.kernel().eval_edge(k.model(), e, at_start ? t0 + f * (t1 - t0) : t1 - f * (t1 - t0), 0, &cv))) break;
        if (i > 0) arc += std::sqrt(std::pow(cv.p[0] - previous[0], 2) + std::pow(cv.p[1] - previous[1], 2) + std::pow(cv.p[2] - previous[2], 2));
        previous = {cv.p[0], cv.p[1], cv.p[2]};
        double t = 0, closest[3], distance = 0;
        if (!CAPMESH_SUCCEEDED(k.kernel().project_edge(k.model(), other, cv.p, seeded ? &seed : nullptr, &t, closest, &distance))) break;
        if (i > 0 && std::abs(t - far_end) <= partner_tolerance) break;
        seed = t;
        seeded = true;
        end.s.push_back(arc);
        end.gap.push_back(distance);
        if (arc > kCuspReach * h) break;
    }
    if (end.s.size() < 2) return std::nullopt;
    return end;
}

}  // namespace

bool is_cusp(const FaceCorner& c, int edge_count) {
    return c.angle_deg < kCuspDeg && c.edge_in >= 0 && c.edge_out >= 0 && c.edge_in < edge_count &&
           c.edge_out < edge_count && c.edge_in != c.edge_out;
}

std::vector<Cusp> measure_cusps(const KernelView& k, const std::vector<FaceCorner>& corners, double h) {
    std::vector<Cusp> out;
    const int ne = k.count(CAPMESH_EDGE);
    for (const FaceCorner& c : corners) {
        if (!is_cusp(c, ne)) continue;
        Cusp cusp{c, {}, {}};
        try {
            cusp.along_in = cusp_end(k, c, c.edge_in, c.edge_out, h);
            cusp.along_out = cusp_end(k, c, c.edge_out, c.edge_in, h);
        } catch (const KernelFailure&) {
            cusp = Cusp{c, {}, {}, true};
        }
        out.push_back(std::move(cusp));
    }
    return out;
}

ModelCorners measure_corners(const KernelView& k, double h) {
    ModelCorners out;
    out.all = face_corners(k);
    out.cusps = measure_cusps(k, out.all, h);
    return out;
}

double cusp_reach(const CuspEnd& c, double r0) {
    const double wanted = std::tan(kCuspNextDeg * std::acos(-1.0) / 180);
    for (size_t i = 0; i < c.s.size(); ++i)
        if (c.gap[i] >= wanted * r0) return c.s[i];
    return 0;
}

bool cusp_reachable(const Cusp& c, double r0) {
    for (const auto& end : {c.along_in, c.along_out}) {
        if (!end) return false;
        const double reach = cusp_reach(*end, r0);
        if (!(reach > 0) || reach > kCuspReach * r0) return false;
    }
    return true;
}

}  // namespace capmesh::mesher
