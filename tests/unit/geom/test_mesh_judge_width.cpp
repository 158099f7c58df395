// The judge's "forced by width": a needle face narrower than half the
// minimum size forces slivers all along it, also where its two long edges
// share the apex vertex (a three-sided needle has no other pair), but not
// merely near the corner of a face that is wide elsewhere.
#include "geom/mesh_judge.h"

#include "model_builder.h"
#include "model_io.h"
#include "static_nurbs.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace capmesh;
using namespace capmesh::nurbs;

namespace {

// The plane triangle A (0,0), B (10, -w/2), C (10, w/2), meshed with one
// node on each long edge at x = 5: three triangles, two of them slivers.
struct Needle {
    std::string model;
    geom::MeshSoup soup;
};

Needle needle(double w) {
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const NurbsSurface plane(linear, linear,
                             {Vec3{{0, -w, 0}}, Vec3{{0, w, 0}}, Vec3{{10, -w, 0}}, Vec3{{10, w, 0}}});
    const Vec3 a{{0, 0, 0}}, b{{10, -w / 2, 0}}, c{{10, w / 2, 0}};
    ModelBuilder builder;
    const int ab = builder.edge(Curve3(linear, {a, b}), "ab");
    const int bc = builder.edge(Curve3(linear, {b, c}), "bc");
    const int ca = builder.edge(Curve3(linear, {c, a}), "ca");
    builder.face(plane, 1,
                 {{{ab, 1, line_pcurve(Vec2{{0, 0.5}}, Vec2{{1, 0.25}}, 0, 1)},
                   {bc, 1, line_pcurve(Vec2{{1, 0.25}}, Vec2{{1, 0.75}}, 0, 1)},
                   {ca, 1, line_pcurve(Vec2{{1, 0.75}}, Vec2{{0, 0.5}}, 0, 1)}}},
                 "needle");
    Needle n;
    n.model = write_model(builder.finish()).dump();
    n.soup.points = {{0, 0, 0}, {10, -w / 2, 0}, {10, w / 2, 0}, {5, -w / 4, 0}, {5, w / 4, 0}};
    n.soup.triangles = {{0, 3, 4}, {3, 1, 2}, {3, 2, 4}};
    n.soup.face = {0, 0, 0};
    return n;
}

geom::Judgement judge(const Needle& n, double min_size) {
    const capmesh_kernel* kernel = nurbs::nurbs_kernel();
    capmesh_model* m = nullptr;
    REQUIRE(kernel->load_memory(n.model.data(), n.model.size(), "needle", nullptr, &m) == CAPMESH_OK);
    geom::Judgement j;
    {
        const KernelView k(*kernel, m);
        geom::JudgeOptions o;
        o.size = 5;
        o.min_size = min_size;
        j = geom::judge_mesh(n.soup, k, o);
    }
    kernel->release_model(m);
    return j;
}

}  // namespace

TEST_CASE("slivers along a needle face narrower than half the minimum size are forced", "[smoke][geom]") {
    const Needle n = needle(0.2);  // 0.1 wide at the middle nodes, 10 long
    const auto narrow = judge(n, 1);
    CHECK(narrow.small_angle == 3);
    CHECK(narrow.small_forced_by_corners + narrow.small_forced_by_width == 3);
    CHECK(narrow.small_forced_by_width >= 2);
    // With a minimum size the face is as wide as, it forces nothing but its apex.
    const auto wide = judge(n, 0.1);
    CHECK(wide.small_forced_by_width == 0);
    CHECK(wide.small_angle - wide.small_forced_by_corners == 2);
}
