#include "projection.h"

#include "surface_descent.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace capmesh::nurbs {
namespace {

struct Candidate {
    double u, v, f;
    kernel_support::SurfacePoint2 at{};  // the surface at (u, v) where a descent evaluated it
};

// Keeps (u, v) in the box: wrapped in periodic directions, clamped otherwise.
struct BoxKeeper {
    const NurbsSurface& s;
    ParamBox box;
    double keep(double x, double a, double b, bool periodic, double period) const {
        if (periodic && (x < a || x > b)) {
            x = a + std::fmod(x - a, period);
            if (x < a) x += period;
        }
        return std::clamp(x, a, b);
    }
    bool wraps_u() const { return box.closed_u || s.u_knots().periodic(); }
    bool wraps_v() const { return box.closed_v || s.v_knots().periodic(); }
    double period_u() const { return s.u_knots().periodic() ? s.u_knots().period() : box.u1 - box.u0; }
    double period_v() const { return s.v_knots().periodic() ? s.v_knots().period() : box.v1 - box.v0; }
    // During descent the seam is treated as a boundary (clamped, not
    // wrapped): a seam is often a crease (the sharp trailing edge of a blade),
    // and stepping across it lands on another sheet. Starts on both sides of
    // the seam cover the closed direction.
    void apply(double& u, double& v) const {
        u = keep(u, box.u0, box.u1, false, period_u());
        v = keep(v, box.v0, box.v1, false, period_v());
    }
};

double half_sq(const Vec3& a, const Vec3& b) {
    const Vec3 d = a - b;
    return 0.5 * dot(d, d);
}

// The shared descent, fed by the NURBS evaluator.
struct Evaluator {
    const NurbsSurface& s;
    kernel_support::SurfacePoint2 operator()(double u, double v) const {
        const SurfaceDerivatives d = s.evaluate(u, v, 2);
        return {d.p.v, d.du.v, d.dv.v, d.duu.v, d.duv.v, d.dvv.v};
    }
};

Candidate descend(const NurbsSurface& s, const Vec3& q, double u, double v, const BoxKeeper& keeper, double scale) {
    const kernel_support::UvBox box{keeper.box.u0, keeper.box.u1, keeper.box.v0, keeper.box.v1};
    const auto r = kernel_support::descend(Evaluator{s}, q.v, u, v, box, scale);
    return {r.u, r.v, r.f, r.at};
}

}  // namespace

