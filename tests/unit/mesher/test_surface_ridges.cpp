// Ridges inside one face (mesher/surface_ridges.h): found from normals on a
// C0 crease and on a blade's sharp leading edge, not on a smooth bend, and
// kept as mesh edges so that no triangle straddles them.
#include "surface_ridges.h"

#include "geom/surface_facing.h"
#include "model_builder.h"
#include "model_io.h"
#include "primitives.h"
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

const KnotVector kLinear(1, {0, 0, 1, 1}, 2, false);

// A surface over y in [0, 4] whose section in (x, z) is the quadratic
// B-spline through `section` (5 poles) with interior knots `knots`.
std::string section_model(const std::vector<double>& knots, const Vec2 section[5]) {
    std::vector<Vec3> poles;
    for (int i = 0; i < 5; ++i)
        for (double y : {0.0, 4.0}) poles.push_back({{section[i][0], y, section[i][1]}});
    ModelBuilder builder;
    builder.patch_face(NurbsSurface(KnotVector(2, knots, 5, false), kLinear, poles), 1, "section");
    return write_model(builder.finish()).dump();
}

// A roof: two flat flanks meeting at x = 1 at a right angle, a C0 crease on
// the double knot u = 0.5 with no model edge there.
std::string roof() {
    const Vec2 s[5] = {{{0, 0}}, {{0.5, 0.5}}, {{1, 1}}, {{1.5, 0.5}}, {{2, 0}}};
    return section_model({0, 0, 0, 0.5, 0.5, 1, 1, 1}, s);
}

// The same poles with simple knots: a smooth arch whose radius of curvature
// is never under about 0.7.
std::string arch() {
    const Vec2 s[5] = {{{0, 0}}, {{0.5, 0.5}}, {{1, 1}}, {{1.5, 0.5}}, {{2, 0}}};
    return section_model({0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1}, s);
}

std::vector<RidgeChain> ridges_of(const std::string& text, double h) {
    const test::NurbsModel model(test::NurbsModel::Text{text});
    return find_surface_ridges(KernelView(model.k(), model.model()), 0, [h](const double*) { return h; });
}

SurfaceMesh mesh_text(const std::string& text, double h, bool ridges) {
    const test::NurbsModel model(test::NurbsModel::Text{text});
    MeshOptions o;
    o.sizes.h = h;
    o.ridges = ridges;
    return mesh_surface(KernelView(model.k(), model.model()), o);
}

}  // namespace

TEST_CASE("a C0 crease at a double knot is one ridge chain on the crease, points a size apart", "[smoke][mesher]") {
    const double h = 0.3;
    const auto chains = ridges_of(roof(), h);
    REQUIRE(chains.size() == 1);
    const RidgeChain& c = chains[0];
    REQUIRE(c.size() >= 10);
    double y_min = 1e300, y_max = -1e300;
    for (const RidgePoint& p : c) {
        CHECK(p.uv[0] == Approx(0.5).margin(1e-6));
        CHECK(p.xyz[0] == Approx(1).margin(1e-5));
        CHECK(p.xyz[2] == Approx(1).margin(1e-5));
        y_min = std::min(y_min, p.xyz[1]);
        y_max = std::max(y_max, p.xyz[1]);
    }
    // It runs to within a grid cell (half a size) of both ends.
    CHECK(y_min < 0.5 * h);
    CHECK(y_max > 4 - 0.5 * h);
    for (size_t i = 1; i < c.size(); ++i) {
        const double d = norm(sub(c[i].xyz, c[i - 1].xyz));
        CHECK(d > 0.7 * h);
        CHECK(d < 1.3 * h);
    }
}

TEST_CASE("a smooth bend whose radius is larger than the size is no ridge", "[smoke][mesher]") {
    CHECK(ridges_of(arch(), 0.3).empty());
    // A plane, a quadric or a torus is never searched.
    CHECK_FALSE(surface_may_have_ridges(CAPMESH_GEOM_PLANE));
    CHECK_FALSE(surface_may_have_ridges(CAPMESH_GEOM_TORUS));
    CHECK(surface_may_have_ridges(CAPMESH_GEOM_BSPLINE));
}

