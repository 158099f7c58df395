// The 3D optimization's angle and gamma passes, and edge discretization's independence
// of the thread count, on the analytic NURBS models.
#include "advancing_front.h"
#include "edge_discretization.h"
#include "face_boundary.h"
#include "feature_size.h"
#include "initial_mesh.h"
#include "mesh_checker.h"
#include "optimize_3d.h"
#include "predicates.h"
#include "geom/quality.h"

#include "static_nurbs.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace capmesh;
using namespace capmesh::mesher;
using namespace capmesh::geom;
namespace fs = std::filesystem;

namespace {

fs::path model_path(const char* name) { return fs::path(CAPMESH_SOURCE_DIR) / "examples/models" / name; }

struct Loaded {
    std::unique_ptr<test::NurbsModel> model;
    explicit Loaded(const char* name) : model(test::load_nurbs(model_path(name))) {}
    KernelView view() const { return KernelView(model->k(), model->model()); }
};

double min_angle(const FaceMesh& m) {
    double worst = 180;
    for (int t = 0; t < m.uv.triangle_slots(); ++t) {
        if (!m.uv.alive(t)) continue;
        const auto& x = m.uv.tri(t);
        worst = std::min(worst, min_angle_deg(m.xyz[static_cast<size_t>(x.v[0])], m.xyz[static_cast<size_t>(x.v[1])],
                                              m.xyz[static_cast<size_t>(x.v[2])]));
    }
    return worst;
}

SizeOptions sized(double h) {
    SizeOptions o;
    o.h = h;
    return o;
}

// Face 0 of a model at size h: its edges meshed, its boundary unfolded and
// its initial mesh, refined or the boundary's triangulation alone.
struct FaceAtSize {
    SizeField sizes;
    Gradation gradation;
    NodeTable nodes;
    FaceMesh mesh;
    FaceAtSize(const KernelView& k, double h, bool refine) : sizes(sized(h), 1), gradation(sized(h).gradation, sizes.h()) {
        const auto edges = discretize_edges(k, sizes, gradation, nodes, measure_corners(k, sizes.h()));
        const FaceBoundary boundary = unfold_face_boundary(
            k, 0, edges, nodes, [&](const double uv[2]) { return face_point_size(k, sizes, gradation, 0, uv); });
        mesh = initial_face_mesh(k, 0, boundary, nodes, sizes, gradation, refine);
    }
};

}  // namespace

TEST_CASE("optimization repairs a vertex dragged into a needle, and keeps the mesh valid and facing out", "[smoke][mesher]") {
    Loaded loaded("plane.json");
    const KernelView k = loaded.view();
    FaceAtSize face(k, 0.1, true);
    FaceMesh& m = face.mesh;
    optimize_face_mesh(k, m, 4);
    const double smoothed = min_angle(m);
    // Drag an interior vertex most of the way to a neighbour: its ring gets
    // a needle, still valid in uv.
    int moved = -1;
    for (int v = 0; v < m.uv.vertex_count() && moved < 0; ++v) {
        if (m.node[static_cast<size_t>(v)] >= 0 || m.uv.vertex_triangle(v) == TriMesh::kNone) continue;
        const auto& x = m.uv.tri(m.uv.ring(v).front());
        const int n = x.v[0] == v ? x.v[1] : x.v[0];
        const double u0 = m.uv.uv(v)[0], w0 = m.uv.uv(v)[1];
        const double u = u0 + 0.6 * (m.uv.uv(n)[0] - u0), w = w0 + 0.6 * (m.uv.uv(n)[1] - w0);
        m.uv.move_vertex(v, u, w);
        bool valid = true;
        for (int s : m.uv.ring(v)) {
            const auto& y = m.uv.tri(s);
            valid = valid && orient2d(m.uv.uv(y.v[0]), m.uv.uv(y.v[1]), m.uv.uv(y.v[2])) > 0;
        }
        if (!valid) {
            m.uv.move_vertex(v, u0, w0);
            continue;
        }
        capmesh_surface_eval e{};
        const double at[2] = {u, w};
        REQUIRE(k.kernel().eval_face(k.model(), 0, at, 0, &e) == CAPMESH_OK);
        m.xyz[static_cast<size_t>(v)] = {e.p[0], e.p[1], e.p[2]};
        moved = v;
    }
    REQUIRE(moved >= 0);
    const double dragged = min_angle(m);
    REQUIRE(dragged < 25);
    optimize_face_mesh(k, m, 4);
    // Back to what the optimizer reached before the drag, give or take a degree.
    CHECK(min_angle(m) > dragged + 5);
    CHECK(min_angle(m) >= smoothed - 1);
    CHECK(check_mesh(m.uv).empty());
    for (int t = 0; t < m.uv.triangle_slots(); ++t)
        if (m.uv.alive(t)) CHECK(agrees_with_surface(k, m, m.uv.tri(t).v[0], m.uv.tri(t).v[1], m.uv.tri(t).v[2]));
}

