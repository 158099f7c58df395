#include "geom/corner_angles.h"
#include "model_builder.h"
#include "model_io.h"
#include "geom/quality.h"
#include "afront/afront.h"

#include "mesh_topology.h"
#include "static_nurbs.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

using namespace capmesh;
using namespace capmesh::mesher;
using namespace capmesh::geom;
namespace fs = std::filesystem;

namespace {

// Meshes a model given as the NURBS kernel's JSON text.
SurfaceMesh mesh_nurbs_text(const std::string& text, const MeshOptions& o) {
    const capmesh_kernel* kernel = capmesh::nurbs::nurbs_kernel();
    capmesh_model* m = nullptr;
    REQUIRE(kernel->load_memory(text.data(), text.size(), "model", nullptr, &m) == CAPMESH_OK);
    SurfaceMesh mesh;
    {
        const KernelView k(*kernel, m);
        mesh = mesh_surface(k, o);
    }
    kernel->release_model(m);
    return mesh;
}

// The corners of the mesh's triangles under 10 degrees.
std::vector<std::array<P3, 3>> small_triangles(const SurfaceMesh& mesh) {
    std::vector<std::array<P3, 3>> out;
    for (const auto& t : mesh.triangles) {
        std::array<P3, 3> p;
        for (int i = 0; i < 3; ++i) p[static_cast<size_t>(i)] = mesh.nodes.p[static_cast<size_t>(t[static_cast<size_t>(i)])];
        if (min_angle_deg(p[0], p[1], p[2]) < 10) out.push_back(p);
    }
    return out;
}

}  // namespace

TEST_CASE("the mesh does not depend on the number of threads", "[smoke][mesher][threads]") {
    auto model = test::load_example("fighter");
    const KernelView k(model->k(), model->model());
    MeshOptions one;
    one.sizes.h = 0.4;
    MeshOptions three = one;
    three.threads = 3;
    const SurfaceMesh a = mesh_surface(k, one), b = mesh_surface(k, three);
    REQUIRE(a.triangles.size() > 500);
    CHECK(a.triangles == b.triangles);
    CHECK(a.triangle_face == b.triangle_face);
    CHECK(a.nodes.p == b.nodes.p);
    CHECK(a.segments == b.segments);
    for (const auto& f : a.faces) CHECK(f.ok);
}

TEST_CASE("the fighter's wing tips, shared by both skins, give a manifold mesh with their corners measured", "[mesher][singular]") {
    auto model = test::load_example("fighter");
    const KernelView k(model->k(), model->model());
    // Each wing tip is a corner across a collapsed side, between the leading
    // and the trailing edge, which both skins of the wing share. The tips
    // are rounded in plan: the edges close on them at 130-136 degrees.
    std::map<std::array<int, 3>, int> skins;
    int tips = 0;
    for (const FaceCorner& c : face_corners(k)) {
        if (!c.across_collapsed_side) continue;
        ++tips;
        CHECK(c.angle_deg > 120);
        CHECK(c.angle_deg < 150);
        ++skins[{c.vertex, std::min(c.edge_in, c.edge_out), std::max(c.edge_in, c.edge_out)}];
    }
    CHECK(tips == 10);  // two faces at each of 4 wing tips and the fin's
    for (const auto& [corner, faces] : skins) CHECK(faces == 2);

    MeshOptions o;
    o.sizes.h = 0.25;  // about 1/50 of the diagonal: the skins pinch at every tip
    const SurfaceMesh m = mesh_surface(k, o);
    CHECK(test::edges_used_more_than_twice(m.triangles) == 0);
    // No split left a triangle with a repeated node.
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& x = m.triangles[t];
        CHECK(x[0] != x[1]);
        CHECK(x[1] != x[2]);
        CHECK(x[0] != x[2]);
    }
}

