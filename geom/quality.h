// Triangle quality in 3D, as Gmsh measures it, and angles.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace capmesh::geom {

using P3 = std::array<double, 3>;

// The smallest angle a triangle may have, unless the model forces it: the
// verdict's small-angle defect, and what the mesher works to stay above.
constexpr double kSmallAngleDeg = 10;
// A model corner forces a small angle at its vertex when it is no more than
// this much wider than the angle.
constexpr double kForcedCornerSlackDeg = 1;
// A gamma at or above this is good enough: the optimizer may trade a worst
// triangle above it for a better mean, and a face mesh whose worst triangle
// is above it needs no singular layers.
constexpr double kGoodGamma = 0.5;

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

// The angle between two directions, in degrees (0 to 180; atan2, exact
// near 0 and 180 where acos is not).
inline double angle_between(const P3& u, const P3& v) { return std::atan2(norm(cross(u, v)), dot(u, v)) * 180 / M_PI; }

// The angle at o between o -> x and o -> y, in degrees.
inline double angle_at(const P3& o, const P3& x, const P3& y) { return angle_between(sub(x, o), sub(y, o)); }

// The smallest angle of the triangle, in degrees: the one facing the
// shortest side (law of sines), from one atan2 (the optimizer asks for it
// on every trial position of every ring).
inline double min_angle_deg(const P3& p, const P3& q, const P3& r) {
    const P3 pq = sub(q, p), qr = sub(r, q), rp = sub(p, r);
    const double a = dot(qr, qr), b = dot(rp, rp), c = dot(pq, pq);  // squared sides facing p, q, r
    if (a == 0 || b == 0 || c == 0) return 0;
    // The corner facing the shortest side, between its two other sides.
    P3 u, v;
    if (a <= b && a <= c) u = pq, v = sub(r, p);        // at p
    else if (b <= c) u = qr, v = sub(p, q);             // at q
    else u = rp, v = sub(q, r);                         // at r
    return angle_between(u, v);
}

}  // namespace capmesh::geom
