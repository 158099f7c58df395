#include "predicates.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace capmesh::mesher;

TEST_CASE("orient2d is exact where the naive formula fails", "[smoke][mesher]") {
    // Points (0.5 + i eps, 0.5 + j eps) against the line y = x through (12, 12)
    // and (24, 24): the exact sign is sign(j - i) (Shewchuk's classic test).
    const double eps = std::ldexp(1.0, -53);
    const double q[2] = {12, 12}, r[2] = {24, 24};
    int naive_wrong = 0;
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 64; ++j) {
            const double p[2] = {0.5 + i * eps, 0.5 + j * eps};
            const int expected = (j > i) - (j < i);
            CHECK(orient2d(p, q, r) == expected);
            const double naive = (p[0] - r[0]) * (q[1] - r[1]) - (p[1] - r[1]) * (q[0] - r[0]);
            naive_wrong += ((naive > 0) - (naive < 0)) != expected;
        }
    CHECK(naive_wrong > 0);  // the test really exercises the exact path
}

TEST_CASE("orient2d: exactly collinear points give 0, permutations flip the sign", "[smoke][mesher]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-1, 1);
    for (int k = 0; k < 1000; ++k) {
        const double a[2] = {d(rng), d(rng)}, b[2] = {d(rng), d(rng)}, c[2] = {d(rng), d(rng)};
        CHECK(orient2d(a, b, c) == -orient2d(b, a, c));
        CHECK(orient2d(a, b, c) == orient2d(b, c, a));
        // The midpoint of a dyadic segment is exactly on it.
        const double a2[2] = {std::ldexp(std::round(std::ldexp(a[0], 20)), -20), std::ldexp(std::round(std::ldexp(a[1], 20)), -20)};
        const double b2[2] = {std::ldexp(std::round(std::ldexp(b[0], 20)), -20), std::ldexp(std::round(std::ldexp(b[1], 20)), -20)};
        const double m[2] = {0.5 * (a2[0] + b2[0]), 0.5 * (a2[1] + b2[1])};
        CHECK(orient2d(a2, b2, m) == 0);
    }
}

TEST_CASE("incircle: inside, outside and on the circle", "[smoke][mesher]") {
    const double a[2] = {0, 0}, b[2] = {1, 0}, c[2] = {0, 1};
    const double in[2] = {0.5, 0.5}, out[2] = {2, 2}, on[2] = {1, 1};
    CHECK(incircle(a, b, c, in) == 1);
    CHECK(incircle(a, b, c, out) == -1);
    CHECK(incircle(a, b, c, on) == 0);
}