TEST_CASE("a sharp wedge is graded towards its apex, so only the apex triangle keeps its angle", "[smoke][mesher]") {
    using namespace capmesh::nurbs;
    // A plane triangle with an 8 degree corner at the origin, 10 long: at
    // h = 1 the wedge is narrower than the size for most of its length.
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, 0, 0}}, Vec3{{0, 2, 0}}, Vec3{{10, 0, 0}}, Vec3{{10, 2, 0}}});
    const double top = 10 * std::tan(8 * M_PI / 180);
    const Vec3 apex{{0, 0, 0}}, a{{10, 0, 0}}, b{{10, top, 0}};
    ModelBuilder builder;
    const int bottom = builder.edge(Curve3(linear, {apex, a}), "bottom");
    const int end = builder.edge(Curve3(linear, {a, b}), "end");
    const int slant = builder.edge(Curve3(linear, {b, apex}), "slant");
    const Vec2 uv_apex{{0, 0}}, uv_a{{1, 0}}, uv_b{{1, top / 2}};
    builder.face(plane, 1,
                 {{{bottom, 1, line_pcurve(uv_apex, uv_a, 0, 1)},
                   {end, 1, line_pcurve(uv_a, uv_b, 0, 1)},
                   {slant, 1, line_pcurve(uv_b, uv_apex, 0, 1)}}},
                 "wedge");
    const std::string text = write_model(builder.finish()).dump();
    MeshOptions o;
    o.sizes.h = 1;
    o.slide_edge_nodes = false;  // the edges as discretized
    const SurfaceMesh mesh = mesh_nurbs_text(text, o);
    REQUIRE(mesh.faces.size() == 1);
    REQUIRE(mesh.faces[0].ok);
    // Along both sides of the wedge the segments after the apex's grow
    // with the width (by about 2 sin 4 deg / (sqrt 3 / 2) = 16 % each).
    for (int e : {bottom, slant}) {
        std::vector<std::pair<double, double>> from_apex;  // (distance of the nearer end, length)
        for (size_t s = 0; s < mesh.segments.size(); ++s) {
            if (mesh.segment_edge[s] != e) continue;
            const auto &p = mesh.nodes.p[static_cast<size_t>(mesh.segments[s][0])],
                       &q = mesh.nodes.p[static_cast<size_t>(mesh.segments[s][1])];
            from_apex.push_back({std::min(std::hypot(p[0], p[1]), std::hypot(q[0], q[1])),
                                 std::hypot(p[0] - q[0], p[1] - q[1])});
        }
        std::sort(from_apex.begin(), from_apex.end());
        REQUIRE(from_apex.size() >= 8);
        std::vector<double> length;
        for (const auto& x : from_apex) length.push_back(x.second);
        CHECK(length[1] < 0.5 * length[0]);  // the apex segment keeps the apex's size
        for (size_t i = 2; i < 6; ++i) {
            CHECK(length[i] > length[i - 1]);
            CHECK(length[i] < 1.4 * length[i - 1]);
        }
    }
    // Every triangle under 10 degrees has its small angle at the apex.
    const auto small_ones = small_triangles(mesh);
    const int small = static_cast<int>(small_ones.size());
    int at_apex = 0;
    for (const auto& p : small_ones)
        for (const P3& x : p) at_apex += norm(x) < 1e-12;
    CHECK(small >= 1);
    CHECK(small == at_apex);
    CHECK(small <= 2);
}

