#include "singular_layers.h"

#include "surface_eval.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace capmesh::mesher {
namespace {

// The recursion runs until segments are this fraction of the size; the
// stripe then keeps the points nearest to an even spacing of about the size
// (bisection alone gives 2^n segments, too coarse a choice when the stripes
// grow linearly with their distance to the singular point).
constexpr double kDenseRatio = 0.25;
// The surface folds between P and Q when the path through the equidistant
// point is this much longer than the chord: split too, whatever the size.
constexpr double kFoldRatio = 1.15;
constexpr int kMaxDepth = 14;
// A fan triangle (apex, P, Q) of a stripe must not fold against the fine fan
// of the dense stripe between P and Q: its normal stays within this angle of
// every fine triangle's (a right angle, less a margin). A coarse triangle
// from the trailing edge of a thin section near a blade's tip to its leading
// edge fails this, and the front then rejects it against the surface normals.
constexpr double kFanAgreement = 0.05;
// The longest piece the fold-free choice considers, in sizes.
constexpr double kLongestPiece = 2.5;
constexpr int kRounds = 12;
constexpr int kBisections = 40;

struct Solver {
    const KernelView& k;
    const StripeRequest& r;

    P3 at(const double uv[2]) const {
        const capmesh_surface_eval s = eval_surface(k, r.face, uv, 0);
        return {s.p[0], s.p[1], s.p[2]};
    }
    bool inside(const double uv[2]) const {
        const double eu = 1e-12 * (r.box[1] - r.box[0] + 1), ev = 1e-12 * (r.box[3] - r.box[2] + 1);
        return uv[0] >= r.box[0] - eu && uv[0] <= r.box[1] + eu && uv[1] >= r.box[2] - ev && uv[1] <= r.box[3] + ev;
    }
    // The largest s >= 0 with x + s d inside the box (d a unit direction).
    double reach(const double x[2], const double d[2]) const {
        double s = 1e300;
        for (int c = 0; c < 2; ++c) {
            const double lo = r.box[2 * c], hi = r.box[2 * c + 1];
            if (d[c] > 0) s = std::min(s, (hi - x[c]) / d[c]);
            if (d[c] < 0) s = std::min(s, (lo - x[c]) / d[c]);
        }
        return std::max(0.0, s);
    }
    // A root of g on the segment x + s d, s in [s0, s1], by bisection; g must
    // change sign there. Returns false when it does not.
    template <class G>
    bool bisect(double x[2], const double d[2], double s0, double s1, G&& g) const {
        double y0[2] = {x[0] + s0 * d[0], x[1] + s0 * d[1]}, y1[2] = {x[0] + s1 * d[0], x[1] + s1 * d[1]};
        double g0 = g(y0), g1 = g(y1);
        if (g0 == 0) return x[0] = y0[0], x[1] = y0[1], true;
        if (g1 == 0) return x[0] = y1[0], x[1] = y1[1], true;
        if ((g0 < 0) == (g1 < 0)) return false;
        for (int i = 0; i < kBisections; ++i) {
            const double sm = 0.5 * (s0 + s1);
            const double ym[2] = {x[0] + sm * d[0], x[1] + sm * d[1]};
            const double gm = g(ym);
            if ((gm < 0) == (g0 < 0)) s0 = sm, g0 = gm;
            else s1 = sm, g1 = gm;
        }
        const double s = 0.5 * (s0 + s1);
        x[0] += s * d[0];
        x[1] += s * d[1];
        return true;
    }

    // A root of g along x + s d for s in (0, reach]: steps doubling from a
    // small one until g changes sign, then bisection, so the root found is
    // the nearest one (on a sphere the distance to the pole falls again past
    // the equator).
    template <class G>
    bool nearest_root(double x[2], const double d[2], G&& g) const {
        const double smax = reach(x, d);
        if (!(smax > 0)) return false;
        const double g0 = g(x);
        double s_prev = 0, s = std::min(smax, 1e-3 * std::max(r.box[1] - r.box[0], r.box[3] - r.box[2]));
        for (;;) {
            const double y[2] = {x[0] + s * d[0], x[1] + s * d[1]};
            if ((g(y) < 0) != (g0 < 0)) return bisect(x, d, s_prev, s, g);
            if (s >= smax) return false;
            s_prev = s;
            s = std::min(smax, 2 * s);
        }
    }

