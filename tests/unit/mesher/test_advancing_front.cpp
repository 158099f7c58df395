// The advancing front keeps the parametric mesh valid at every step (paper
// §3.2): checked after each step on every face of the example models,
// singular ones included, with and without the layers.
#include "advancing_front.h"
#include "check.h"
#include "edge_discretization.h"
#include "face_boundary.h"
#include "initial_mesh.h"
#include "mesh_checker.h"

#include "static_nurbs.h"

#include <catch2/catch.hpp>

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
        const auto edges = discretize_edges(k, sizes, gradation, nodes);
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
                REQUIRE_NOTHROW(stats = advance_front(k, fm, sizes, gradation, FrontOrder::layers, lo, true));
                CHECK(stats.triangles > 0);
                for (const auto& s : stats.singular) layered += s.layers > 0;
                CHECK(check_mesh(fm.uv).empty());
            }
        // The singular models build layers somewhere.
        if (std::string(name) == "sphere" || std::string(name) == "cone") CHECK(layered > 0);
    }
}