namespace {

// A plane face between y = 0 and y = x^2 / 25 (x in [0, 10]): the two
// curves leave the origin tangent, a corner of 0 degrees. At h = 1 the face
// is under a tenth of the size wide for its first 1.6. With `split` > 0 the
// straight side is two edges, split at x = split.
struct CuspFace {
    std::string text;
    int near_edge = -1, top = -1;  // the straight edge at the tip, and the curve
};
CuspFace cusp_face(double split) {
    using namespace capmesh::nurbs;
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const KnotVector quadratic(2, {0, 0, 0, 1, 1, 1}, 3, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, 0, 0}}, Vec3{{0, 4, 0}}, Vec3{{10, 0, 0}}, Vec3{{10, 4, 0}}});
    const Vec3 tip{{0, 0, 0}}, a{{10, 0, 0}}, b{{10, 4, 0}};
    ModelBuilder builder;
    CuspFace c;
    std::vector<ModelBuilder::Use> loop;
    if (split > 0) {
        const Vec3 mid{{split, 0, 0}};
        c.near_edge = builder.edge(Curve3(linear, {tip, mid}), "first");
        const int rest = builder.edge(Curve3(linear, {mid, a}), "rest");
        loop.push_back({c.near_edge, 1, line_pcurve(Vec2{{0, 0}}, Vec2{{split / 10, 0}}, 0, 1)});
        loop.push_back({rest, 1, line_pcurve(Vec2{{split / 10, 0}}, Vec2{{1, 0}}, 0, 1)});
    } else {
        c.near_edge = builder.edge(Curve3(linear, {tip, a}), "bottom");
        loop.push_back({c.near_edge, 1, line_pcurve(Vec2{{0, 0}}, Vec2{{1, 0}}, 0, 1)});
    }
    const int end = builder.edge(Curve3(linear, {a, b}), "end");
    c.top = builder.edge(Curve3(quadratic, {b, Vec3{{5, 0, 0}}, tip}), "top");
    loop.push_back({end, 1, line_pcurve(Vec2{{1, 0}}, Vec2{{1, 1}}, 0, 1)});
    loop.push_back({c.top, 1, Curve2(quadratic, {Vec2{{1, 1}}, Vec2{{0.5, 0}}, Vec2{{0, 0}}})});
    builder.face(plane, 1, {loop}, "cusp");
    c.text = write_model(builder.finish()).dump();
    return c;
}

// Meshed at h = 1: on both curves at the tip the node nearest it is where
// the gap is tan 15 deg of the size (x^2 / 25 = 0.268, x = 2.59; the top
// curve's chord that far is about as long), and the one triangle under 10
// degrees is the tip's own.
void check_cusp_reach(const CuspFace& c) {
    MeshOptions o;
    o.sizes.h = 1;
    const SurfaceMesh mesh = mesh_nurbs_text(c.text, o);
    REQUIRE(mesh.faces.size() == 1);
    REQUIRE(mesh.faces[0].ok);
    for (int e : {c.near_edge, c.top}) {
        INFO("edge " << e);
        double nearest = 1e300;
        for (size_t s = 0; s < mesh.segments.size(); ++s) {
            if (mesh.segment_edge[s] != e) continue;
            for (int n : mesh.segments[s]) {
                const double d = norm(mesh.nodes.p[static_cast<size_t>(n)]);
                if (d > 1e-12) nearest = std::min(nearest, d);
            }
        }
        CHECK(nearest > 2.4);
        CHECK(nearest < 2.9);
    }
    const auto small_ones = small_triangles(mesh);
    const int small = static_cast<int>(small_ones.size());
    int at_tip = 0;
    for (const auto& p : small_ones)
        for (const P3& x : p) at_tip += norm(x) < 1e-12;
    CHECK(small == 1);
    CHECK(at_tip == 1);
}

}  // namespace

TEST_CASE("out of a cusp the first segment reaches where the face is wide enough, leaving one sliver", "[smoke][mesher]") {
    check_cusp_reach(cusp_face(0));
}

TEST_CASE("out of a cusp an edge shorter than twice the reach reaches as far as its partner", "[smoke][mesher]") {
    // The straight side split at x = 3: the reach lies past the middle of
    // its short edge, which must still go as far, or the tip's triangle
    // joins nodes at 1 and 2.59, a second sliver.
    check_cusp_reach(cusp_face(3));
}