    // uv moved across the singular side to the layer's distance from the apex.
    std::optional<std::array<double, 2>> at_distance(const double uv[2]) const {
        double x[2] = {uv[0], uv[1]};
        auto to_apex = [&](const double y[2]) { return norm(sub(at(y), r.apex)) - r.distance; };
        const double g = to_apex(x);
        const double minus_across[2] = {-r.across[0], -r.across[1]};
        if (g != 0 && !nearest_root(x, g < 0 ? r.across : minus_across, to_apex)) return std::nullopt;
        return std::array<double, 2>{x[0], x[1]};
    }

    // The point at the layer's distance from the apex, equidistant from P and Q.
    std::optional<LayerPoint> between(const LayerPoint& p, const LayerPoint& q) const {
        double x[2] = {0.5 * (p.uv[0] + q.uv[0]), 0.5 * (p.uv[1] + q.uv[1])};
        auto to_apex = [&](const double y[2]) { return norm(sub(at(y), r.apex)) - r.distance; };
        auto equidistance = [&](const double y[2]) {
            const P3 s = at(y);
            return norm(sub(s, p.xyz)) - norm(sub(s, q.xyz));
        };
        const double minus_across[2] = {-r.across[0], -r.across[1]};
        const double chord = norm(sub(p.xyz, q.xyz));
        for (int round = 0; round < kRounds; ++round) {
            // Across: away from the singular side while too close to the apex.
            const double g = to_apex(x);
            if (g != 0 && !nearest_root(x, g < 0 ? r.across : minus_across, to_apex)) return std::nullopt;
            // Along: between P's and Q's positions on the singular side. Two
            // copies of one seam point (a cone's, a sphere's) are equidistant
            // from everything: the middle in uv is the point opposite them.
            if (!(chord > 1e-9 * r.distance)) break;
            const double t0 = (p.uv[0] - x[0]) * r.along[0] + (p.uv[1] - x[1]) * r.along[1];
            const double t1 = (q.uv[0] - x[0]) * r.along[0] + (q.uv[1] - x[1]) * r.along[1];
            if (!bisect(x, r.along, std::min(t0, t1), std::max(t0, t1), equidistance)) return std::nullopt;
            if (std::abs(to_apex(x)) <= 1e-4 * r.distance && std::abs(equidistance(x)) <= 1e-4 * chord) break;
        }
        if (!inside(x) || std::abs(to_apex(x)) > 1e-2 * r.distance ||
            std::abs(equidistance(x)) > 1e-2 * std::max(chord, 1e-9 * r.distance))
            return std::nullopt;
        LayerPoint out;
        out.uv[0] = x[0];
        out.uv[1] = x[1];
        out.xyz = at(x);
        out.level = std::max(p.level, q.level) + 1;
        out.key = 0.5 * (p.key + q.key);
        return out;
    }

