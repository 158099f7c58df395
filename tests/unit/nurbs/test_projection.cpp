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