TEST_CASE("a cusp that stays thin for many sizes is graded along its gap: only where it is under half the minimum size are triangles thin",
          "[smoke][mesher]") {
    // The same face at h = 0.25: the gap is tan 15 deg of the size only
    // 1.3 from the tip, over 5 sizes, which no first segment reaches. The
    // gap x^2 / 25 is half the minimum size (h / 100) at x = 0.18.
    const CuspFace c = cusp_face(0);
    MeshOptions o;
    o.sizes.h = 0.25;
    const SurfaceMesh mesh = mesh_nurbs_text(c.text, o);
    REQUIRE(mesh.faces.size() == 1);
    REQUIRE(mesh.faces[0].ok);
    const double half_min = 0.5 * o.sizes.h / 100;
    auto width = [](double x) { return x * x / 25; };
    const auto small_ones = small_triangles(mesh);
    const int small = static_cast<int>(small_ones.size());
    int unforced = 0;
    for (const auto& p : small_ones) {
        // Thin where the face is: at its middle or across its shortest side.
        int q = 0;
        for (int i = 1; i < 3; ++i)
            if (norm(sub(p[(i + 1) % 3], p[(i + 2) % 3])) < norm(sub(p[(q + 1) % 3], p[(q + 2) % 3]))) q = i;
        const double middle = (p[0][0] + p[1][0] + p[2][0]) / 3, across = 0.5 * (p[(q + 1) % 3][0] + p[(q + 2) % 3][0]);
        if (!(width(middle) < half_min || width(across) < half_min)) {
            ++unforced;
            UNSCOPED_INFO("a " << min_angle_deg(p[0], p[1], p[2]) << " deg triangle at x = " << middle);
        }
    }
    CHECK(small >= 1);
    CHECK(unforced == 0);
    // Graded, not refined everywhere: the face is 10 x 2 on average,
    // about 740 triangles at 0.25 if even.
    CHECK(mesh.triangles.size() < 3 * 740);
}

TEST_CASE("a long strip narrower than the size keeps the strip's size all along, not only at its samples", "[smoke][mesher]") {
    // A plane strip 20 long and 0.006 wide at h = 1: 0.6 of the minimum size
    // (h / 100), so its sides take the minimum size. With a gradation of 2,
    // samples h/4 apart as sources let the size grow by 1 per unit length
    // between them, to 0.135 midway; it may grow to 3 times the strip's.
    using namespace capmesh::nurbs;
    const double length = 20, width = 0.006;
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const NurbsSurface plane(linear, linear,
                             {Vec3{{0, 0, 0}}, Vec3{{0, width, 0}}, Vec3{{length, 0, 0}}, Vec3{{length, width, 0}}});
    const Vec3 a{{0, 0, 0}}, b{{length, 0, 0}}, c{{length, width, 0}}, d{{0, width, 0}};
    ModelBuilder builder;
    const int bottom = builder.edge(Curve3(linear, {a, b}), "bottom");
    const int right = builder.edge(Curve3(linear, {b, c}), "right");
    const int top = builder.edge(Curve3(linear, {c, d}), "top");
    const int left = builder.edge(Curve3(linear, {d, a}), "left");
    builder.face(plane, 1,
                 {{{bottom, 1, line_pcurve(Vec2{{0, 0}}, Vec2{{1, 0}}, 0, 1)},
                   {right, 1, line_pcurve(Vec2{{1, 0}}, Vec2{{1, 1}}, 0, 1)},
                   {top, 1, line_pcurve(Vec2{{1, 1}}, Vec2{{0, 1}}, 0, 1)},
                   {left, 1, line_pcurve(Vec2{{0, 1}}, Vec2{{0, 0}}, 0, 1)}}},
                 "strip");
    const std::string text = write_model(builder.finish()).dump();
    MeshOptions o;
    o.sizes.h = 1;
    o.sizes.gradation = 2;
    const SurfaceMesh mesh = mesh_nurbs_text(text, o);
    REQUIRE(mesh.faces.size() == 1);
    REQUIRE(mesh.faces[0].ok);
    const double h_min = o.sizes.h / 100;
    for (int e : {bottom, top}) {
        INFO("edge " << e);
        double longest = 0;
        for (size_t s = 0; s < mesh.segments.size(); ++s)
            if (mesh.segment_edge[s] == e)
                longest = std::max(longest, norm(sub(mesh.nodes.p[static_cast<size_t>(mesh.segments[s][0])],
                                                     mesh.nodes.p[static_cast<size_t>(mesh.segments[s][1])])));
        CHECK(longest < 3.3 * h_min);
    }
    CHECK(small_triangles(mesh).empty());
}