TEST_CASE("edge discretization gives the same nodes on one thread and on two", "[smoke][mesher]") {
    Loaded loaded("fighter.json");
    const KernelView k = loaded.view();
    const auto info = k.info();
    const double diag = std::sqrt(std::pow(info.bbox[3] - info.bbox[0], 2) + std::pow(info.bbox[4] - info.bbox[1], 2) +
                                  std::pow(info.bbox[5] - info.bbox[2], 2));
    const SizeField sizes(SizeOptions{}, diag);
    Gradation g1(sizes.options().gradation, sizes.h()), g2(sizes.options().gradation, sizes.h());
    NodeTable n1, n2;
    const auto e1 = discretize_edges(k, sizes, g1, n1, measure_corners(k, sizes.h()), 1);
    const auto e2 = discretize_edges(k, sizes, g2, n2, measure_corners(k, sizes.h()), 2);
    REQUIRE(e1.size() == e2.size());
    REQUIRE(e1.size() > 10);
    for (size_t e = 0; e < e1.size(); ++e) {
        CHECK(e1[e].t == e2[e].t);
        CHECK(e1[e].nodes == e2[e].nodes);
        CHECK(e1[e].size == e2[e].size);
    }
    CHECK(n1.p == n2.p);
}

namespace {

struct GammaStats {
    double mean = 0, worst = 1, min_angle = 180;
    int weak = 0;  // triangles under gamma 0.9
};

GammaStats gamma_stats(const FaceMesh& m) {
    GammaStats s;
    int n = 0;
    for (int t = 0; t < m.uv.triangle_slots(); ++t) {
        if (!m.uv.alive(t)) continue;
        const auto& x = m.uv.tri(t);
        const auto& a = m.xyz[static_cast<size_t>(x.v[0])];
        const auto& b = m.xyz[static_cast<size_t>(x.v[1])];
        const auto& c = m.xyz[static_cast<size_t>(x.v[2])];
        const double q = gamma_quality(a, b, c);
        s.mean += q, s.worst = std::min(s.worst, q), s.weak += q < 0.9, ++n;
        s.min_angle = std::min(s.min_angle, min_angle_deg(a, b, c));
    }
    s.mean /= std::max(n, 1);
    return s;
}

}  // namespace

TEST_CASE("optimization on a curved face raises its weak triangles without lowering its worst", "[smoke][mesher]") {
    Loaded loaded("torus.json");
    const KernelView k = loaded.view();
    FaceAtSize face(k, 0.5, true);
    FaceMesh& m = face.mesh;
    const GammaStats before = gamma_stats(m);
    optimize_face_mesh(k, m, 4);
    const GammaStats after = gamma_stats(m);
    // The refined initial mesh of the torus's face at h = 0.5: mean 0.82,
    // worst 0.03, 93 triangles under 0.9; optimized: 0.93, 0.52, 34.
    CHECK(after.worst >= before.worst);
    CHECK(after.mean > before.mean + 0.05);
    CHECK(after.weak * 2 < before.weak);
    CHECK(after.min_angle > 25);
    CHECK(check_mesh(m.uv).empty());
    for (int t = 0; t < m.uv.triangle_slots(); ++t)
        if (m.uv.alive(t)) CHECK(agrees_at_closest_point(k, m, m.uv.tri(t).v[0], m.uv.tri(t).v[1], m.uv.tri(t).v[2]));
}

