// The advancing front keeps the parametric mesh valid at every step (paper
// §3.2): checked after each step on every face of the example models,
// singular ones included, with and without the layers.
#include "advancing_front.h"
#include "check.h"
#include "edge_discretization.h"
#include "face_boundary.h"
#include "front_state.h"
#include "initial_mesh.h"
#include "mesh_checker.h"

#include "static_nurbs.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace capmesh;
using namespace capmesh::mesher;
namespace fs = std::filesystem;

TEST_CASE("the front's mesh is valid after every step, on every face of the examples", "[mesher][singular]") {
    for (const char* name : {"sphere", "cone", "octant", "triangle", "torus", "blade", "fighter"}) {
        auto model = test::load_example(name);
        const KernelView k(model->k(), model->model());
        SizeOptions options;
        options.h = k.diagonal() / 25;  // coarse: the check after each step is linear in the mesh
        const SizeField sizes(options, k.diagonal());
        Gradation gradation(0, sizes.h());
        NodeTable nodes;
        const auto edges = discretize_edges(k, sizes, gradation, nodes, measure_corners(k, sizes.h()));
        int layered = 0;
        for (int face = 0; face < k.count(CAPMESH_FACE); ++face)
            for (bool layers : {false, true}) {
                INFO(name << " face " << face << (layers ? " with layers" : " front alone"));
                NodeTable local = nodes;
                const FaceBoundary fb = unfold_face_boundary(
                    k, face, edges, local, [&](const double uv[2]) { return face_point_size(k, sizes, gradation, face, uv); });
                FaceMesh fm = initial_face_mesh(k, face, fb, local, sizes, gradation, false);
                LayerOptions lo;
                lo.enabled = layers;
                FrontStats stats;
                REQUIRE_NOTHROW(stats = advance_front(k, fm, sizes, gradation, FrontOrder::layers, lo, {}, true));
                CHECK(stats.triangles > 0);
                for (const auto& s : stats.singular) layered += s.layers > 0;
                CHECK(check_mesh(fm.uv).empty());
            }
        // The singular models build layers somewhere.
        if (std::string(name) == "sphere" || std::string(name) == "cone") CHECK(layered > 0);
    }
}

TEST_CASE("of a seam node's two uv copies, the front considers only the one on its side", "[smoke][mesher]") {
    auto model = test::load_example("cylinder");
    const KernelView k(model->k(), model->model());
    SizeOptions options;
    options.h = 0.5;
    const SizeField sizes(options, k.diagonal());
    Gradation gradation(0, sizes.h());
    NodeTable nodes;
    const auto edges = discretize_edges(k, sizes, gradation, nodes, measure_corners(k, sizes.h()));
    const FaceBoundary fb = unfold_face_boundary(
        k, 0, edges, nodes, [&](const double uv[2]) { return face_point_size(k, sizes, gradation, 0, uv); });
    FaceMesh fm = initial_face_mesh(k, 0, fb, nodes, sizes, gradation, false);
    // Two uv vertices of one node: the seam's two sides, a period apart in u.
    int near = -1, far = -1;
    for (int v = 0; v < fm.uv.vertex_count(); ++v)
        for (int w = v + 1; w < fm.uv.vertex_count(); ++w)
            if (fm.node[static_cast<size_t>(v)] >= 0 && fm.node[static_cast<size_t>(v)] == fm.node[static_cast<size_t>(w)] &&
                (near < 0 || std::abs(fm.uv.uv(v)[0] - fm.uv.uv(w)[0]) > std::abs(fm.uv.uv(near)[0] - fm.uv.uv(far)[0])))
                near = v, far = w;
    REQUIRE(near >= 0);
    int other = 0;  // a vertex of another node
    while (fm.node[static_cast<size_t>(other)] == fm.node[static_cast<size_t>(near)]) ++other;
    front_detail::Front f(k, fm, sizes, gradation);
    // An ideal point beside the near copy; both copies rank alike in 3D.
    const double uv[2] = {fm.uv.uv(near)[0] + 0.01 * (fm.uv.uv(far)[0] - fm.uv.uv(near)[0]), fm.uv.uv(near)[1]};
    std::vector<std::pair<double, int>> candidates = {{0.9, far}, {0.9, near}, {0.5, other}};
    f.keep_nearest_copies(candidates, uv);
    REQUIRE(candidates.size() == 2);
    CHECK(candidates[0].second == near);
    CHECK(candidates[1].second == other);
}

TEST_CASE("the front's neighbour search looks at a bounded number of vertices, however the size varies", "[smoke][mesher]") {
    // A plane at h = 0.2 with a box of size 0.01 in one corner: 20 times
    // finer there than the global size the front's search was once cut by.
    auto model = test::load_example("plane");
    const KernelView k(model->k(), model->model());
    SizeOptions options;
    options.h = 0.2;
    MetricBox box{{-1, -1, -1}, {0.3, 0.3, 1}, isotropic(0.01)};
    options.boxes.push_back(box);
    const SizeField sizes(options, k.diagonal());
    Gradation gradation(options.gradation, sizes.h());
    NodeTable nodes;
    const auto edges = discretize_edges(k, sizes, gradation, nodes, measure_corners(k, sizes.h()));
    gradation.consolidate();
    const FaceBoundary fb = unfold_face_boundary(
        k, 0, edges, nodes, [&](const double uv[2]) { return face_point_size(k, sizes, gradation, 0, uv); });
    FaceMesh fm = initial_face_mesh(k, 0, fb, nodes, sizes, gradation, false);
    const FrontStats stats = advance_front(k, fm, sizes, gradation);
    REQUIRE(stats.searches > 1000);
    const double per_search = static_cast<double>(stats.visited) / static_cast<double>(stats.searches);
    INFO(stats.triangles << " triangles, " << stats.searches << " searches, " << per_search << " vertices looked at per search");
    CHECK(per_search < 40);
    CHECK(check_mesh(fm.uv).empty());
}