TEST_CASE("out of a lens's blunt end the first segment stops before the curves close in", "[smoke][mesher]") {
    using namespace capmesh::nurbs;
    // A blade's rounded tip cap, flattened: two cubic curves leave the blunt
    // end (the origin) at 143 degrees, turn within 0.5 to run nearly
    // parallel, at most 0.27 apart, and close in towards the sharp end
    // (10, 0), both curves shorter than the size. At h = 12 the curvature
    // spike at the blunt end asks for segments of 3 there (the turn limit's
    // floor): the chords from the blunt end to the first nodes met at 5.5
    // degrees; 1 out they meet at 12.
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const KnotVector cubic(3, {0, 0, 0, 0, 1, 1, 1, 1}, 4, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, -1, 0}}, Vec3{{0, 1, 0}}, Vec3{{10, -1, 0}}, Vec3{{10, 1, 0}}});
    auto uv = [](double x, double y) { return Vec2{{x / 10, (y + 1) / 2}}; };
    const Vec3 blunt{{0, 0, 0}}, sharp{{10, 0, 0}};
    ModelBuilder builder;
    const int lower = builder.edge(Curve3(cubic, {blunt, Vec3{{0.05, -0.15, 0}}, Vec3{{3, -0.2, 0}}, sharp}), "lower");
    const int upper = builder.edge(Curve3(cubic, {sharp, Vec3{{3, 0.2, 0}}, Vec3{{0.05, 0.15, 0}}, blunt}), "upper");
    builder.face(plane, 1,
                 {{{lower, 1, Curve2(cubic, {uv(0, 0), uv(0.05, -0.15), uv(3, -0.2), uv(10, 0)})},
                   {upper, 1, Curve2(cubic, {uv(10, 0), uv(3, 0.2), uv(0.05, 0.15), uv(0, 0)})}}},
                 "cap");
    const std::string text = write_model(builder.finish()).dump();
    MeshOptions o;
    o.sizes.h = 12;
    o.slide_edge_nodes = false;  // the edges as discretized
    const SurfaceMesh mesh = mesh_nurbs_text(text, o);
    REQUIRE(mesh.faces.size() == 1);
    REQUIRE(mesh.faces[0].ok);
    // On both curves the node nearest the blunt end is where the chords
    // still meet at 12 degrees or more, the same distance out on both.
    std::vector<double> nearest;
    for (int e : {lower, upper}) {
        double d_min = 1e300;
        for (size_t s = 0; s < mesh.segments.size(); ++s) {
            if (mesh.segment_edge[s] != e) continue;
            for (int n : mesh.segments[s]) {
                const double d = norm(mesh.nodes.p[static_cast<size_t>(n)]);
                if (d > 1e-12) d_min = std::min(d_min, d);
            }
        }
        nearest.push_back(d_min);
        CHECK(d_min > 0.6);
        CHECK(d_min < 1.3);
    }
    CHECK(std::abs(nearest[0] - nearest[1]) < 0.05);
    // The blunt end's triangles keep every angle over 10 degrees.
    int at_blunt = 0;
    for (const auto& t : mesh.triangles) {
        P3 p[3];
        bool blunt_corner = false;
        for (int i = 0; i < 3; ++i) {
            p[i] = mesh.nodes.p[static_cast<size_t>(t[static_cast<size_t>(i)])];
            blunt_corner = blunt_corner || norm(p[i]) < 1e-12;
        }
        if (!blunt_corner) continue;
        ++at_blunt;
        CHECK(min_angle_deg(p[0], p[1], p[2]) > 10);
    }
    CHECK(at_blunt >= 1);
}