SurfaceProjection project_to_surface(const NurbsSurface& s, const Vec3& q, const double* seed, const ParamBox& box) {
    BoxKeeper keeper{s, box};
    double cbox[6];
    s.control_box(cbox);
    const double scale = std::max({cbox[3] - cbox[0], cbox[4] - cbox[1], cbox[5] - cbox[2], 1e-300});

    Candidate best{0, 0, std::numeric_limits<double>::infinity()};
    Candidate seeded = best;
    if (seed) {
        seeded = descend(s, q, seed[0], seed[1], keeper, scale);
        best = seeded;
    }
    // Accept the seeded answer when it is close: a mesher projects points it
    // placed near the surface, next to the seed, and the local minimum is the
    // one it wants. A far query (or no seed) searches globally.
    const double on_surface = 0.5 * (1e-12 * scale) * (1e-12 * scale);
    const double near_seed = 0.5 * (1e-3 * scale) * (1e-3 * scale);
    // ... provided it is a genuine interior critical point: r orthogonal to
    // both tangents, away from the box sides (where a clamped descent stops
    // on a side of the parameter box, another sheet may be closer).
    auto interior_critical = [&](const Candidate& c) {
        return kernel_support::interior_critical(c.at, q.v, c.u, c.v, {box.u0, box.u1, box.v0, box.v1});
    };
    const bool accept_seeded = seed && (best.f <= on_surface || (best.f <= near_seed && interior_critical(best)));
    if (!accept_seeded) {
        // Sampling grid: several samples per knot span, at least 12 per direction.
        auto samples = [](const KnotVector& k, double a, double b) {
            std::vector<double> xs;
            std::vector<double> breaks{a};
            for (double x : k.breaks())
                if (x > a && x < b) breaks.push_back(x);
            breaks.push_back(b);
            const int per = std::max(3, 12 / static_cast<int>(breaks.size() - 1));
            for (size_t i = 0; i + 1 < breaks.size(); ++i)
                for (int j = 0; j < per; ++j) xs.push_back(breaks[i] + (breaks[i + 1] - breaks[i]) * j / per);
            xs.push_back(b);
            // Keep the end samples just inside: on a collapsed side every
            // sample is the same point and the derivative along the side
            // vanishes, so a start there cannot tell which way to go.
            const double inset = 1e-3 * (b - a);
            xs.front() += inset;
            xs.back() -= inset;
            return xs;
        };
        const auto us = samples(s.u_knots(), box.u0, box.u1), vs = samples(s.v_knots(), box.v0, box.v1);
        std::vector<Candidate> grid;
        grid.reserve(us.size() * vs.size());
        for (double u : us)
            for (double v : vs) grid.push_back({u, v, half_sq(s.point(u, v), q)});
        const size_t starts = std::min<size_t>(6, grid.size());
        std::partial_sort(grid.begin(), grid.begin() + static_cast<long>(starts), grid.end(),
                          [](const Candidate& a, const Candidate& b) { return a.f < b.f; });
        std::vector<Candidate> ends;
        for (size_t i = 0; i < starts; ++i) {
            const Candidate c = descend(s, q, grid[i].u, grid[i].v, keeper, scale);
            ends.push_back(c);
            if (c.f < best.f) best = c;
        }
        // Subdivision: a finer local grid around the best ends, then descend
        // again. Around the best three, not the best one only: for a point far
        // from the surface f is nearly flat and the descents stop in shallow
        // local minima that differ in the fifth digit.
        if (!(best.f <= on_surface)) {
            std::sort(ends.begin(), ends.end(), [](const Candidate& a, const Candidate& b) { return a.f < b.f; });
            const double hu = (box.u1 - box.u0) / static_cast<double>(us.size()),
                         hv = (box.v1 - box.v0) / static_cast<double>(vs.size());
            for (size_t e = 0; e < std::min<size_t>(3, ends.size()); ++e) {
                const Candidate centre = ends[e];
                Candidate local = centre;
                for (int i = -8; i <= 8; ++i)
                    for (int j = -8; j <= 8; ++j) {
                        double u = centre.u + hu * i / 8.0, v = centre.v + hv * j / 8.0;
                        keeper.apply(u, v);
                        const double f = half_sq(s.point(u, v), q);
                        if (f < local.f) local = {u, v, f};
                    }
                const Candidate c = descend(s, q, local.u, local.v, keeper, scale);
                if (c.f < best.f) best = c;
            }
        }
        // The box's sides themselves, and its corners: the samples stay
        // inside, a descent towards a corner where a side collapses (the tip
        // of a three-sided patch) slows down as the derivatives vanish and
        // stops short of it, and for a far point the nearest may be a point
        // of a side between samples, which a start just inside can miss:
        // each side descends from its nearest sample.
        for (int side = 0; side < 4; ++side) {
            const bool along_u = side < 2;
            const double fixed = side == 0 ? box.v0 : side == 1 ? box.v1 : side == 2 ? box.u0 : box.u1;
            Candidate nearest{0, 0, std::numeric_limits<double>::infinity()};
            for (double x : along_u ? us : vs) {
                const double u = along_u ? x : fixed, v = along_u ? fixed : x;
                const double f = half_sq(s.point(u, v), q);
                if (f < nearest.f) nearest = {u, v, f};
            }
            if (nearest.f < best.f) best = nearest;
            const Candidate c = descend(s, q, nearest.u, nearest.v, keeper, scale);
            if (c.f < best.f) best = c;
        }
        for (double u : {box.u0, box.u1})
            for (double v : {box.v0, box.v1}) {
                const double f = half_sq(s.point(u, v), q);
                if (f < best.f) best = {u, v, f};
            }
        // Prefer the seeded branch when it is as close as the global answer.
        if (seed && seeded.f <= best.f * (1 + 1e-9) + on_surface) best = seeded;
    }
    // On a seam, take the side of the seed.
    if (seed && keeper.wraps_u()) best.u = kernel_support::seed_side(best.u, seed[0], keeper.period_u(), box.u0, box.u1);
    if (seed && keeper.wraps_v()) best.v = kernel_support::seed_side(best.v, seed[1], keeper.period_v(), box.v0, box.v1);
    SurfaceProjection out;
    out.u = best.u;
    out.v = best.v;
    out.p = s.point(best.u, best.v);
    out.distance = distance(out.p, q);
    return out;
}