TEST_CASE("edges follow a refinement box at a vertex, graded away from it", "[smoke][mesher]") {
    // The plane is 2 x 1 with a corner at the origin. A box of size 0.002
    // around that corner, h = 0.1, gradation 1.3: along both edges from the
    // corner the segments keep the box's size inside it and then grow,
    // although the edge's even samples (1 / 200 of it apart)
    // are several box sizes long. (Interpolated across those samples, one
    // edge got three equal segments of 0.0029 after the box, the other left
    // the box's size after two segments.)
    Loaded loaded("plane.json");
    const KernelView k = loaded.view();
    SizeOptions o;
    o.h = 0.1;
    o.h_min = 0.001;
    o.gradation = 1.3;
    MetricBox box{{-0.01, -0.01, -1}, {0.01, 0.01, 1}, isotropic(0.002)};
    o.boxes.push_back(box);
    const SizeField sizes(o, 1);
    Gradation gradation(o.gradation, sizes.h());
    NodeTable nodes;
    const auto edges = discretize_edges(k, sizes, gradation, nodes, measure_corners(k, sizes.h()));
    int checked = 0;
    for (const EdgeMesh& e : edges) {
        if (e.degenerate || e.nodes.size() < 8) continue;
        const auto& first = nodes.p[static_cast<size_t>(e.nodes.front())];
        const auto& last = nodes.p[static_cast<size_t>(e.nodes.back())];
        const bool from_start = std::hypot(first[0], first[1]) < 1e-9, from_end = std::hypot(last[0], last[1]) < 1e-9;
        if (!from_start && !from_end) continue;
        std::vector<double> length;  // segments from the corner outwards
        for (size_t i = 0; i + 1 < e.nodes.size(); ++i) {
            const auto& p = nodes.p[static_cast<size_t>(e.nodes[i])];
            const auto& q = nodes.p[static_cast<size_t>(e.nodes[i + 1])];
            length.push_back(std::hypot(p[0] - q[0], p[1] - q[1]));
        }
        if (from_end) std::reverse(length.begin(), length.end());
        ++checked;
        // Inside the box (0.01 from the corner): its size. Measured: five
        // segments of 0.00197, then 0.00234, 0.00306, 0.00417.
        REQUIRE(length.size() > 14);
        for (size_t i = 0; i < 4; ++i) CHECK(std::abs(length[i] - 0.002) < 0.0003);
        // Then growing, by at most about the gradation and never flat for
        // two segments running. Measured: 0.0023 0.0030 0.0041 0.0054 0.0076
        // ... 0.024 on one edge, 0.0026 0.0026 0.0042 0.0054 0.0074 on the other.
        for (size_t i = 5; i < 14; ++i) {
            CHECK(length[i] > 0.95 * length[i - 1]);
            CHECK(length[i] < 1.65 * length[i - 1]);
            if (i + 1 < 14) CHECK_FALSE((length[i] < 1.02 * length[i - 1] && length[i + 1] < 1.02 * length[i]));
        }
        CHECK(length[13] > 8 * length[0]);
    }
    CHECK(checked == 2);
}