    bool refine(const LayerPoint& p, const LayerPoint& q, int depth, std::vector<LayerPoint>& out) const {
        const double chord = norm(sub(p.xyz, q.xyz));
        const double mid[2] = {0.5 * (p.uv[0] + q.uv[0]), 0.5 * (p.uv[1] + q.uv[1])};
        const bool long_chord = chord > kDenseRatio * r.size(mid);
        if (depth >= kMaxDepth) return !long_chord;
        const auto x = between(p, q);
        if (!x) return !long_chord;  // nothing to insert is fine only if none is needed
        const bool folds = norm(sub(x->xyz, p.xyz)) + norm(sub(x->xyz, q.xyz)) > kFoldRatio * chord;
        if (!long_chord && !folds) return true;
        if (!refine(p, *x, depth + 1, out)) return false;
        out.push_back(*x);
        return refine(*x, q, depth + 1, out);
    }
};


// Unit normals of the fine fan: the triangles (apex, dense[i], dense[i+1]).
std::vector<P3> fine_fan_normals(const P3& apex, const std::vector<LayerPoint>& dense) {
    std::vector<P3> n(dense.size() > 0 ? dense.size() - 1 : 0, P3{0, 0, 0});
    for (size_t i = 0; i + 1 < dense.size(); ++i) {
        const P3 c = cross(sub(dense[i].xyz, apex), sub(dense[i + 1].xyz, apex));
        const double l = norm(c);
        if (l > 0) n[i] = {c[0] / l, c[1] / l, c[2] / l};
    }
    return n;
}

// Whether the fan triangle (apex, p, q) agrees with the fine triangles first..last.
// With `rim_ends`, the fine triangles at either end of a piece of several
// need only not fold back: there the fine fan may turn round a rim (the
// leading or trailing edge of a thin section) on which the point lies.
bool fan_agrees(const P3& apex, const P3& p, const P3& q, const std::vector<P3>& fine, size_t first, size_t last,
                bool rim_ends = false) {
    const P3 c = cross(sub(p, apex), sub(q, apex));
    const double l = norm(c);
    if (!(l > 0)) return false;
    for (size_t i = first; i <= last && i < fine.size(); ++i) {
        const bool end = rim_ends && last > first && (i == first || i == last);
        if (norm(fine[i]) > 0 && dot(c, fine[i]) < (end ? -kFanAgreement : kFanAgreement) * l) return false;
    }
    return true;
}

// Whether the fine fan turns over (a thin section: its two sides face away
// from each other).
bool turns_over(const std::vector<P3>& fine) {
    for (size_t i = 0; i < fine.size(); ++i)
        for (size_t j = i + 1; j < fine.size(); ++j)
            if (dot(fine[i], fine[j]) < -0.5) return true;
    return false;
}

// The dense points to keep as a stripe's points when the even spacing folds:
// a partition of the dense stripe into pieces that each agree with their
// fine fan (its end triangles may turn round a rim), at least `min_pieces`
// of them, with chords as close to the size as can be (least squares of
// log(chord / size); pieces longer than kLongestPiece sizes are not
// considered). The dense
// points are at the layer's distance already. Empty when none exists.
std::vector<size_t> fold_free_pieces(const P3& apex, const std::vector<LayerPoint>& dense, const std::vector<double>& arc,
                                     double size, size_t min_pieces) {
    const size_t n = dense.size();
    const std::vector<P3> fine = fine_fan_normals(apex, dense);
    constexpr double kInf = 1e300;
    // best[j][c]: least cost of dense[0..j] in c pieces (c capped at min_pieces).
    const size_t cap = std::max<size_t>(min_pieces, 1);
    std::vector<std::vector<double>> best(n, std::vector<double>(cap + 1, kInf));
    std::vector<std::vector<std::pair<size_t, size_t>>> from(n, std::vector<std::pair<size_t, size_t>>(cap + 1));
    best[0][0] = 0;
    for (size_t j = 1; j < n; ++j)
        for (size_t i = j; i-- > 0;) {
            const double length = arc[j] - arc[i];
            if (j > i + 1 && length > kLongestPiece * size) break;
            if (!fan_agrees(apex, dense[i].xyz, dense[j].xyz, fine, i, j - 1, true)) continue;
            // By the chord: around the nose of a thin section the arc is long
            // and the chord, the triangle's side, short.
            const double chord = norm(sub(dense[j].xyz, dense[i].xyz));
            const double cost = std::pow(std::log(std::max(chord, 1e-300) / size), 2);
            for (size_t c = 0; c <= cap; ++c) {
                if (best[i][c] >= kInf) continue;
                const size_t c2 = std::min(cap, c + 1);
                if (best[i][c] + cost < best[j][c2]) {
                    best[j][c2] = best[i][c] + cost;
                    from[j][c2] = {i, c};
                }
            }
        }
    if (best[n - 1][cap] >= kInf) return {};
    std::vector<size_t> kept{n - 1};
    for (size_t j = n - 1, c = cap; j > 0;) {
        const auto [i, ci] = from[j][c];
        kept.push_back(i);
        j = i;
        c = ci;
    }
    std::reverse(kept.begin(), kept.end());
    return kept;
}

}  // namespace

