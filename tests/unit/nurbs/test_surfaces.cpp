#include "nurbs_test_util.h"

#include <catch2/catch.hpp>

using namespace capmesh::nurbs;
using namespace capmesh::nurbs::test;

namespace {

// Derivatives of a surface against central finite differences.
void check_derivatives(const NurbsSurface& s, double u, double v) {
    const double h = 1e-6;
    const SurfaceDerivatives d = s.evaluate(u, v, 2);
    const Vec3 fu = central([&](double x) { return s.point(x, v); }, u, h);
    const Vec3 fv = central([&](double x) { return s.point(u, x); }, v, h);
    const Vec3 fuu = central([&](double x) { return s.evaluate(x, v, 1).du; }, u, h);
    const Vec3 fvv = central([&](double x) { return s.evaluate(u, x, 1).dv; }, v, h);
    const Vec3 fuv = central([&](double x) { return s.evaluate(u, x, 1).du; }, v, h);
    INFO("u = " << u << ", v = " << v);
    CHECK(max_abs(d.du - fu) < 1e-6 * (1 + max_abs(d.du)));
    CHECK(max_abs(d.dv - fv) < 1e-6 * (1 + max_abs(d.dv)));
    CHECK(max_abs(d.duu - fuu) < 1e-5 * (1 + max_abs(d.duu)));
    CHECK(max_abs(d.dvv - fvv) < 1e-5 * (1 + max_abs(d.dvv)));
    CHECK(max_abs(d.duv - fuv) < 1e-5 * (1 + max_abs(d.duv)));
}

// Parameters away from the knots, where central differences are valid.
const double kU[] = {0.07, 0.31, 0.62, 0.93};
const double kV[] = {0.11, 0.37, 0.64, 0.88};

}  // namespace

TEST_CASE("sphere: points, tangents, normals and curvature against the closed form", "[smoke][nurbs]") {
    const double R = 1.7;
    const Model m = primitive("sphere", {{"radius", R}});
    const Face& f = m.faces[0];
    for (double u : kU)
        for (double v : kV) {
            const SurfaceDerivatives d = f.surface.evaluate(u, v, 2);
            CHECK(norm(d.p) == Approx(R).epsilon(1e-13));
            CHECK(dot(d.du, d.p) == Approx(0).margin(1e-12));
            CHECK(dot(d.dv, d.p) == Approx(0).margin(1e-12));
            // Outward: du x dv (with the face sense) points along p.
            CHECK(dot(normalized(cross(d.du, d.dv)) * f.sense, d.p / R) == Approx(1).epsilon(1e-12));
            const PrincipalCurvatures k = principal_curvatures(d);
            REQUIRE(k.valid);
            CHECK(k.k1 == Approx(1 / R).epsilon(1e-9));
            CHECK(k.k2 == Approx(1 / R).epsilon(1e-9));
            check_derivatives(f.surface, u, v);
        }
    // Both pole rows are collapsed: derivatives along u vanish there.
    CHECK(norm(f.surface.evaluate(0.3, 0.0, 1).du) < 1e-14);
    CHECK(norm(f.surface.evaluate(0.3, 1.0, 1).du) < 1e-14);
}

TEST_CASE("cone: points, normals and curvature against the closed form", "[smoke][nurbs]") {
    const double r = 1.2, h = 2.5;
    const Model m = primitive("cone", {{"radius", r}, {"height", h}});
    const Face& f = m.faces[0];
    for (double u : kU)
        for (double v : kV) {
            const SurfaceDerivatives d = f.surface.evaluate(u, v, 2);
            const double rho = std::hypot(d.p[0], d.p[1]);
            CHECK(rho == Approx(r * (1 - d.p[2] / h)).epsilon(1e-12));
            const Vec3 expected = normalized(Vec3{{h * d.p[0] / rho, h * d.p[1] / rho, r}});
            CHECK(dot(normalized(cross(d.du, d.dv)) * f.sense, expected) == Approx(1).epsilon(1e-12));
            const PrincipalCurvatures k = principal_curvatures(d);
            REQUIRE(k.valid);
            CHECK(k.k1 == Approx(h / (rho * std::hypot(h, r))).epsilon(1e-8));
            CHECK(k.k2 == Approx(0).margin(1e-8));
            check_derivatives(f.surface, u, v);
        }
    // The apex row: du vanishes, the tangent plane is incomplete.
    const SurfaceDerivatives apex = f.surface.evaluate(0.4, 1.0, 1);
    CHECK(norm(apex.du) < 1e-14);
    CHECK(norm(apex.p - Vec3{{0, 0, h}}) < 1e-14);
}

TEST_CASE("torus: points and curvature against the closed form", "[smoke][nurbs]") {
    const double R = 2, r = 0.5;
    const Model m = primitive("torus", {{"major_radius", R}, {"minor_radius", r}});
    const Face& f = m.faces[0];
    for (double u : kU)
        for (double v : kV) {
            const SurfaceDerivatives d = f.surface.evaluate(u, v, 2);
            const double rho = std::hypot(d.p[0], d.p[1]);
            CHECK(std::hypot(rho - R, d.p[2]) == Approx(r).epsilon(1e-12));
            const Vec3 tube_centre{{R * d.p[0] / rho, R * d.p[1] / rho, 0}};
            CHECK(dot(normalized(cross(d.du, d.dv)) * f.sense, (d.p - tube_centre) / r) == Approx(1).epsilon(1e-12));
            const PrincipalCurvatures k = principal_curvatures(d);
            REQUIRE(k.valid);
            const double k_tube = 1 / r, k_ring = (rho - R) / (r * rho);
            CHECK(k.k1 == Approx(std::max(k_tube, k_ring)).epsilon(1e-8));
            CHECK(k.k2 == Approx(std::min(k_tube, k_ring)).margin(1e-8));
            check_derivatives(f.surface, u, v);
        }
}

TEST_CASE("every primitive's surfaces have derivatives that match finite differences", "[nurbs]") {
    for (const auto& info : primitive_catalog()) {
        const Model m = primitive(info.kind);
        for (const Face& f : m.faces)
            for (double u : kU)
                for (double v : kV) {
                    INFO(info.kind << " face " << f.name);
                    check_derivatives(f.surface, f.surface.u_knots().start() + u * f.surface.u_knots().period(),
                                      f.surface.v_knots().start() + v * f.surface.v_knots().period());
                }
    }
}
