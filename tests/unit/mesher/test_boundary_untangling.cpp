// Edge meshes made conforming with the faces' parametric planes
// (mesher/boundary_untangling.h): a curved strip narrower than its chords'
// sagitta, whose two sides are split differently, is still meshed.
#include "geom/quality.h"
#include "model_builder.h"
#include "model_io.h"
#include "afront/afront.h"

#include "static_nurbs.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

using namespace capmesh;
using namespace capmesh::mesher;
using namespace capmesh::geom;

TEST_CASE("a strip narrower than its chords' sagitta is meshed: the crossing chords are split", "[smoke][mesher]") {
    using namespace capmesh::nurbs;
    // Between the parabola y = -0.06 x (10 - x) and the same 0.04 higher,
    // x in [0, 10]. The upper side is two edges split at x = 3, the lower
    // one edge: at h = 10, without gradation (so no feature sizes), the lower
    // chord to (5, -1.5) passes 0.3 below the upper chord from (3, -1.22).
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const KnotVector quadratic(2, {0, 0, 0, 1, 1, 1}, 3, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, -2, 0}}, Vec3{{0, 1, 0}}, Vec3{{10, -2, 0}}, Vec3{{10, 1, 0}}});
    auto uv = [](const Vec3& p) { return Vec2{{p[0] / 10, (p[1] + 2) / 3}}; };
    const Vec3 a{{0, 0, 0}}, b{{10, 0, 0}}, c{{10, 0.04, 0}}, split{{3, -1.22, 0}}, d{{0, 0.04, 0}};
    const Vec3 lower_control{{5, -3, 0}}, far_control{{6.5, -2.06, 0}}, near_control{{1.5, -0.86, 0}};
    ModelBuilder builder;
    const int lower = builder.edge(Curve3(quadratic, {a, lower_control, b}), "lower");
    const int right = builder.edge(Curve3(linear, {b, c}), "right");
    const int far = builder.edge(Curve3(quadratic, {c, far_control, split}), "upper far");
    const int near = builder.edge(Curve3(quadratic, {split, near_control, d}), "upper near");
    const int left = builder.edge(Curve3(linear, {d, a}), "left");
    builder.face(plane, 1,
                 {{{lower, 1, Curve2(quadratic, {uv(a), uv(lower_control), uv(b)})},
                   {right, 1, line_pcurve(uv(b), uv(c), 0, 1)},
                   {far, 1, Curve2(quadratic, {uv(c), uv(far_control), uv(split)})},
                   {near, 1, Curve2(quadratic, {uv(split), uv(near_control), uv(d)})},
                   {left, 1, line_pcurve(uv(d), uv(a), 0, 1)}}},
                 "strip");
    const std::string text = write_model(builder.finish()).dump();
    const test::NurbsModel model(test::NurbsModel::Text{text});
    {
        MeshOptions o;
        o.sizes.h = 10;
        o.sizes.gradation = 1;
        o.slide_edge_nodes = false;
        const SurfaceMesh mesh = mesh_surface(KernelView(model.k(), model.model()), o);
        REQUIRE(mesh.faces.size() == 1);
        INFO(mesh.faces[0].error);
        CHECK(mesh.faces[0].ok);
        // The strip's area is 0.04 x 10; its chords, a few per side, cut
        // some of it off, and a fold would count some twice.
        double area = 0;
        for (const auto& t : mesh.triangles) {
            const P3 &p = mesh.nodes.p[static_cast<size_t>(t[0])], &q = mesh.nodes.p[static_cast<size_t>(t[1])],
                     &r = mesh.nodes.p[static_cast<size_t>(t[2])];
            area += 0.5 * norm(cross(sub(q, p), sub(r, p)));
        }
        CHECK(area == Approx(0.4).epsilon(0.3));
    }
}
