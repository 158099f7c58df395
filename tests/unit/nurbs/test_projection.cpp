#include "nurbs_test_util.h"

#include <catch2/catch.hpp>

using namespace capmesh::nurbs;
using namespace capmesh::nurbs::test;

namespace {

ParamBox box_of(const Face& f) {
    ParamBox b = f.box;
    b.closed_u = f.closed_u;
    b.closed_v = f.closed_v;
    return b;
}

// Parameters across [0, 1], crowded at both ends where poles and apexes sit.
const double kT[] = {0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.05, 0.3, 0.5, 0.71, 0.999, 1 - 1e-6, 1 - 1e-9, 1.0};

}  // namespace

TEST_CASE("projection round-trips on every primitive, at and next to poles and apexes", "[smoke][nurbs]") {
    size_t checked = 0;
    for (const auto& info : primitive_catalog()) {
        const Model m = primitive(info.kind);
        for (const Face& f : m.faces) {
            const ParamBox box = box_of(f);
            for (double a : kT)
                for (double b : kT) {
                    const double u = box.u0 + a * (box.u1 - box.u0), v = box.v0 + b * (box.v1 - box.v0);
                    const Vec3 p = f.surface.point(u, v);
                    const double seed[2] = {std::min(box.u1, u + 0.01 * (box.u1 - box.u0)),
                                            std::max(box.v0, v - 0.01 * (box.v1 - box.v0))};
                    for (const double* s : {static_cast<const double*>(nullptr), static_cast<const double*>(seed)}) {
                        const SurfaceProjection r = project_to_surface(f.surface, p, s, box);
                        INFO(info.kind << " face '" << f.name << "' uv (" << u << ", " << v << ")"
                                       << (s ? " seeded" : " unseeded"));
                        CHECK(r.u >= box.u0);
                        CHECK(r.u <= box.u1);
                        CHECK(r.v >= box.v0);
                        CHECK(r.v <= box.v1);
                        CHECK(distance(f.surface.point(r.u, r.v), p) < 1e-9);
                        ++checked;
                    }
                }
        }
    }
    CHECK(checked > 4000);
}

TEST_CASE("projection of points off the surface finds the closest point", "[smoke][nurbs]") {
    const double R = 1.5;
    const Model m = primitive("sphere", {{"radius", R}});
    const Face& f = m.faces[0];
    const ParamBox box = box_of(f);
    for (const Vec3 q : {Vec3{{3, 1, -2}}, Vec3{{0, 0, 4}}, Vec3{{0, 0, -0.2}}, Vec3{{1e-7, 0, 2}}, Vec3{{-2, 0.0, 0.1}}}) {
        const SurfaceProjection r = project_to_surface(f.surface, q, nullptr, box);
        CHECK(r.distance == Approx(std::abs(norm(q) - R)).epsilon(1e-9));
        CHECK(distance(r.p, q * (R / norm(q))) < 1e-8);
    }
    // Above the apex of a cone, off the surface: the apex itself is closest.
    const Model cone = primitive("cone", {{"radius", 1}, {"height", 1}});
    const SurfaceProjection r = project_to_surface(cone.faces[0].surface, {{0, 0, 1.5}}, nullptr, box_of(cone.faces[0]));
    CHECK(distance(r.p, Vec3{{0, 0, 1}}) < 1e-9);
}

TEST_CASE("a seeded projection on the seam returns the seed's side", "[smoke][nurbs]") {
    const Model m = primitive("cylinder");
    const Face& f = m.faces[0];
    const ParamBox box = box_of(f);
    const Vec3 on_seam = f.surface.point(0.0, 0.5);
    const double near_end[2] = {0.98, 0.5}, near_start[2] = {0.02, 0.5};
    CHECK(project_to_surface(f.surface, on_seam, near_end, box).u == Approx(1.0));
    CHECK(project_to_surface(f.surface, on_seam, near_start, box).u == Approx(0.0).margin(1e-12));
}

TEST_CASE("a projection near the seed keeps the seed's sheet; the global one takes the closest", "[smoke][nurbs]") {
    // A hairpin: one sheet at z = 0.1, one at z = -0.1 over x in [0, 1],
    // joined by a bend at x = -1; extruded along y.
    const KnotVector ku(2, {0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1}, 6, false), kv(1, {0, 0, 1, 1}, 2, false);
    std::vector<Vec3> poles;
    for (const Vec3& p : {Vec3{{1, 0, 0.1}}, Vec3{{0, 0, 0.1}}, Vec3{{-1, 0, 0.1}}, Vec3{{-1, 0, -0.1}},
                          Vec3{{0, 0, -0.1}}, Vec3{{1, 0, -0.1}}})
        for (double y : {0.0, 1.0}) poles.push_back(Vec3{{p[0], y, p[2]}});
    const NurbsSurface s(ku, kv, poles);
    const ParamBox box{0, 1, 0, 1};
    const Vec3 q{{0.5, 0.5, 0.03}};  // 0.07 below the upper sheet, 0.13 above the lower one
    const double on_lower[2] = {0.95, 0.5};
    const SurfaceProjection local = project_near_seed(s, q, on_lower, box);
    CHECK(local.p[2] == Approx(-0.1).margin(1e-9));
    CHECK(local.distance == Approx(0.13).margin(1e-9));
    const SurfaceProjection global = project_to_surface(s, q, on_lower, box);
    CHECK(global.p[2] == Approx(0.1).margin(1e-9));
    CHECK(global.distance == Approx(0.07).margin(1e-9));
    // Where the descent from the seed ends on the box's side, the answer is
    // the global one: past the free end x = 1 of the lower sheet.
    const Vec3 beyond{{1.5, 0.5, 0.09}};
    const SurfaceProjection edge = project_near_seed(s, beyond, on_lower, box);
    CHECK(edge.distance == Approx(project_to_surface(s, beyond, nullptr, box).distance).epsilon(1e-12));
    CHECK(edge.p[2] == Approx(0.1).margin(1e-9));
}

TEST_CASE("edge projection stays in the edge range", "[smoke][nurbs]") {
    const Model m = primitive("octant");
    for (const Edge& e : m.edges) {
        if (!e.curve) continue;
        for (double s : {0.0, 0.25, 0.5, 1.0}) {
            const double t = e.t0 + s * (e.t1 - e.t0);
            const Vec3 p = e.curve->point(t);
            const CurveProjection r = project_to_curve(*e.curve, p, nullptr, e.t0, e.t1);
            CHECK(r.t >= e.t0);
            CHECK(r.t <= e.t1);
            CHECK(r.distance < 1e-9);
        }
    }
}
