#include "nurbs_test_util.h"

#include <catch2/catch.hpp>

using namespace capmesh::nurbs;
using namespace capmesh::nurbs::test;

TEST_CASE("B-spline basis: partition of unity, derivatives sum to zero", "[smoke][nurbs]") {
    const KnotVector k(3, {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.9, 1, 1, 1, 1}, 8, false);
    REQUIRE_FALSE(k.validate());
    for (double t : {0.0, 0.1, 0.2, 0.35, 0.5, 0.77, 0.9, 1.0}) {
        BasisDerivatives b;
        k.basis(t, 2, b);
        double s0 = 0, s1 = 0, s2 = 0;
        for (int j = 0; j <= 3; ++j) {
            s0 += b.ders[0][j];
            s1 += b.ders[1][j];
            s2 += b.ders[2][j];
            CHECK(b.ders[0][j] >= -1e-15);
        }
        CHECK(s0 == Approx(1.0).epsilon(1e-14));
        CHECK(s1 == Approx(0.0).margin(1e-10));
        CHECK(s2 == Approx(0.0).margin(1e-8));
    }
    CHECK(k.find_span(0.0) == 3);
    CHECK(k.find_span(0.5) == 6);   // the double knot 0.5: span [0.5, 0.9)
    CHECK(k.find_span(1.0) == 7);   // the last non-empty span
    CHECK(k.breaks() == std::vector<double>{0, 0.2, 0.5, 0.9, 1});
}

TEST_CASE("rational curve derivatives match finite differences", "[smoke][nurbs]") {
    // A rational cubic with uneven weights and knots.
    const Curve3 c(KnotVector(3, {0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1}, 6, false),
                   {{{0, 0, 0}}, {{1, 2, 0}}, {{2, -1, 1}}, {{3, 3, 2}}, {{4, 0, 0}}, {{5, 1, -1}}},
                   {1, 0.5, 2, 0.8, 1.5, 1});
    REQUIRE_FALSE(c.validate());
    const double h = 1e-6;
    for (double t : {0.05, 0.2, 0.45, 0.69, 0.95}) {
        const auto d = c.evaluate(t, 2);
        const Vec3 fd1 = central([&](double x) { return c.point(x); }, t, h);
        const Vec3 fd2 = central([&](double x) { return c.evaluate(x, 1).d1; }, t, h);
        CHECK(max_abs(d.d1 - fd1) < 1e-6 * (1 + max_abs(d.d1)));
        CHECK(max_abs(d.d2 - fd2) < 1e-5 * (1 + max_abs(d.d2)));
    }
}

TEST_CASE("the rational circle is exact and its arc length is 2 pi r", "[smoke][nurbs]") {
    const Model cyl = primitive("cylinder", {{"radius", 2.5}});
    const Edge& bottom = cyl.edges[0];
    REQUIRE(bottom.curve);
    for (int i = 0; i <= 40; ++i) {
        const Vec3 p = bottom.curve->point(i / 40.0);
        CHECK(std::hypot(p[0], p[1]) == Approx(2.5).epsilon(1e-14));
        const auto d = bottom.curve->evaluate(i / 40.0, 2);
        CHECK(curvature(d) == Approx(1 / 2.5).epsilon(1e-10));
    }
    CHECK(arc_length(*bottom.curve, 0, 1) == Approx(2 * 3.14159265358979323846 * 2.5).epsilon(1e-12));
}

TEST_CASE("periodic knot vectors wrap evaluation and keep the curve smooth across the period", "[smoke][nurbs]") {
    // Uniform periodic cubic: 7 distinct poles, the first 3 repeated at the end.
    std::vector<Vec3> poles = {{{1, 0, 0}}, {{0.6, 0.8, 0.2}}, {{-0.4, 0.9, 0}}, {{-1, 0, -0.3}},
                               {{-0.5, -0.9, 0}}, {{0.5, -0.8, 0.1}}, {{0.9, -0.3, 0}}};
    for (int i = 0; i < 3; ++i) poles.push_back(poles[static_cast<size_t>(i)]);
    std::vector<double> knots;
    for (int i = 0; i < 14; ++i) knots.push_back(i - 3.0);  // domain [0, 7]
    const Curve3 c(KnotVector(3, knots, 10, true), poles);
    REQUIRE_FALSE(c.validate());
    CHECK(c.knots().period() == Approx(7.0));
    for (double t : {0.3, 2.0, 6.5}) {
        CHECK(max_abs(c.point(t + 7) - c.point(t)) < 1e-12);
        CHECK(max_abs(c.point(t - 14) - c.point(t)) < 1e-12);
    }
    // C2 across the seam: derivatives at the start equal those at the end.
    const auto a = c.evaluate(0.0, 2), b = c.evaluate(7.0 - 1e-12, 2);
    CHECK(max_abs(a.p - b.p) < 1e-9);
    CHECK(max_abs(a.d1 - b.d1) < 1e-8);
    CHECK(max_abs(a.d2 - b.d2) < 1e-6);

    // A periodic curve whose poles do not wrap is refused.
    auto bad = poles;
    bad[8] = {{9, 9, 9}};
    const auto problem = Curve3(KnotVector(3, knots, 10, true), bad).validate();
    REQUIRE(problem);
    CHECK(problem->where == "/poles/8");
    // Nor knots whose intervals do not repeat with the period.
    auto uneven = knots;
    uneven[1] = -1.5;
    REQUIRE(KnotVector(3, uneven, 10, true).validate());
}

TEST_CASE("knot validation names the offending knot", "[smoke][nurbs]") {
    auto p = KnotVector(2, {0, 0, 0, 0.6, 0.4, 1, 1, 1}, 5, false).validate();
    REQUIRE(p);
    CHECK(p->where == "/knots/4");
    p = KnotVector(2, {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}, 6, false).validate();
    REQUIRE(p);
    CHECK(p->what == "interior knot 0.5 has multiplicity 3, more than the degree 2");
    p = KnotVector(2, {0, 0, 0, 1, 1}, 2, false).validate();
    REQUIRE(p);
    CHECK(p->what == "a degree-2 spline needs at least 3 poles, got 2");
}
