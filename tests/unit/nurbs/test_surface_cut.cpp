// B-spline interpolation and the cut of a surface by a body, which make the
// fighter's wing roots.
#include "curve_fit.h"
#include "model_builder.h"
#include "surface_cut.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using namespace capmesh::nurbs;

TEST_CASE("interpolation passes through its points and follows a smooth curve between them", "[smoke][nurbs]") {
    // A quarter of the unit circle at uneven parameters.
    std::vector<double> t;
    std::vector<Vec2> p;
    for (int k = 0; k <= 24; ++k) {
        const double s = 0.5 * (1 - std::cos(M_PI * k / 24));
        t.push_back(s);
        p.push_back({{std::cos(0.5 * M_PI * s), std::sin(0.5 * M_PI * s)}});
    }
    const Curve2 c = interpolate_curve<2>(t, p);
    CHECK(c.knots().degree() == 3);
    for (size_t k = 0; k < t.size(); ++k) CHECK(distance(c.point(t[k]), p[k]) < 1e-12);
    double worst = 0;
    for (int k = 0; k <= 200; ++k) {
        const Vec2 q = c.point(k / 200.0);
        worst = std::max(worst, std::abs(norm(q) - 1));
    }
    CHECK(worst < 1e-5);
    CHECK_THROWS_AS(interpolate_curve<2>({0, 0.5, 0.5, 1}, {p[0], p[1], p[2], p[3]}), std::invalid_argument);
    CHECK_THROWS_AS(interpolate_curve<2>({0, 1}, {p[0], p[1]}), std::invalid_argument);
}

TEST_CASE("a plate entering a cylinder is cut on one curve that lies on both", "[smoke][nurbs]") {
    // The cylinder y^2 + z^2 = 1 along x, as a degree-1 x degree-2 rational patch
    // over the half with y > 0 (two quarter arcs).
    const double w = std::sqrt(0.5);
    std::vector<Vec3> poles;
    std::vector<double> weights;
    const Vec2 arc[5] = {{{0, -1}}, {{1, -1}}, {{1, 0}}, {{1, 1}}, {{0, 1}}};
    const double aw[5] = {1, w, 1, w, 1};
    for (double x : {-1.0, 3.0})
        for (int j = 0; j < 5; ++j) {
            poles.push_back({{x, arc[j][0], arc[j][1]}});
            weights.push_back(aw[j]);
        }
    const NurbsSurface cylinder(KnotVector(1, {0, 0, 1, 1}, 2, false), KnotVector(2, {0, 0, 0, 0.5, 0.5, 1, 1, 1}, 5, false),
                                poles, weights);
    // A tilted plate from y = 0.3 (inside) to y = 2 (outside), its chord along x.
    std::vector<Vec3> plate;
    for (double x : {0.0, 2.0})
        for (double y : {0.3, 2.0}) plate.push_back({{x, y, 0.2 * y - 0.1 * x}});
    const NurbsSurface s(KnotVector(1, {0, 0, 1, 1}, 2, false), KnotVector(1, {0, 0, 1, 1}, 2, false), plate);
    const auto inside = [](const Vec3& p) { return std::hypot(p[1], p[2]) - 1; };
    const ParamBox box{0, 1, 0, 1, false, false};
    const double tol = 1e-7;
    const SurfaceCut cut = cut_surface(s, inside, cylinder, box, tol);
    for (int k = 0; k <= 50; ++k) {
        const double t = k / 50.0;
        const Vec3 c = cut.curve.point(t);
        CHECK(std::abs(inside(c)) < tol);
        const Vec2 a = cut.on_surface.point(t), b = cut.on_body.point(t);
        CHECK(distance(s.point(a[0], a[1]), c) < tol);
        CHECK(distance(cylinder.point(b[0], b[1]), c) < tol);
        CHECK(a[0] == Approx(t).margin(1e-9));  // one parameter: t is the plate's u
    }
    CHECK(cut.v_start == Approx(cut.on_surface.point(0)[1]));
    CHECK(cut.v_end == Approx(cut.on_surface.point(1)[1]));

    // A plate that never leaves the body is refused with the reason.
    std::vector<Vec3> short_plate;
    for (double x : {0.0, 2.0})
        for (double y : {0.3, 0.6}) short_plate.push_back({{x, y, 0}});
    const NurbsSurface inner(KnotVector(1, {0, 0, 1, 1}, 2, false), KnotVector(1, {0, 0, 1, 1}, 2, false), short_plate);
    CHECK_THROWS_WITH(cut_surface(inner, inside, cylinder, box, tol), "its tip is not outside the body");
}
