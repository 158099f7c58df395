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

namespace {

// The plane square [0, 10]^2 with a triangular hole whose corner A = (5, 0)
// lies on the bottom edge: the two loops touch at A's vertex.
std::string touching_hole_model() {
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, 0, 0}}, Vec3{{0, 10, 0}}, Vec3{{10, 0, 0}}, Vec3{{10, 10, 0}}});
    auto p = [](double x, double y) { return Vec3{{x, y, 0}}; };
    auto uv = [](double x, double y) { return Vec2{{x / 10, y / 10}}; };
    ModelBuilder b;
    auto side = [&](double x0, double y0, double x1, double y1, const char* name) {
        return ModelBuilder::Use{b.edge(Curve3(linear, {p(x0, y0), p(x1, y1)}), name), 1,
                                 line_pcurve(uv(x0, y0), uv(x1, y1), 0, 1)};
    };
    // Outer loop counter-clockwise; the hole's clockwise (the face on the left).
    std::vector<ModelBuilder::Use> outer = {side(0, 0, 5, 0, "bottom_left"), side(5, 0, 10, 0, "bottom_right"),
                                            side(10, 0, 10, 10, "right"), side(10, 10, 0, 10, "top"),
                                            side(0, 10, 0, 0, "left")};
    std::vector<ModelBuilder::Use> hole = {side(5, 0, 4, 3, "hole_left"), side(4, 3, 6, 3, "hole_top"),
                                           side(6, 3, 5, 0, "hole_right")};
    b.face(plane, 1, {outer, hole}, "square");
    return write_model(b.finish()).dump();
}

}  // namespace

TEST_CASE("where a hole touches the outer loop, each wedge between them is a corner", "[smoke][geom]") {
    // Measured within their loops, the corners at A are 180 degrees (the
    // outer loop runs straight through) and 323 (the hole's); the face
    // there is two wedges of atan(3) = 71.57 degrees, each between an
    // edge of the outer loop and one of the hole.
    const test::NurbsModel model(test::NurbsModel::Text{touching_hole_model()});
    const KernelView k(model.k(), model.model());
    auto named = [&](int e) { return k.name(CAPMESH_EDGE, e); };
    std::vector<std::pair<std::string, std::string>> wedges;
    int elsewhere = 0;
    for (const auto& c : geom::face_corners(k)) {
        const auto q = k.vertex_point(c.vertex);
        if (std::abs(q[0] - 5) + std::abs(q[1]) > 1e-12) {
            ++elsewhere;
            continue;
        }
        CHECK(c.angle_deg == Approx(std::atan(3.0) * 180 / std::acos(-1.0)).epsilon(1e-9));
        wedges.push_back({named(c.edge_out), named(c.edge_in)});
    }
    std::sort(wedges.begin(), wedges.end());
    CHECK(wedges == std::vector<std::pair<std::string, std::string>>{{"bottom_right", "hole_right"}, {"hole_left", "bottom_left"}});
    CHECK(elsewhere == 6);  // the square's four corners and the hole's other two
}
