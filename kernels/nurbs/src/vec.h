// Small fixed-size vectors for the NURBS kernel: points in 2D and 3D and their
// homogeneous (weighted) forms. Deliberately minimal; no expression templates.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace capmesh::nurbs {

template <size_t N>
struct Vec {
    std::array<double, N> v{};

    double& operator[](size_t i) { return v[i]; }
    double operator[](size_t i) const { return v[i]; }

    Vec& operator+=(const Vec& o) {
        for (size_t i = 0; i < N; ++i) v[i] += o.v[i];
        return *this;
    }
    Vec& operator-=(const Vec& o) {
        for (size_t i = 0; i < N; ++i) v[i] -= o.v[i];
        return *this;
    }
    Vec& operator*=(double s) {
        for (auto& x : v) x *= s;
        return *this;
    }
    friend Vec operator+(Vec a, const Vec& b) { return a += b; }
    friend Vec operator-(Vec a, const Vec& b) { return a -= b; }
    friend Vec operator*(Vec a, double s) { return a *= s; }
    friend Vec operator*(double s, Vec a) { return a *= s; }
    friend Vec operator/(Vec a, double s) { return a *= (1.0 / s); }
    friend Vec operator-(Vec a) { return a *= -1.0; }
    friend bool operator==(const Vec& a, const Vec& b) { return a.v == b.v; }
};

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

template <size_t N>
double dot(const Vec<N>& a, const Vec<N>& b) {
    double s = 0;
    for (size_t i = 0; i < N; ++i) s += a[i] * b[i];
    return s;
}
template <size_t N>
double norm(const Vec<N>& a) {
    return std::sqrt(dot(a, a));
}
template <size_t N>
double distance(const Vec<N>& a, const Vec<N>& b) {
    return norm(a - b);
}
template <size_t N>
bool is_finite(const Vec<N>& a) {
    for (double x : a.v)
        if (!std::isfinite(x)) return false;
    return true;
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline Vec3 normalized(const Vec3& a) {
    const double n = norm(a);
    return n > 0 ? a / n : a;
}

}  // namespace capmesh::nurbs
