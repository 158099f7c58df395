// Triangle quality in 3D, as Gmsh measures it, and angles.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace capmesh::mesher {

using P3 = std::array<double, 3>;

inline P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline P3 cross(const P3& a, const P3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const P3& a) { return std::sqrt(dot(a, a)); }

// gamma = 2 inradius / circumradius = 16 A^2 / (a b c (a + b + c)): 1 for an
// equilateral triangle, 0 for a degenerate one.
inline double gamma_quality(const P3& p, const P3& q, const P3& r) {
    const double a = norm(sub(q, r)), b = norm(sub(p, r)), c = norm(sub(p, q));
    const double area2 = norm(cross(sub(q, p), sub(r, p)));  // twice the area
    const double denom = a * b * c * (a + b + c);
    return denom > 0 ? 4 * area2 * area2 / denom : 0;
}

// The smallest angle of the triangle, in degrees.
inline double min_angle_deg(const P3& p, const P3& q, const P3& r) {
    auto angle = [](const P3& o, const P3& x, const P3& y) {
        const P3 u = sub(x, o), v = sub(y, o);
        const double nu = norm(u), nv = norm(v);
        if (nu == 0 || nv == 0) return 0.0;
        return std::acos(std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0)) * 180 / M_PI;
    };
    return std::min({angle(p, q, r), angle(q, r, p), angle(r, p, q)});
}

}  // namespace capmesh::mesher
