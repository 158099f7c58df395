// Corner angles where two curves leave a vertex tangent (a cusp): the turn
// between opposite tangents has a sign that is noise, so the side is read
// from the pcurves a little way off. A spike of the face is near 0 degrees
// whichever way the loop runs and wherever the face lies.
#include "geom/corner_angles.h"
#include "geom/kernel_view.h"

#include "model_builder.h"
#include "model_io.h"
#include "static_nurbs.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace capmesh;
using namespace capmesh::nurbs;

namespace {

// The plane face between y = 0 and y = s x^2 / 25, x in [0, 10]: a cusp at
// the origin. s = +1 or -1 (the face above or below the x axis; the loop
// is counter-clockwise in uv either way). The top pcurve's middle control
// point sits 3e-8 below the axis, within the tolerance of 1e-7: its tangent
// at the tip then turns the "wrong" way by 6e-8, a reflex corner of 360
// degrees to a sign test, though the face is a spike there.
std::string cusp_model(double s) {
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const KnotVector quadratic(2, {0, 0, 0, 1, 1, 1}, 3, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, 0, 0}}, Vec3{{0, 4 * s, 0}}, Vec3{{10, 0, 0}}, Vec3{{10, 4 * s, 0}}});
    const Vec3 tip{{0, 0, 0}}, a{{10, 0, 0}}, b{{10, 4 * s, 0}};
    ModelBuilder builder;
    const int bottom = builder.edge(Curve3(linear, {tip, a}), "bottom");
    const int end = builder.edge(Curve3(linear, {a, b}), "end");
    const int top = builder.edge(Curve3(quadratic, {b, Vec3{{5, 0, 0}}, tip}), "top");
    builder.face(plane, s > 0 ? 1 : -1,
                 {{{bottom, 1, line_pcurve(Vec2{{0, 0}}, Vec2{{1, 0}}, 0, 1)},
                   {end, 1, line_pcurve(Vec2{{1, 0}}, Vec2{{1, 1}}, 0, 1)},
                   {top, 1, Curve2(quadratic, {Vec2{{1, 1}}, Vec2{{0.5, -3e-8}}, Vec2{{0, 0}}})}}},
                 "cusp");
    return write_model(builder.finish()).dump();
}

// A flat cusp, y = x^2 / 2500 (0.04 high at x = 10), whose bottom pcurve
// starts 2e-8 above the top one's end in uv (8e-8 in 3D, within the
// tolerance): 1e-3 of the parameter out, the top pcurve is 1e-8 off the
// axis, less than that gap.
std::string flat_cusp_with_gap() {
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const KnotVector quadratic(2, {0, 0, 0, 1, 1, 1}, 3, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, 0, 0}}, Vec3{{0, 4, 0}}, Vec3{{10, 0, 0}}, Vec3{{10, 4, 0}}});
    const Vec3 tip{{0, 0, 0}}, a{{10, 0, 0}}, b{{10, 0.04, 0}};
    ModelBuilder builder;
    const int bottom = builder.edge(Curve3(linear, {tip, a}), "bottom");
    const int end = builder.edge(Curve3(linear, {a, b}), "end");
    const int top = builder.edge(Curve3(quadratic, {b, Vec3{{5, 0, 0}}, tip}), "top");
    builder.face(plane, 1,
                 {{{bottom, 1, line_pcurve(Vec2{{0, 2e-8}}, Vec2{{1, 0}}, 0, 1)},
                   {end, 1, line_pcurve(Vec2{{1, 0}}, Vec2{{1, 0.01}}, 0, 1)},
                   {top, 1, Curve2(quadratic, {Vec2{{1, 0.01}}, Vec2{{0.5, 0}}, Vec2{{0, 0}}})}}},
                 "cusp");
    return write_model(builder.finish()).dump();
}

}  // namespace

TEST_CASE("a cusp whose pcurves end a tolerance apart in uv measures near 0 degrees", "[smoke][geom]") {
    const std::string text = flat_cusp_with_gap();
    const capmesh_kernel* kernel = nurbs::nurbs_kernel();
    capmesh_model* m = nullptr;
    REQUIRE(kernel->load_memory(text.data(), text.size(), "cusp", nullptr, &m) == CAPMESH_OK);
    {
        const KernelView k(*kernel, m);
        int tips = 0;
        for (const auto& c : geom::face_corners(k)) {
            const auto p = k.vertex_point(c.vertex);
            if (std::abs(p[0]) + std::abs(p[1]) > 1e-12) continue;
            ++tips;
            CHECK(c.angle_deg < 1);
        }
        CHECK(tips == 1);
    }
    kernel->release_model(m);
}

TEST_CASE("a cusp of a face measures near 0 degrees, above or below its axis", "[smoke][geom]") {
    for (double s : {1.0, -1.0}) {
        INFO("s = " << s);
        const std::string text = cusp_model(s);
        const capmesh_kernel* kernel = nurbs::nurbs_kernel();
        capmesh_model* m = nullptr;
        REQUIRE(kernel->load_memory(text.data(), text.size(), "cusp", nullptr, &m) == CAPMESH_OK);
        {
            const KernelView k(*kernel, m);
            int tips = 0;
            for (const auto& c : geom::face_corners(k)) {
                const auto p = k.vertex_point(c.vertex);
                if (std::abs(p[0]) + std::abs(p[1]) > 1e-12) continue;
                ++tips;
                CHECK(c.angle_deg < 1);
            }
            CHECK(tips == 1);
        }
        kernel->release_model(m);
    }
}