SurfaceProjection project_near_seed(const NurbsSurface& s, const Vec3& q, const double seed[2], const ParamBox& box) {
    BoxKeeper keeper{s, box};
    double cbox[6];
    s.control_box(cbox);
    const double scale = std::max({cbox[3] - cbox[0], cbox[4] - cbox[1], cbox[5] - cbox[2], 1e-300});
    const Candidate c = descend(s, q, seed[0], seed[1], keeper, scale);
    if (!kernel_support::interior_critical(c.at, q.v, c.u, c.v, {box.u0, box.u1, box.v0, box.v1}))
        return project_to_surface(s, q, seed, box);
    SurfaceProjection out;
    out.u = c.u;
    out.v = c.v;
    out.p = Vec3{c.at.p};
    out.distance = distance(out.p, q);
    return out;
}

CurveProjection project_to_curve(const Curve3& c, const Vec3& q, const double* seed, double t0, double t1) {
    auto f_at = [&](double t) { return half_sq(c.point(t), q); };
    auto descend1 = [&](double t) {
        t = std::clamp(t, t0, t1);
        CurveDerivatives<3> d = c.evaluate(t, 2);
        double f = half_sq(d.p, q), lambda = 1e-3;
        for (int it = 0; it < 100; ++it) {
            const Vec3 r = d.p - q;
            const double g = dot(r, d.d1), h = dot(d.d1, d.d1) + dot(r, d.d2);
            bool improved = false;
            for (int tries = 0; tries < 30; ++tries) {
                const double denom = h + lambda * std::max(std::abs(h), 1e-300);
                const double nt = std::clamp(t - g / denom, t0, t1);
                const auto nd = c.evaluate(nt, 2);
                const double nf = half_sq(nd.p, q);
                if (nf < f) {
                    const double step = std::abs(nt - t);
                    t = nt;
                    d = nd;
                    f = nf;
                    lambda = std::max(lambda * 0.2, 1e-12);
                    improved = step > 1e-16 * (1 + std::abs(t));
                    break;
                }
                lambda *= 8;
            }
            if (!improved) break;
        }
        return std::pair<double, double>{t, f};
    };
    std::pair<double, double> best{t0, std::numeric_limits<double>::infinity()};
    if (seed) best = descend1(*seed);
    const int n = 32;
    std::vector<std::pair<double, double>> samples;
    for (int i = 0; i <= n; ++i) {
        const double t = t0 + (t1 - t0) * i / n;
        samples.push_back({t, f_at(t)});
    }
    std::partial_sort(samples.begin(), samples.begin() + 3, samples.end(),
                      [](const auto& a, const auto& b) { return a.second < b.second; });
    for (int i = 0; i < 3; ++i) {
        const auto r = descend1(samples[static_cast<size_t>(i)].first);
        if (r.second < best.second * (1 - 1e-9)) best = r;
    }
    CurveProjection out;
    out.t = best.first;
    out.p = c.point(best.first);
    out.distance = distance(out.p, q);
    return out;
}

}  // namespace capmesh::nurbs
