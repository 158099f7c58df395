// Principal curvatures of a parametric surface from its fundamental forms
// (the Weingarten map, paper eq. 10), shared by the kernels so that every
// kernel reports the same signs: k1 >= k2, positive where the surface bends
// away from the normal du x dv (a sphere with outward du x dv: +1/R).
#pragma once

#include "surface_descent.h"

namespace capmesh::kernel_support {

struct PrincipalCurvatures {
    double k1 = 0, k2 = 0;
    P3 dir1{}, dir2{};   // unit principal directions
    bool valid = false;  // false where the first fundamental form is singular
};

inline P3 cross3(const P3& a, const P3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline P3 unit3(const P3& a) {
    const double n = std::sqrt(dot3(a, a));
    return n > 0 ? P3{a[0] / n, a[1] / n, a[2] / n} : a;
}

inline PrincipalCurvatures principal_curvatures(const SurfacePoint2& d) {
    PrincipalCurvatures pc;
    const P3 n_raw = cross3(d.du, d.dv);
    const double E = dot3(d.du, d.du), F = dot3(d.du, d.dv), G = dot3(d.dv, d.dv);
    const double det = E * G - F * F;
    if (!(det > 1e-24 * std::max(1.0, E * G)) || dot3(n_raw, n_raw) == 0) return pc;
    const P3 n = unit3(n_raw);
    const double L = dot3(d.duu, n), M = dot3(d.duv, n), N = dot3(d.dvv, n);
    // Shape operator S = I^-1 II. Its eigenvalues are positive where the
    // surface bends towards n; the contract reports the opposite sign.
    const double s11 = (G * L - F * M) / det, s12 = (G * M - F * N) / det;
    const double s21 = (E * M - F * L) / det, s22 = (E * N - F * M) / det;
    // The discriminant without the cancellation of tr^2/4 - det, which loses
    // half the digits near umbilics (a sphere is umbilic everywhere).
    const double tr = s11 + s22, half_diff = 0.5 * (s11 - s22);
    const double disc = std::sqrt(std::max(0.0, half_diff * half_diff + s12 * s21));
    const double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
    auto direction = [&](double lambda) {
        double a = s12, b = lambda - s11;
        if (std::abs(a) + std::abs(b) < 1e-14 * (std::abs(s11) + std::abs(s22) + 1e-300)) {
            a = lambda - s22;
            b = s21;
        }
        if (std::abs(a) + std::abs(b) == 0) {
            a = 1;
            b = 0;
        }
        return unit3({d.du[0] * a + d.dv[0] * b, d.du[1] * a + d.dv[1] * b, d.du[2] * a + d.dv[2] * b});
    };
    pc.k1 = -l2;
    pc.k2 = -l1;
    pc.dir1 = direction(l2);
    pc.dir2 = direction(l1);
    if (disc == 0) pc.dir2 = unit3(cross3(n, pc.dir1));  // umbilic: any orthogonal pair
    pc.valid = true;
    return pc;
}

}  // namespace capmesh::kernel_support