TEST_CASE("a lens between two curves sharing both ends is meshed at its width, not at the size", "[smoke][mesher]") {
    using namespace capmesh::nurbs;
    // A wing section's half: a straight chord 10 long and a parabolic arc
    // over it, 0.6 thick in the middle, meeting at both ends. At h = 1 the
    // section is thinner than the size along most of its chord.
    const KnotVector linear(1, {0, 0, 1, 1}, 2, false);
    const KnotVector quadratic(2, {0, 0, 0, 1, 1, 1}, 3, false);
    const NurbsSurface plane(linear, linear, {Vec3{{0, 0, 0}}, Vec3{{0, 2, 0}}, Vec3{{10, 0, 0}}, Vec3{{10, 2, 0}}});
    const Vec3 lead{{0, 0, 0}}, trail{{10, 0, 0}}, crest{{5, 1.2, 0}};
    ModelBuilder builder;
    const int chord = builder.edge(Curve3(linear, {lead, trail}), "chord");
    const int arc = builder.edge(Curve3(quadratic, {trail, crest, lead}), "arc");
    const Vec2 uv_lead{{0, 0}}, uv_trail{{1, 0}}, uv_crest{{0.5, 0.6}};
    builder.face(plane, 1,
                 {{{chord, 1, line_pcurve(uv_lead, uv_trail, 0, 1)},
                   {arc, 1, Curve2(quadratic, {uv_trail, uv_crest, uv_lead})}}},
                 "section");
    const std::string text = write_model(builder.finish()).dump();
    MeshOptions o;
    o.sizes.h = 1;
    o.slide_edge_nodes = false;  // the edges as discretized
    const SurfaceMesh mesh = mesh_nurbs_text(text, o);
    REQUIRE(mesh.faces.size() == 1);
    REQUIRE(mesh.faces[0].ok);
    // Mid-chord, where the section is 0.5-0.6 thick, the chord's segments
    // follow the width (0.6 / (sqrt 3 / 2) = 0.69), not h.
    int middle = 0;
    double longest = 0;
    for (size_t s = 0; s < mesh.segments.size(); ++s) {
        if (mesh.segment_edge[s] != chord) continue;
        const auto &p = mesh.nodes.p[static_cast<size_t>(mesh.segments[s][0])],
                   &q = mesh.nodes.p[static_cast<size_t>(mesh.segments[s][1])];
        if (std::abs(0.5 * (p[0] + q[0]) - 5) > 1.5) continue;
        ++middle;
        longest = std::max(longest, std::hypot(p[0] - q[0], p[1] - q[1]));
    }
    // The triangles there are better shaped for it: mean gamma 0.82,
    // against 0.78 with the chord split at the size.
    double gamma = 0;
    int count = 0;
    for (const auto& t : mesh.triangles) {
        P3 p[3];
        for (int i = 0; i < 3; ++i) p[i] = mesh.nodes.p[static_cast<size_t>(t[static_cast<size_t>(i)])];
        if (std::abs((p[0][0] + p[1][0] + p[2][0]) / 3 - 5) > 1.5) continue;
        gamma += gamma_quality(p[0], p[1], p[2]);
        ++count;
    }
    gamma /= std::max(count, 1);
    CHECK(middle >= 4);
    CHECK(longest < 0.8);
    CHECK(count >= 6);
    CHECK(gamma > 0.8);
}

TEST_CASE("the cylinder at a fiftieth of its diagonal keeps every angle above 40 degrees, its corners too", "[smoke][mesher]") {
    // Next to each corner where the seam meets a rim, the ring of the
    // interior node gives a little of its gamma for the last degree: at
    // gamma's optimum that triangle opens 39.4 degrees (Gmsh's front 40.4).
    auto model = test::load_example("cylinder");
    const KernelView k(model->k(), model->model());
    const auto info = k.info();
    const double diag = std::sqrt(std::pow(info.bbox[3] - info.bbox[0], 2) + std::pow(info.bbox[4] - info.bbox[1], 2) +
                                  std::pow(info.bbox[5] - info.bbox[2], 2));
    MeshOptions o;
    o.sizes.h = diag / 50;
    const SurfaceMesh m = mesh_surface(k, o);
    REQUIRE(m.triangles.size() > 3000);
    double worst = 180, gamma_sum = 0;
    for (const auto& t : m.triangles) {
        const P3 a = m.nodes.p[static_cast<size_t>(t[0])], b = m.nodes.p[static_cast<size_t>(t[1])],
                 c = m.nodes.p[static_cast<size_t>(t[2])];
        worst = std::min(worst, min_angle_deg(a, b, c));
        gamma_sum += gamma_quality(a, b, c);
    }
    CHECK(worst >= 40);
    CHECK(gamma_sum / static_cast<double>(m.triangles.size()) >= 0.99);
}

