// Triangle quality measures: gamma and the smallest angle.
#include "geom/quality.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace capmesh::geom;

TEST_CASE("gamma and the smallest angle on known triangles", "[smoke][mesher]") {
    const P3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0};
    const P3 e{0.5, std::sqrt(3.0) / 2, 0};
    CHECK(gamma_quality(o, x, e) == Approx(1).epsilon(1e-12));
    CHECK(min_angle_deg(o, x, e) == Approx(60).epsilon(1e-12));
    // The right isosceles triangle: gamma 2 (sqrt 2 - 1) = 0.828, 45 degrees.
    CHECK(gamma_quality(o, x, y) == Approx(2 * (std::sqrt(2.0) - 1)).epsilon(1e-12));
    CHECK(min_angle_deg(o, x, y) == Approx(45).epsilon(1e-12));
    // Degenerate: a repeated point, and three collinear points.
    CHECK(min_angle_deg(o, o, x) == 0);
    CHECK(gamma_quality(o, o, x) == 0);
    CHECK(min_angle_deg(o, x, P3{2, 0, 0}) == Approx(0).margin(1e-12));
    // A needle of 1e-6 degrees keeps its digits.
    const double t = 1e-6 * M_PI / 180;
    CHECK(min_angle_deg(o, x, P3{std::cos(t), std::sin(t), 0}) == Approx(1e-6).epsilon(1e-6));
}

TEST_CASE("the smallest angle is the smallest of the three corner angles, in any order", "[smoke][mesher]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    auto corner = [](const P3& o, const P3& a, const P3& b) {
        const P3 p = sub(a, o), q = sub(b, o);
        return std::acos(std::clamp(dot(p, q) / (norm(p) * norm(q)), -1.0, 1.0)) * 180 / M_PI;
    };
    for (int i = 0; i < 1000; ++i) {
        const P3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
        const double expected = std::min({corner(a, b, c), corner(b, c, a), corner(c, a, b)});
        CHECK(min_angle_deg(a, b, c) == Approx(expected).margin(1e-9));
        CHECK(min_angle_deg(b, c, a) == Approx(expected).margin(1e-9));
        CHECK(min_angle_deg(c, b, a) == Approx(expected).margin(1e-9));
    }
}
