#include "projection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace capmesh::nurbs {
namespace {

struct Candidate {
    double u, v, f;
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

// Levenberg-Marquardt descent from (u, v). Returns the final point and f.
Candidate descend(const NurbsSurface& s, const Vec3& q, double u, double v, const BoxKeeper& keeper, double scale) {
    keeper.apply(u, v);
    SurfaceDerivatives d = s.evaluate(u, v, 2);
    double f = half_sq(d.p, q);
    double lambda = 1e-3;
    const double ftol = 0.5 * (1e-14 * scale) * (1e-14 * scale);
    for (int it = 0; it < 200 && f > ftol; ++it) {
        const Vec3 r = d.p - q;
        const double g0 = dot(r, d.du), g1 = dot(r, d.dv);
        const double h00 = dot(d.du, d.du) + dot(r, d.duu);
        const double h01 = dot(d.du, d.dv) + dot(r, d.duv);
        const double h11 = dot(d.dv, d.dv) + dot(r, d.dvv);
        // Marquardt scaling: damp each direction by its own curvature, with a
        // floor so a collapsed direction (h00 -> 0 on a collapsed row) still
        // gets a well-defined step.
        const double floor = 1e-14 * std::max({std::abs(h00), std::abs(h11), 1e-300});
        const double d00 = std::max(std::abs(h00), floor), d11 = std::max(std::abs(h11), floor);
        bool improved = false;
        for (int tries = 0; tries < 30; ++tries) {
            // Damped system (H + lambda * D) delta = -g.
            const double a = h00 + lambda * d00, b = h01, c = h11 + lambda * d11;
            const double det = a * c - b * b;
            if (!(std::abs(det) > 0) || !std::isfinite(det)) {
                lambda *= 10;
                continue;
            }
            double du = -(c * g0 - b * g1) / det, dv = -(a * g1 - b * g0) / det;
            // Active bounds: a step pushing out of the box in one parameter
            // is dropped there and the other parameter solved alone, so a
            // clamped u cannot stall the descent in v (and vice versa).
            const bool u_blocked = (u <= keeper.box.u0 && du < 0) || (u >= keeper.box.u1 && du > 0);
            const bool v_blocked = (v <= keeper.box.v0 && dv < 0) || (v >= keeper.box.v1 && dv > 0);
            if (u_blocked && !v_blocked) {
                du = 0;
                dv = -g1 / c;
            } else if (v_blocked && !u_blocked) {
                dv = 0;
                du = -g0 / a;
            }
            // Trust region in the parameters: near a collapsed row the u
            // derivative vanishes and a full Newton step would leap onto
            // another sheet of the surface (the other side of a thin tip).
            const double limit_u = 0.05 * (keeper.box.u1 - keeper.box.u0), limit_v = 0.05 * (keeper.box.v1 - keeper.box.v0);
            const double shrink = std::max({1.0, std::abs(du) / limit_u, std::abs(dv) / limit_v});
            du /= shrink;
            dv /= shrink;
            double nu = u + du, nv = v + dv;
            keeper.apply(nu, nv);
            const SurfaceDerivatives nd = s.evaluate(nu, nv, 2);
            const double nf = half_sq(nd.p, q);
            if (nf < f) {
                const double step = std::abs(nu - u) + std::abs(nv - v);
                u = nu;
                v = nv;
                d = nd;
                f = nf;
                lambda = std::max(lambda * 0.2, 1e-12);
                improved = true;
                if (step < 1e-17 * (1 + std::abs(u) + std::abs(v))) it = 1000;
                break;
            }
            lambda *= 8;
        }
        if (!improved) break;
    }
    return {u, v, f};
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
        const double eps_u = 1e-9 * (box.u1 - box.u0), eps_v = 1e-9 * (box.v1 - box.v0);
        if (c.u <= box.u0 + eps_u || c.u >= box.u1 - eps_u || c.v <= box.v0 + eps_v || c.v >= box.v1 - eps_v)
            return false;
        const SurfaceDerivatives d = s.evaluate(c.u, c.v, 1);
        const Vec3 r = d.p - q;
        const double rn = norm(r);
        return std::abs(dot(r, d.du)) <= 1e-8 * rn * norm(d.du) && std::abs(dot(r, d.dv)) <= 1e-8 * rn * norm(d.dv);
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
        for (size_t i = 0; i < starts; ++i) {
            const Candidate c = descend(s, q, grid[i].u, grid[i].v, keeper, scale);
            if (c.f < best.f) best = c;
        }
        // Subdivision: a finer local grid around the best point, then descend again.
        if (!(best.f <= on_surface)) {
            const double hu = (box.u1 - box.u0) / static_cast<double>(us.size()),
                         hv = (box.v1 - box.v0) / static_cast<double>(vs.size());
            Candidate local = best;
            for (int i = -8; i <= 8; ++i)
                for (int j = -8; j <= 8; ++j) {
                    double u = best.u + hu * i / 8.0, v = best.v + hv * j / 8.0;
                    keeper.apply(u, v);
                    const double f = half_sq(s.point(u, v), q);
                    if (f < local.f) local = {u, v, f};
                }
            const Candidate c = descend(s, q, local.u, local.v, keeper, scale);
            if (c.f < best.f) best = c;
        }
        // Prefer the seeded branch when it is as close as the global answer.
        if (seed && seeded.f <= best.f * (1 + 1e-9) + on_surface) best = seeded;
    }
    // On a seam, take the side of the seed.
    if (seed && keeper.wraps_u()) {
        const double T = keeper.period_u();
        for (double alt : {best.u - T, best.u + T})
            if (alt >= box.u0 && alt <= box.u1 && std::abs(alt - seed[0]) < std::abs(best.u - seed[0])) best.u = alt;
    }
    if (seed && keeper.wraps_v()) {
        const double T = keeper.period_v();
        for (double alt : {best.v - T, best.v + T})
            if (alt >= box.v0 && alt <= box.v1 && std::abs(alt - seed[1]) < std::abs(best.v - seed[1])) best.v = alt;
    }
    SurfaceProjection out;
    out.u = best.u;
    out.v = best.v;
    out.p = s.point(best.u, best.v);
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