TEST_CASE("a crease inside a face gets mesh edges: every triangle lies on one flank", "[smoke][mesher]") {
    // At h = 0.3 the front alone lays triangles across the crease (x = 1).
    const auto straddling = [](const SurfaceMesh& m) {
        int n = 0;
        for (const auto& t : m.triangles) {
            bool left = false, right = false;
            for (int v : t) {
                const double x = m.nodes.p[static_cast<size_t>(v)][0];
                left = left || x < 1 - 1e-3;
                right = right || x > 1 + 1e-3;
            }
            n += left && right;
        }
        return n;
    };
    const SurfaceMesh with = mesh_text(roof(), 0.3, true), without = mesh_text(roof(), 0.3, false);
    REQUIRE(with.faces.size() == 1);
    REQUIRE(with.faces[0].ok);
    CHECK(with.faces[0].ridge_edges >= 10);
    CHECK(straddling(with) == 0);
    CHECK(straddling(without) > 0);
    CHECK(without.faces[0].ridge_edges == 0);
    // The sections at y = 0 and y = 4 are the face's boundary: their kink
    // (curve_kinks in edge_discretization.cpp) has a node, which the
    // ridge's triangles reach.
    int kink_nodes = 0;
    for (const auto& seg : with.segments)
        for (int v : seg) {
            const P3& p = with.nodes.p[static_cast<size_t>(v)];
            kink_nodes += (p[1] == Approx(0).margin(1e-9) || p[1] == Approx(4).margin(1e-9)) &&
                          p[0] == Approx(1).margin(1e-6) && p[2] == Approx(1).margin(1e-6);
        }
    CHECK(kink_nodes == 4);  // each of the two nodes ends two segments
}

TEST_CASE("a blade whose leading edge is far sharper than the size has no triangle against the surface", "[smoke][mesher]") {
    // Thickness 3.3 % of the chord: the leading edge's radius is about a
    // tenth of the size at 1/50 of the diagonal, and triangles across it
    // faced away from the surface (blade 0 of bench/blade_family.py).
    const nlohmann::json params = {{"thickness", 0.033}, {"twist_deg", 76}, {"chord", 0.42}, {"root_radius", 0.11}};
    const std::string text = write_model(make_primitive("blade", params)).dump();
    const test::NurbsModel model(test::NurbsModel::Text{text});
    const KernelView k(model.k(), model.model());
    const auto against = [&](const SurfaceMesh& m) {
        int n = 0;
        for (size_t t = 0; t < m.triangles.size(); ++t) {
            const auto& x = m.triangles[t];
            std::array<const double*, 3> uv{};
            for (int i = 0; i < 3; ++i) {
                const int v = x[static_cast<size_t>(i)];
                // Face nodes carry their uv; edge nodes are found by the kernel.
                uv[static_cast<size_t>(i)] = m.nodes.dim[static_cast<size_t>(v)] == CAPMESH_FACE ? &m.node_uv[2 * static_cast<size_t>(v)] : nullptr;
            }
            n += triangle_facing(k, m.triangle_face[t], m.nodes.p[static_cast<size_t>(x[0])], m.nodes.p[static_cast<size_t>(x[1])],
                                 m.nodes.p[static_cast<size_t>(x[2])], uv)
                     .facing == Facing::against;
        }
        return n;
    };
    MeshOptions o;
    o.sizes.h = k.diagonal() / 50;
    const SurfaceMesh with = mesh_surface(k, o);
    o.ridges = false;
    const SurfaceMesh without = mesh_surface(k, o);
    REQUIRE(with.faces.size() == 1);
    CHECK(with.faces[0].ridge_edges > 0);
    CHECK(against(with) == 0);
    // Without ridges the front's mesh keeps a triangle against the surface
    // (splitting its free edges cannot make it follow the edge), so the face
    // is built again from the refined parametric mesh; with them it is
    // built once.
    CHECK(with.faces[0].rebuilt.empty());
    CHECK(!without.faces[0].rebuilt.empty());
}
