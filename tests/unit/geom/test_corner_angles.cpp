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

#include <vector>

using namespace capmesh;
using namespace capmesh::nurbs;

namespace {

// The plane face between y = 0 and y = s rise x^2 / 25, x in [0, 10]: a
// cusp at the origin. s = +1 or -1 (the face above or below the x axis; the
// loop is counter-clockwise in uv either way). The top pcurve's middle
// control point sits `dip` below the axis (3e-8, within the tolerance of
// 1e-7: its tangent at the tip then turns the "wrong" way by 6e-8, a reflex
// corner of 360 degrees to a sign test, though the face is a spike there).
// The bottom pcurve starts `gap` above the top one's end in uv, as a file's
// pcurves may end apart within its tolerance.
std::string cusp_model(double s, double rise = 1, double dip = 3e-8, double gap = 0) {
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const KnotVector quadratic(2, {0, 0, 0, 1, 1, 1}, 3, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, 0, 0}}, Vec3{{0, 4 * s, 0}}, Vec3{{10, 0, 0}}, Vec3{{10, 4 * s, 0}}});
    const Vec3 tip{{0, 0, 0}}, a{{10, 0, 0}}, b{{10, 4 * s * rise, 0}};
    ModelBuilder builder;
    const int bottom = builder.edge(Curve3(linear, {tip, a}), "bottom");
    const int end = builder.edge(Curve3(linear, {a, b}), "end");
    const int top = builder.edge(Curve3(quadratic, {b, Vec3{{5, 0, 0}}, tip}), "top");
    builder.face(plane, s > 0 ? 1 : -1,
                 {{{bottom, 1, line_pcurve(Vec2{{0, gap}}, Vec2{{1, 0}}, 0, 1)},
                   {end, 1, line_pcurve(Vec2{{1, 0}}, Vec2{{1, rise}}, 0, 1)},
                   {top, 1, Curve2(quadratic, {Vec2{{1, rise}}, Vec2{{0.5, -dip}}, Vec2{{0, 0}}})}}},
                 "cusp");
    return write_model(builder.finish()).dump();
}

// The corner angles a model's faces have at the origin.
std::vector<double> angles_at_origin(const std::string& text) {
    const test::NurbsModel model(test::NurbsModel::Text{text});
    const KernelView k(model.k(), model.model());
    std::vector<double> out;
    for (const auto& c : geom::face_corners(k)) {
        const auto p = k.vertex_point(c.vertex);
        if (std::abs(p[0]) + std::abs(p[1]) <= 1e-12) out.push_back(c.angle_deg);
    }
    return out;
}

}  // namespace

TEST_CASE("a cusp whose pcurves end a tolerance apart in uv measures near 0 degrees", "[smoke][geom]") {
    // A flat cusp (0.04 high at x = 10) whose pcurves end 2e-8 apart (8e-8
    // in 3D): 1e-3 of the parameter out, the top pcurve is 1e-8 off the
    // axis, less than that gap.
    const auto tip = angles_at_origin(cusp_model(1, 0.01, 0, 2e-8));
    REQUIRE(tip.size() == 1);
    CHECK(tip[0] < 1);
}

TEST_CASE("a cusp of a face measures near 0 degrees, above or below its axis", "[smoke][geom]") {
    for (double s : {1.0, -1.0}) {
        INFO("s = " << s);
        const auto tip = angles_at_origin(cusp_model(s));
        REQUIRE(tip.size() == 1);
        CHECK(tip[0] < 1);
    }
}