namespace {
// A kernel whose du x dv points into the square on one side of u = 0.6
// (du and dv swapped there), while its outward normal is the true one: the
// front's check, by the corners' normals, refuses every triangle there and
// keeps the boundary's triangulation, as where a strip bends through a
// right angle within a triangle, while the host's test, at the closest
// point, accepts them.
const capmesh_kernel* g_true_kernel = nullptr;
capmesh_status eval_swapped_beyond(const capmesh_model* m, int32_t face, const double uv[2], int32_t order, capmesh_surface_eval* out) {
    const capmesh_status s = g_true_kernel->eval_face(m, face, uv, order, out);
    if (CAPMESH_SUCCEEDED(s) && uv[0] > 0.6)
        for (int i = 0; i < 3; ++i) std::swap(out->du[i], out->dv[i]);
    return s;
}
}  // namespace

TEST_CASE("optimization repairs the needles a front left where the corners' normals disown every triangle", "[smoke][mesher]") {
    Loaded loaded("square.json");
    capmesh_kernel swapped = loaded.model->k();
    g_true_kernel = &loaded.model->k();
    swapped.eval_face = eval_swapped_beyond;
    const KernelView k(swapped, loaded.model->model());
    FaceAtSize face(k, 0.1, false);
    FaceMesh& m = face.mesh;
    const FrontStats front = advance_front(k, m, face.sizes, face.gradation, FrontOrder::layers, LayerOptions{});
    auto disowned = [&] {
        int n = 0;
        for (int t = 0; t < m.uv.triangle_slots(); ++t)
            if (m.uv.alive(t)) n += !agrees_with_surface(k, m, m.uv.tri(t).v[0], m.uv.tri(t).v[1], m.uv.tri(t).v[2]);
        return n;
    };
    REQUIRE(front.leftovers > 0);
    const int disowned_before = disowned();
    const GammaStats before = gamma_stats(m);
    const OptimizeStats optimized = optimize_face_mesh(k, m, 4);
    const GammaStats after = gamma_stats(m);
    // At h = 0.1: 41 triangles disowned (what the front left), gamma mean
    // 0.893 and worst 0.249 before; 37, 0.907 and 0.272 after. Were only
    // agreeing triangles allowed, nothing there could change (41, 0.249).
    CHECK(disowned() < disowned_before);
    CHECK(after.worst > before.worst);
    CHECK(after.mean > before.mean);
    CHECK(optimized.against_at_closest.empty());
    CHECK(check_mesh(m.uv).empty());
}

namespace {

std::vector<int> against_at_closest(const KernelView& k, const FaceMesh& m) {
    std::vector<int> out;
    for (int t = 0; t < m.uv.triangle_slots(); ++t)
        if (m.uv.alive(t) && !agrees_at_closest_point(k, m, m.uv.tri(t).v[0], m.uv.tri(t).v[1], m.uv.tri(t).v[2]))
            out.push_back(t);
    return out;
}

}  // namespace

TEST_CASE("splitting the free edges of triangles against the surface leaves fewer of them, in a valid mesh", "[smoke][mesher]") {
    // The triangulation of the paper blade's boundary alone: its triangles
    // reach across the skin wrapped round the trailing edge, and 5 of them
    // face inwards at their closest points (h = 0.2; 6 splits leave none).
    Loaded loaded("blade.json");
    const KernelView k = loaded.view();
    FaceAtSize face(k, 0.2, false);
    FaceMesh& m = face.mesh;
    std::vector<int> left = against_at_closest(k, m);
    const size_t before = left.size();
    REQUIRE(before > 0);
    const int triangles = m.uv.triangle_count();
    const int splits = split_out_inverted(k, m, left);
    INFO("against the surface: " << before << " -> " << left.size() << " after " << splits << " splits");
    CHECK(splits > 0);
    CHECK(left.size() < before);
    CHECK(left == against_at_closest(k, m));  // what it reports is what the mesh has
    CHECK(m.uv.triangle_count() == triangles + 2 * splits);  // each split of an inner edge makes two more
    CHECK(check_mesh(m.uv).empty());
    CHECK(m.xyz.size() == static_cast<size_t>(m.uv.vertex_count()));
}
