// Closest-point descent on a parametric surface, shared by the kernels:
// Levenberg-Marquardt on f = |S(u,v) - q|^2 / 2 with the full Hessian, inside
// a parameter box. Written for surfaces whose parametrization degenerates:
//  - Marquardt scaling with a floor, so a direction whose derivative vanishes
//    (a collapsed row) still gets a well-defined step;
//  - a trust region in the parameters, so a near-singular direction cannot
//    leap onto another sheet (the far side of a thin tip);
//  - active bounds: a step pushing out of the box in one parameter is dropped
//    there and the other parameter solved alone;
//  - the box is a hard boundary, seams included (a seam is often a crease).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace capmesh::kernel_support {

using P3 = std::array<double, 3>;

struct SurfacePoint2 {
    P3 p, du, dv, duu, duv, dvv;  // position and derivatives up to order 2
};

struct UvBox {
    double u0, u1, v0, v1;
};

struct DescentResult {
    double u, v, f;    // f = |S - q|^2 / 2
    SurfacePoint2 at;  // the surface at (u, v), as the descent evaluated it
};

inline double dot3(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline P3 sub3(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double half_sq3(const P3& a, const P3& b) {
    const P3 d = sub3(a, b);
    return 0.5 * dot3(d, d);
}

// `eval(u, v)` returns a SurfacePoint2. `scale` is the model size, for the
// convergence test.
template <class Eval>
DescentResult descend(const Eval& eval, const P3& q, double u, double v, const UvBox& box, double scale) {
    u = std::clamp(u, box.u0, box.u1);
    v = std::clamp(v, box.v0, box.v1);
    SurfacePoint2 d = eval(u, v);
    double f = half_sq3(d.p, q);
    double lambda = 1e-3;
    const double ftol = 0.5 * (1e-14 * scale) * (1e-14 * scale);
    const double limit_u = 0.05 * (box.u1 - box.u0), limit_v = 0.05 * (box.v1 - box.v0);
    for (int it = 0; it < 200 && f > ftol; ++it) {
        const P3 r = sub3(d.p, q);
        const double g0 = dot3(r, d.du), g1 = dot3(r, d.dv);
        // Converged: r is orthogonal to both tangents as far as the values
        // of f can tell (further tries would only grow the damping).
        const double rr = dot3(r, r);
        if (g0 * g0 <= 1e-20 * rr * dot3(d.du, d.du) && g1 * g1 <= 1e-20 * rr * dot3(d.dv, d.dv)) break;
        const double h00 = dot3(d.du, d.du) + dot3(r, d.duu);
        const double h01 = dot3(d.du, d.dv) + dot3(r, d.duv);
        const double h11 = dot3(d.dv, d.dv) + dot3(r, d.dvv);
        const double floor = 1e-14 * std::max({std::abs(h00), std::abs(h11), 1e-300});
        const double d00 = std::max(std::abs(h00), floor), d11 = std::max(std::abs(h11), floor);
        bool improved = false;
        for (int tries = 0; tries < 30; ++tries) {
            const double a = h00 + lambda * d00, b = h01, c = h11 + lambda * d11;
            const double det = a * c - b * b;
            if (!(std::abs(det) > 0) || !std::isfinite(det)) {
                lambda *= 10;
                continue;
            }
            double du = -(c * g0 - b * g1) / det, dv = -(a * g1 - b * g0) / det;
            // A side is active when the gradient points out through it: the
            // coupled step's sign can point out where the gradient does not
            // (a pole side, where h00 vanishes and du is huge).
            const bool u_blocked = (u <= box.u0 && g0 > 0) || (u >= box.u1 && g0 < 0);
            const bool v_blocked = (v <= box.v0 && g1 > 0) || (v >= box.v1 && g1 < 0);
            if (u_blocked && v_blocked) break;
            if (u_blocked && !v_blocked) {
                du = 0;
                dv = -g1 / c;
            } else if (v_blocked && !u_blocked) {
                dv = 0;
                du = -g0 / a;
            }
            const double shrink = std::max({1.0, std::abs(du) / limit_u, std::abs(dv) / limit_v});
            const double nu = std::clamp(u + du / shrink, box.u0, box.u1);
            const double nv = std::clamp(v + dv / shrink, box.v0, box.v1);
            // A step below the parameters' resolution cannot lower f.
            if (std::abs(nu - u) + std::abs(nv - v) <= 1e-15 * (1 + std::abs(u) + std::abs(v))) break;
            const SurfacePoint2 nd = eval(nu, nv);
            const double nf = half_sq3(nd.p, q);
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
    // Newton steps on the gradient itself. f's values pin the foot point only
    // as far as its rounding allows: for a point off the surface by 1e-5 of
    // its coordinates, the cosines between r and the tangents end near 1e-6,
    // where interior_critical() draws the line, and the search went global.
    // The gradient vanishes to rounding; a step is kept when it makes r more
    // orthogonal to the tangents without lengthening it beyond rounding.
    auto misalignment = [](const SurfacePoint2& e, const P3& r) {
        const double rr = dot3(r, r), g0 = dot3(r, e.du), g1 = dot3(r, e.dv);
        const double uu = dot3(e.du, e.du), vv = dot3(e.dv, e.dv);
        if (!(rr > 0) || !(uu > 0) || !(vv > 0)) return 0.0;
        return std::max(g0 * g0 / (rr * uu), g1 * g1 / (rr * vv));
    };
    for (int it = 0; it < 3 && f > ftol; ++it) {
        const P3 r = sub3(d.p, q);
        const double m = misalignment(d, r);
        if (m <= 1e-20) break;  // as the loop above judges convergence
        const double g0 = dot3(r, d.du), g1 = dot3(r, d.dv);
        const double h00 = dot3(d.du, d.du) + dot3(r, d.duu);
        const double h01 = dot3(d.du, d.dv) + dot3(r, d.duv);
        const double h11 = dot3(d.dv, d.dv) + dot3(r, d.dvv);
        const double det = h00 * h11 - h01 * h01;
        if (!(det > 0) || !(h00 > 0)) break;  // not a minimum's basin
        const double nu = u - (h11 * g0 - h01 * g1) / det, nv = v - (h00 * g1 - h01 * g0) / det;
        if (!(nu >= box.u0 && nu <= box.u1 && nv >= box.v0 && nv <= box.v1)) break;
        const SurfacePoint2 nd = eval(nu, nv);
        const double nf = half_sq3(nd.p, q);
        if (!(nf <= f * (1 + 1e-9) + ftol) || !(misalignment(nd, sub3(nd.p, q)) < m)) break;
        u = nu, v = nv, d = nd, f = nf;
    }
    return {u, v, f, d};
}

// True when (u, v) is an interior critical point of the distance: r is
// orthogonal to both tangents, and the point is off the sides of the box
// (where a clamped descent stops, another sheet may be closer).
// `d` is the surface at (u, v).
inline bool interior_critical(const SurfacePoint2& d, const P3& q, double u, double v, const UvBox& box) {
    const double eu = 1e-9 * (box.u1 - box.u0), ev = 1e-9 * (box.v1 - box.v0);
    if (u <= box.u0 + eu || u >= box.u1 - eu || v <= box.v0 + ev || v >= box.v1 - ev) return false;
    const P3 r = sub3(d.p, q);
    const double rn = std::sqrt(dot3(r, r));
    // The descent minimizes f by its values, which pins the minimum only to
    // about sqrt(machine epsilon) in the parameters: the cosines between r
    // and the tangents end near 1e-7. 1e-6 still places the foot point within
    // 1e-6 |r| of the true one along the surface.
    constexpr double kCos = 1e-6;
    return std::abs(dot3(r, d.du)) <= kCos * rn * std::sqrt(dot3(d.du, d.du)) &&
           std::abs(dot3(r, d.dv)) <= kCos * rn * std::sqrt(dot3(d.dv, d.dv));
}

template <class Eval>
bool interior_critical(const Eval& eval, const P3& q, double u, double v, const UvBox& box) {
    return interior_critical(eval(u, v), q, u, v, box);
}

// True when (u, v) is a foot point within the box: along each parameter the
// gradient of the distance vanishes (as interior_critical judges it), or the
// point is on a side the gradient points out through.
template <class Eval>
bool kkt_point(const Eval& eval, const P3& q, double u, double v, const UvBox& box) {
    const SurfacePoint2 d = eval(u, v);
    const P3 r = sub3(d.p, q);
    const double rn = std::sqrt(dot3(r, r));
    constexpr double kCos = 1e-6;
    const double g0 = dot3(r, d.du), g1 = dot3(r, d.dv);
    const bool u_ok = std::abs(g0) <= kCos * rn * std::sqrt(dot3(d.du, d.du)) || (u <= box.u0 && g0 > 0) ||
                      (u >= box.u1 && g0 < 0);
    const bool v_ok = std::abs(g1) <= kCos * rn * std::sqrt(dot3(d.dv, d.dv)) || (v <= box.v0 && g1 > 0) ||
                      (v >= box.v1 && g1 < 0);
    return u_ok && v_ok;
}

// True when the Hessian of the distance is positive definite at (u, v): a
// minimum, not a maximum or a saddle of it.
template <class Eval>
bool local_minimum(const Eval& eval, const P3& q, double u, double v) {
    const SurfacePoint2 d = eval(u, v);
    const P3 r = sub3(d.p, q);
    const double h00 = dot3(d.du, d.du) + dot3(r, d.duu);
    const double h01 = dot3(d.du, d.dv) + dot3(r, d.duv);
    const double h11 = dot3(d.dv, d.dv) + dot3(r, d.dvv);
    return h00 > 0 && h11 > 0 && h00 * h11 - h01 * h01 > 0;
}

// Of the parameters u - T, u, u + T, the one inside [a, b] nearest to `seed`:
// on a seam this picks the side the caller is on.
inline double seed_side(double u, double seed, double period, double a, double b) {
    double best = u;
    for (double alt : {u - period, u + period})
        if (alt >= a && alt <= b && std::abs(alt - seed) < std::abs(best - seed)) best = alt;
    return best;
}

}  // namespace capmesh::kernel_support
