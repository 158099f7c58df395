// Sizes from the model's boundary (mesher/feature_size.h), seen in the mesh:
// a face narrower than the size between two of its curves, and a corner
// sharper than the smallest angle whose chords meet at less than it.
#include "geom/corner_angles.h"
#include "geom/quality.h"
#include "model_builder.h"
#include "model_io.h"
#include "afront/afront.h"

#include "static_nurbs.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace capmesh;
using namespace capmesh::mesher;
using namespace capmesh::geom;

namespace {

using namespace capmesh::nurbs;

// A plane face of the square [0, 10] x [-5, 5] of the plane z = 0.
const KnotVector kLinear(1, {0, 0, 1, 1}, 2, false);
const KnotVector kQuadratic(2, {0, 0, 0, 1, 1, 1}, 3, false);
NurbsSurface plane() {
    return NurbsSurface(kLinear, kLinear, {Vec3{{0, -5, 0}}, Vec3{{0, 5, 0}}, Vec3{{10, -5, 0}}, Vec3{{10, 5, 0}}});
}
Vec2 uv(const Vec3& p) { return Vec2{{p[0] / 10, (p[1] + 5) / 10}}; }

SurfaceMesh mesh_model(const std::string& text, double h) {
    const test::NurbsModel model(test::NurbsModel::Text{text});
    MeshOptions o;
    o.sizes.h = h;
    o.slide_edge_nodes = false;  // the edges as discretized
    return mesh_surface(KernelView(model.k(), model.model()), o);
}

P3 at(const SurfaceMesh& mesh, int n) { return mesh.nodes.p[static_cast<size_t>(n)]; }

}  // namespace

TEST_CASE("a vertex that nearly touches a straight edge between its samples sizes the neck by its width", "[smoke][mesher]") {
    // Two lobes joined by a neck 0.02 wide: the vertex (5.375, 0.02) dips
    // towards the bottom edge y = 0, which is sampled every 0.25 at h = 1;
    // the nearest samples are 0.127 from the vertex, the edge itself 0.02.
    const Vec3 a{{0, 0, 0}}, b{{10, 0, 0}}, c{{10, 1, 0}}, dip{{5.375, 0.02, 0}}, d{{0, 1, 0}};
    ModelBuilder builder;
    std::vector<ModelBuilder::Use> loop;
    const Vec3 corners[] = {a, b, c, dip, d};
    for (int i = 0; i < 5; ++i) {
        const Vec3 &p = corners[i], &q = corners[(i + 1) % 5];
        const int e = builder.edge(Curve3(kLinear, {p, q}), "side" + std::to_string(i));
        loop.push_back({e, 1, line_pcurve(uv(p), uv(q), 0, 1)});
    }
    builder.face(plane(), 1, {loop}, "neck");
    const SurfaceMesh mesh = mesh_model(write_model(builder.finish()).dump(), 1);
    REQUIRE(mesh.faces.size() == 1);
    REQUIRE(mesh.faces[0].ok);
    // The bottom edge's segment under the vertex is about the neck's
    // equilateral side (0.023), not the samples' distance (0.15).
    double under = 1e300;
    for (size_t s = 0; s < mesh.segments.size(); ++s) {
        const P3 p = at(mesh, mesh.segments[s][0]), q = at(mesh, mesh.segments[s][1]);
        if (std::abs(p[1]) > 1e-12 || std::abs(q[1]) > 1e-12) continue;
        if (std::min(p[0], q[0]) <= dip[0] + 0.05 && std::max(p[0], q[0]) >= dip[0] - 0.05)
            under = std::min(under, std::abs(p[0] - q[0]));
    }
    CHECK(under < 0.06);
    // No corner of this face is sharp, and no triangle gets under 10 degrees.
    double smallest = 180;
    for (const auto& t : mesh.triangles) smallest = std::min(smallest, min_angle_deg(at(mesh, t[0]), at(mesh, t[1]), at(mesh, t[2])));
    CHECK(smallest >= kSmallAngleDeg);
}

TEST_CASE("a sharp corner whose curves bend towards each other gets an apex triangle as wide as the corner", "[smoke][mesher]") {
    // The trailing edge of a thin airfoil: two parabolic arcs leave the
    // apex (0, 0) at +-4 degrees and bend towards each other, 0.2 apart at
    // x = 10, closed by a straight end. At h = 4 the chords from the apex to
    // its first nodes met at 6.6 degrees, under the 8 degree corner.
    const double slope = std::tan(4 * M_PI / 180);
    const Vec3 apex{{0, 0, 0}}, top_end{{10, 0.1, 0}}, bottom_end{{10, -0.1, 0}};
    const Vec3 top_control{{5, 5 * slope, 0}}, bottom_control{{5, -5 * slope, 0}};
    ModelBuilder builder;
    const int bottom = builder.edge(Curve3(kQuadratic, {apex, bottom_control, bottom_end}), "bottom");
    const int end = builder.edge(Curve3(kLinear, {bottom_end, top_end}), "end");
    const int top = builder.edge(Curve3(kQuadratic, {top_end, top_control, apex}), "top");
    builder.face(plane(), 1,
                 {{{bottom, 1, Curve2(kQuadratic, {uv(apex), uv(bottom_control), uv(bottom_end)})},
                   {end, 1, line_pcurve(uv(bottom_end), uv(top_end), 0, 1)},
                   {top, 1, Curve2(kQuadratic, {uv(top_end), uv(top_control), uv(apex)})}}},
                 "trailing edge");
    const std::string text = write_model(builder.finish()).dump();
    const SurfaceMesh mesh = mesh_model(text, 4);
    REQUIRE(mesh.faces.size() == 1);
    REQUIRE(mesh.faces[0].ok);
    double corner = 0;
    {
        const test::NurbsModel model(test::NurbsModel::Text{text});
        for (const FaceCorner& c : face_corners(KernelView(model.k(), model.model())))
            if (c.edge_out == bottom) corner = c.angle_deg;
    }
    REQUIRE(corner == Approx(8).margin(0.01));
    // The apex's triangle: its angle there within the verdict's slack of the corner.
    int at_apex = 0;
    for (const auto& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) {
            if (norm(at(mesh, t[static_cast<size_t>(i)])) > 1e-12) continue;
            ++at_apex;
            const double angle = angle_at(at(mesh, t[static_cast<size_t>(i)]), at(mesh, t[static_cast<size_t>((i + 1) % 3)]),
                                          at(mesh, t[static_cast<size_t>((i + 2) % 3)]));
            CHECK(angle >= corner - kForcedCornerSlackDeg);
        }
    CHECK(at_apex == 1);
}
