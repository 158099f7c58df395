#include "geom/corner_angles.h"

#include "geom/quality.h"

#include <algorithm>
#include <cmath>

namespace capmesh::geom {

namespace {

// The coedge's direction along its loop at one end, mapped to 3D, and the
// uv-oriented normal there (du x dv, so that "left in uv" is "left in 3D").
bool end_direction(const KernelView& k, int coedge, bool at_start, P3& direction, P3& normal) {
    const capmesh_kernel& K = k.kernel();
    const auto ci = k.coedge(coedge);
    const auto ei = k.edge(ci.edge);
    const bool low = (ci.sense > 0) == at_start;
    const double t = low ? ei.t_range[0] : ei.t_range[1];
    capmesh_pcurve_eval pc{};
    if (!CAPMESH_SUCCEEDED(K.eval_pcurve(k.model(), coedge, t, 1, &pc))) return false;
    capmesh_surface_eval s{};
    if (!CAPMESH_SUCCEEDED(K.eval_face(k.model(), ci.face, pc.uv, 1, &s))) return false;
    const double du = ci.sense * pc.d1[0], dv = ci.sense * pc.d1[1];
    direction = {s.du[0] * du + s.dv[0] * dv, s.du[1] * du + s.dv[1] * dv, s.du[2] * du + s.dv[2] * dv};
    normal = cross(P3{s.du[0], s.du[1], s.du[2]}, P3{s.dv[0], s.dv[1], s.dv[2]});
    const double scale = norm(P3{s.du[0], s.du[1], s.du[2]}) * norm(P3{s.dv[0], s.dv[1], s.dv[2]});
    return norm(direction) > 0 && norm(normal) > 1e-9 * scale;
}

// The direction of the coedge's edge curve at the coedge's start or end,
// along the loop, from a short secant: used where the surface gives no
// tangent plane, and there the curve's own derivative may vanish as well (a
// curve with collapsed control points at a wing's leading edge).
bool curve_direction(const KernelView& k, int coedge, bool at_start, P3& direction) {
    const auto ci = k.coedge(coedge);
    const auto ei = k.edge(ci.edge);
    const bool low = (ci.sense > 0) == at_start;
    const double t_end = low ? ei.t_range[0] : ei.t_range[1], span = ei.t_range[1] - ei.t_range[0];
    capmesh_curve_eval end{}, inner{};
    if (!CAPMESH_SUCCEEDED(k.kernel().eval_edge(k.model(), ci.edge, t_end, 0, &end))) return false;
    for (double step = 1e-6; step <= 1e-2; step *= 10) {
        const double t = low ? t_end + step * span : t_end - step * span;
        if (!CAPMESH_SUCCEEDED(k.kernel().eval_edge(k.model(), ci.edge, t, 0, &inner))) return false;
        const P3 secant = sub(P3{inner.p[0], inner.p[1], inner.p[2]}, P3{end.p[0], end.p[1], end.p[2]});
        if (norm(secant) == 0) continue;
        // Along the loop: leaving the start, arriving at the end.
        direction = at_start ? secant : P3{-secant[0], -secant[1], -secant[2]};
        return true;
    }
    return false;
}

// At a cusp the tangents are opposite and the sign of the turn between
// them is noise: the turn is read from the two pcurves instead, a little way
// from the corner in uv, where the face is on the loop's left. +1: a left
// turn (the corner is a spike of the face, near 0 degrees), -1: a right
// turn (a slit into it, near 360), 0: no answer.
int uv_turn_side(const KernelView& k, int coedge_in, int coedge_out) {
    const capmesh_kernel& K = k.kernel();
    auto uv_at = [&](int coedge, bool at_start, double fraction, double out[2]) {
        const auto ci = k.coedge(coedge);
        const auto ei = k.edge(ci.edge);
        const bool low = (ci.sense > 0) == at_start;
        const double span = ei.t_range[1] - ei.t_range[0];
        const double t = low ? ei.t_range[0] + fraction * span : ei.t_range[1] - fraction * span;
        capmesh_pcurve_eval pc{};
        if (!CAPMESH_SUCCEEDED(K.eval_pcurve(k.model(), coedge, t, 0, &pc))) return false;
        out[0] = pc.uv[0];
        out[1] = pc.uv[1];
        return true;
    };
    // Each curve's secant from its own end at the corner: two pcurves may
    // end a tolerance apart in uv, more than the turn a little way out.
    double end_in[2], start_out[2], before[2], after[2];
    if (!uv_at(coedge_in, false, 0, end_in) || !uv_at(coedge_out, true, 0, start_out)) return 0;
    for (double fraction : {1e-3, 1e-2, 1e-1}) {
        if (!uv_at(coedge_in, false, fraction, before) || !uv_at(coedge_out, true, fraction, after)) return 0;
        const double ax = end_in[0] - before[0], ay = end_in[1] - before[1];
        const double bx = after[0] - start_out[0], by = after[1] - start_out[1];
        const double turn = ax * by - ay * bx, scale = std::hypot(ax, ay) * std::hypot(bx, by);
        if (scale > 0 && std::abs(turn) > 1e-9 * scale) return turn > 0 ? 1 : -1;
    }
    return 0;
}

// A face corner with a tangent plane: its index in the list, the direction
// arriving (along the loop), the one leaving, the uv-oriented normal, and
// whether the arriving and leaving coedges are seams (capmesh_coedge_info).
struct CornerRays {
    size_t index;
    P3 in, out, normal;
    bool in_seam, out_seam;
};

// Where two loops of a face touch at a vertex (a hole meeting the outer
// loop), or one loop passes a vertex twice, each corner measured within its
// loop spans the other's edges: the face there is the wedges between
// consecutive edges. Each corner's face side runs counter-clockwise (about
// the normal) from its leaving edge to the first arriving edge of any of
// them; the corner becomes that wedge, between those two edges. A seam (an
// edge the face uses twice) bounds the face in uv only: no wedge ends there.
void split_shared_corners(std::vector<FaceCorner>& corners, const std::vector<CornerRays>& rays) {
    const double pi = std::acos(-1.0);
    std::vector<FaceCorner> measured;  // as within their loops
    for (const CornerRays& r : rays) measured.push_back(corners[r.index]);
    for (size_t a = 0; a < rays.size(); ++a) {
        FaceCorner& c = corners[rays[a].index];
        const P3 n = rays[a].normal;
        const double nn = norm(n);
        // The counter-clockwise angle from d to e about n, in [0, 2 pi).
        auto ccw = [&](const P3& d, const P3& e) {
            double t = std::atan2(dot(n, cross(d, e)) / nn, dot(d, e));
            return t < 0 ? t + 2 * pi : t;
        };
        if (rays[a].out_seam) continue;
        double best = c.angle_deg * pi / 180;
        int best_edge = c.edge_in;
        for (size_t b = 0; b < rays.size(); ++b) {
            const FaceCorner& o = measured[b];
            if (b == a || o.vertex != c.vertex || rays[b].in_seam) continue;
            const P3 back{-rays[b].in[0], -rays[b].in[1], -rays[b].in[2]};
            const double t = ccw(rays[a].out, back);
            if (t < best) best = t, best_edge = o.edge_in;
        }
        c.angle_deg = best * 180 / pi;
        c.edge_in = best_edge;
    }
}

}  // namespace

std::vector<FaceCorner> face_corners(const KernelView& k) {
    std::vector<FaceCorner> out;
    const double pi = std::acos(-1.0);
    for (int f = 0; f < k.count(CAPMESH_FACE); ++f) {
        std::vector<CornerRays> rays;  // the face's corners with a tangent plane
        for (int l : k.adjacent(CAPMESH_FACE, f, CAPMESH_LOOP)) {
            const auto coedges = k.adjacent(CAPMESH_LOOP, l, CAPMESH_COEDGE);
            const size_t n = coedges.size();
            if (n < 2) continue;
            auto degenerate = [&](size_t i) { return k.edge(k.coedge(coedges[i % n]).edge).degenerate; };
            for (size_t i = 0; i < n; ++i) {
                if (degenerate(i)) continue;
                // The next coedge with a curve; the ones skipped collapse to
                // a point of the face (a wing tip, a pole).
                size_t j = i + 1;
                while (j < i + n && degenerate(j)) ++j;
                if (j == i + n) continue;
                const int in = coedges[i], next = coedges[j % n];
                const auto ci = k.coedge(next);
                const auto ei = k.edge(ci.edge);
                FaceCorner c;
                c.face = f;
                c.vertex = ci.sense > 0 ? ei.start_vertex : ei.end_vertex;
                c.edge_in = k.coedge(in).edge;
                c.edge_out = ci.edge;
                c.across_collapsed_side = j > i + 1;
                // A seam running into a pole or an apex and back out is no corner.
                if (c.edge_in == c.edge_out) continue;
                P3 d_in, d_out, n_in, n_out;
                if (!c.across_collapsed_side && end_direction(k, in, false, d_in, n_in) &&
                    end_direction(k, next, true, d_out, n_out)) {
                    const P3 nrm = n_out;
                    double turn = std::atan2(dot(nrm, cross(d_in, d_out)) / norm(nrm), dot(d_in, d_out));
                    constexpr double kCuspWithin = 1.0 * 3.14159265358979323846 / 180;  // of a full reversal
                    if (pi - std::abs(turn) < kCuspWithin)
                        if (const int side = uv_turn_side(k, in, next)) turn = side * std::abs(turn);
                    c.angle_deg = (pi - turn) * 180 / pi;
                    rays.push_back({out.size(), d_in, d_out, nrm, k.coedge(in).seam_partner >= 0, ci.seam_partner >= 0});
                } else if (curve_direction(k, in, false, d_in) && curve_direction(k, next, true, d_out)) {
                    // No tangent plane at the corner: the angle between the
                    // two curves, taken as convex.
                    const double cosine = -dot(d_in, d_out) / (norm(d_in) * norm(d_out));
                    c.angle_deg = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / pi;
                } else {
                    continue;
                }
                out.push_back(c);
            }
        }
        split_shared_corners(out, rays);
    }
    return out;
}

int faces_at_corner(const std::vector<FaceCorner>& all, const FaceCorner& c) {
    return static_cast<int>(std::count_if(all.begin(), all.end(), [&](const FaceCorner& o) {
        return o.vertex == c.vertex && std::minmax(o.edge_in, o.edge_out) == std::minmax(c.edge_in, c.edge_out);
    }));
}

}  // namespace capmesh::geom