std::optional<std::vector<LayerPoint>> make_stripe(const KernelView& k, const StripeRequest& request, const LayerPoint& b,
                                                   const LayerPoint& c) {
    const Solver solver{k, request};
    std::vector<LayerPoint> dense{b};
    dense.front().key = 0;
    LayerPoint end = c;
    end.key = 1;
    if (!solver.refine(dense.front(), end, 0, dense)) return std::nullopt;
    dense.push_back(end);
    // Arc length along the dense stripe, and the mean size over it.
    std::vector<double> arc(dense.size(), 0.0);
    double size_sum = 0;
    for (size_t i = 0; i < dense.size(); ++i) {
        if (i > 0) arc[i] = arc[i - 1] + norm(sub(dense[i].xyz, dense[i - 1].xyz));
        size_sum += request.size(dense[i].uv);
    }
    const double length = arc.back(), size = size_sum / static_cast<double>(dense.size());
    // A stripe that closes on itself (around a cone, or around the thin
    // section of a blade next to its tip) needs three pieces at least: two
    // would fold flat onto each other.
    const bool wraps = norm(sub(dense.front().xyz, dense.back().xyz)) < 0.5 * length;
    const size_t pieces = std::max<size_t>(wraps ? 3 : 1, static_cast<size_t>(std::lround(length / size)));
    // Each piece's end: interpolated on the dense stripe at its arc length,
    // then brought back to the layer's distance from the apex.
    std::vector<LayerPoint> stripe{dense.front()};
    size_t at = 1;
    for (size_t j = 1; j < pieces; ++j) {
        const double target = length * static_cast<double>(j) / static_cast<double>(pieces);
        while (at + 1 < dense.size() && arc[at] < target) ++at;
        const double span = arc[at] - arc[at - 1];
        const double w = span > 0 ? std::clamp((target - arc[at - 1]) / span, 0.0, 1.0) : 0.0;
        LayerPoint x;
        for (int i = 0; i < 2; ++i) x.uv[i] = (1 - w) * dense[at - 1].uv[i] + w * dense[at].uv[i];
        const auto placed = solver.at_distance(x.uv);
        if (!placed) return std::nullopt;
        x.uv[0] = (*placed)[0];
        x.uv[1] = (*placed)[1];
        x.xyz = solver.at(x.uv);
        x.level = std::max(dense[at - 1].level, dense[at].level) + 1;
        x.key = (1 - w) * dense[at - 1].key + w * dense[at].key;
        stripe.push_back(x);
    }
    stripe.push_back(dense.back());
    // The even spacing keeps the size; where one of its fan triangles folds
    // against the fine fan, the pieces are chosen among the dense points.
    const std::vector<P3> fine = fine_fan_normals(request.apex, dense);
    bool agrees = true;
    for (size_t j = 1, first = 0; j < stripe.size() && agrees; ++j) {
        // The fine triangles under piece j: those between its ends' arc lengths.
        const double end_arc = length * static_cast<double>(j) / static_cast<double>(pieces);
        size_t last = first;
        while (last + 1 < fine.size() && arc[last + 1] < end_arc) ++last;
        agrees = fan_agrees(request.apex, stripe[j - 1].xyz, stripe[j].xyz, fine, first, last);
        first = last;
    }
    // Only round a thin section (the fine fan turns over: its two sides face
    // away from each other) is the even spacing replaced; elsewhere a fold
    // found here is left to the connection's checks, as before.
    if (agrees || !wraps || !turns_over(fine)) return stripe;
    // Three pieces would leave one triangle across the leading edge, between
    // the section's two sides: four put a point on the rim.
    const std::vector<size_t> kept = fold_free_pieces(request.apex, dense, arc, size, 4);
    if (kept.empty()) return std::nullopt;
    std::vector<LayerPoint> chosen;
    for (size_t i : kept) chosen.push_back(dense[i]);
    return chosen;
}

double stripe_length(const std::vector<LayerPoint>& stripe) {
    double length = 0;
    for (size_t i = 1; i < stripe.size(); ++i) length += norm(sub(stripe[i].xyz, stripe[i - 1].xyz));
    return length;
}

double stripe_mean_size(const StripeRequest& request, const std::vector<LayerPoint>& stripe) {
    double sum = 0;
    for (const LayerPoint& p : stripe) sum += request.size(p.uv);
    return stripe.empty() ? 0 : sum / double(stripe.size());
}

bool stripe_folds_within(const std::vector<LayerPoint>& stripe, double size) {
    const size_t n = stripe.size();
    if (n < 3) return false;
    std::vector<double> arc(n, 0);
    for (size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + norm(sub(stripe[i].xyz, stripe[i - 1].xyz));
    const double length = arc.back();
    // A stripe whose ends meet in 3D (around a cone's apex) is a closed ring.
    const bool closed = norm(sub(stripe.front().xyz, stripe.back().xyz)) < 1e-9 * length;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 2; j < n; ++j) {
            double along = arc[j] - arc[i];
            if (closed) along = std::min(along, length - along);
            const double across = norm(sub(stripe[j].xyz, stripe[i].xyz));
            if (across < size && across < kFoldedStripe * along) return true;
        }
    return false;
}

}  // namespace capmesh::mesher