TEST_CASE("each face of the examples is built once, from coarse sizes to fine", "[smoke][mesher]") {
    // From 1/100 to 1/10 of the diagonal: the sphere's, the cone's and the
    // octant's poles a few triangles wide at the coarse end, the fighter's
    // tips two sizes across their span. Coarser than 1/10, the fighter's
    // wing skins are thinner than a triangle is wide and their leading edge
    // is rebuilt.
    for (const char* name : {"sphere", "octant", "cone", "cylinder", "torus", "triangle", "blade", "fighter", "plane", "square"}) {
        auto model = test::load_example(name);
        const KernelView k(model->k(), model->model());
        for (double share : {0.01, 0.02, 0.05, 0.1}) {
            MeshOptions o;
            o.sizes.h = share * k.diagonal();
            for (const FaceResult& f : mesh_surface(k, o).faces) {
                INFO(name << " at " << share << " of the diagonal, face " << f.face << ": " << f.rebuilt);
                CHECK(f.ok);
                CHECK(f.rebuilt.empty());
            }
        }
    }
}

namespace {
// A kernel whose outward normal on one face is the other way round: every
// triangle there is against the surface, whatever the mesher builds.
const capmesh_kernel* g_unflipped = nullptr;
int g_flipped_face = -1;
capmesh_status normal_flipped_on_one(const capmesh_model* m, int32_t face, const double uv[2], double n[3]) {
    const capmesh_status s = g_unflipped->face_normal(m, face, uv, n);
    if (face == g_flipped_face)
        for (int i = 0; i < 3; ++i) n[i] = -n[i];
    return s;
}
}  // namespace

TEST_CASE("a face whose front mesh is against the surface is built again, once, and says so", "[smoke][mesher]") {
    auto model = test::load_example("plane");
    capmesh_kernel flipped = model->k();
    g_unflipped = &model->k();
    g_flipped_face = 0;
    flipped.face_normal = normal_flipped_on_one;
    const KernelView k(flipped, model->model());
    MeshOptions o;
    o.sizes.h = 0.25;
    const SurfaceMesh m = mesh_surface(k, o);
    REQUIRE(m.faces.size() == 1);
    const FaceResult& f = m.faces[0];
    INFO(f.rebuilt);
    CHECK(f.ok);
    CHECK(f.rebuilt.find("against the surface") != std::string::npos);
    CHECK(f.rebuilt.find("the refined parametric mesh has") != std::string::npos);
    CHECK(f.rebuilt.find("kept the") != std::string::npos);
}

namespace {
// A kernel that fails eval_edge on one edge and answers everything else as
// the kernel it wraps does.
const capmesh_kernel* g_wrapped = nullptr;
int g_failing_edge = -1;
capmesh_status eval_edge_failing_on_one(const capmesh_model* m, int32_t e, double t, int32_t order, capmesh_curve_eval* out) {
    if (e == g_failing_edge) return CAPMESH_FAILURE;
    return g_wrapped->eval_edge(m, e, t, order, out);
}
const char* refusing_last_error() { return "edge refused on purpose"; }
}  // namespace

TEST_CASE("a kernel failure on one edge fails only the faces it bounds, with the kernel's reason", "[smoke][mesher]") {
    auto model = test::load_example("fighter");
    capmesh_kernel failing = model->k();
    g_wrapped = &model->k();
    failing.eval_edge = eval_edge_failing_on_one;
    failing.last_error = refusing_last_error;
    const KernelView k(failing, model->model());
    // The first edge that is a curve (a degenerate edge is never evaluated).
    g_failing_edge = 0;
    while (g_failing_edge < k.count(CAPMESH_EDGE) && k.edge(g_failing_edge).degenerate) ++g_failing_edge;
    const auto users = k.adjacent(CAPMESH_EDGE, g_failing_edge, CAPMESH_FACE);
    REQUIRE_FALSE(users.empty());
    MeshOptions o;
    o.sizes.h = 0.6;
    const SurfaceMesh m = mesh_surface(k, o);
    int failed = 0;
    for (const FaceResult& f : m.faces) {
        const bool uses = std::find(users.begin(), users.end(), f.face) != users.end();
        CHECK(f.ok == !uses);
        if (!uses) continue;
        ++failed;
        CHECK(f.error.find("eval_edge(" + std::to_string(g_failing_edge) + ",") != std::string::npos);
        CHECK(f.error.find("edge refused on purpose") != std::string::npos);
    }
    CHECK(failed == static_cast<int>(users.size()));
    CHECK(m.faces.size() > users.size());
    for (int e : m.segment_edge) CHECK(e != g_failing_edge);
}
