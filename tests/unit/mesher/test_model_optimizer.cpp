#include "geom/quality.h"
#include "geom/surface_facing.h"
#include "afront/afront.h"

#include "mesh_topology.h"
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

struct Summary {
    double mean = 0, worst = 1, smallest_angle = 180;
};

Summary summarize(const SurfaceMesh& m) {
    Summary s;
    for (const auto& t : m.triangles) {
        const P3 &a = m.nodes.p[static_cast<size_t>(t[0])], &b = m.nodes.p[static_cast<size_t>(t[1])],
                 &c = m.nodes.p[static_cast<size_t>(t[2])];
        const double g = gamma_quality(a, b, c);
        s.mean += g;
        s.worst = std::min(s.worst, g);
        s.smallest_angle = std::min(s.smallest_angle, min_angle_deg(a, b, c));
    }
    s.mean /= static_cast<double>(m.triangles.size());
    return s;
}

}  // namespace

TEST_CASE("edge nodes slide along their edges, in order, and the face nodes beside them follow", "[smoke][mesher]") {
    // The trimmed plate with a hole, a few triangles across at this size:
    // its boundary nodes set most of its shapes.
    auto model = test::load_example("plane");
    const KernelView k(model->k(), model->model());
    MeshOptions fixed;
    fixed.sizes.h = 0.25;
    fixed.slide_edge_nodes = false;
    MeshOptions sliding = fixed;
    sliding.slide_edge_nodes = true;
    const SurfaceMesh before = mesh_surface(k, fixed), after = mesh_surface(k, sliding);

    // The same mesh but for where edge nodes sit.
    REQUIRE(before.triangles.size() > 40);
    CHECK(after.triangles == before.triangles);
    CHECK(after.segments == before.segments);
    int moved_on_edges = 0, moved_on_faces = 0;
    for (size_t n = 0; n < after.nodes.p.size(); ++n) {
        if (after.nodes.p[n] == before.nodes.p[n]) continue;
        REQUIRE(after.nodes.dim[n] != CAPMESH_VERTEX);
        if (after.nodes.dim[n] == CAPMESH_EDGE) {
            // An edge node stays on its edge, at its parameter.
            ++moved_on_edges;
            capmesh_curve_eval c{};
            REQUIRE(k.kernel().eval_edge(k.model(), after.nodes.entity[n], after.nodes.param[n], 0, &c) == CAPMESH_OK);
            CHECK(std::hypot(c.p[0] - after.nodes.p[n][0], c.p[1] - after.nodes.p[n][1], c.p[2] - after.nodes.p[n][2]) < 1e-12);
            CHECK(after.node_uv[2 * n] == after.nodes.param[n]);
        } else {
            // A face node stays on its face's surface, at its uv.
            ++moved_on_faces;
            capmesh_surface_eval e{};
            REQUIRE(CAPMESH_SUCCEEDED(k.kernel().eval_face(k.model(), after.nodes.entity[n], &after.node_uv[2 * n], 0, &e)));
            CHECK(std::hypot(e.p[0] - after.nodes.p[n][0], e.p[1] - after.nodes.p[n][1], e.p[2] - after.nodes.p[n][2]) < 1e-9);
        }
    }
    CHECK(moved_on_edges > 5);
    CHECK(moved_on_faces > 0);
    // Every triangle still faces the outward normal at its centroid's
    // closest point, as the host judges.
    for (size_t t = 0; t < after.triangles.size(); ++t) {
        const auto& x = after.triangles[t];
        const P3 &a = after.nodes.p[static_cast<size_t>(x[0])], &b = after.nodes.p[static_cast<size_t>(x[1])],
                 &c = after.nodes.p[static_cast<size_t>(x[2])];
        const double centre[3] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
        capmesh_face_projection pr{};
        double n[3];
        REQUIRE(CAPMESH_SUCCEEDED(k.kernel().project_face(k.model(), after.triangle_face[t], centre, nullptr, &pr)));
        REQUIRE(CAPMESH_SUCCEEDED(k.kernel().face_normal(k.model(), after.triangle_face[t], pr.uv, n)));
        CHECK(dot(cross(sub(b, a), sub(c, a)), P3{n[0], n[1], n[2]}) > 0);
    }
    // Along every edge the nodes keep their order.
    for (size_t s = 0; s < after.segments.size(); ++s) {
        const auto a = static_cast<size_t>(after.segments[s][0]), b = static_cast<size_t>(after.segments[s][1]);
        if (after.nodes.dim[a] == CAPMESH_EDGE && after.nodes.dim[b] == CAPMESH_EDGE)
            CHECK(after.nodes.param[a] < after.nodes.param[b]);
    }
    // Better on average; the worst triangle may give a little, not under
    // gamma 0.7, and the smallest angle nothing under 40 degrees.
    const Summary x = summarize(before), y = summarize(after);
    CHECK(y.mean > x.mean + 0.005);
    CHECK(y.worst >= std::min(x.worst, 0.7));
    CHECK(y.smallest_angle >= std::min(x.smallest_angle, 40.0));
}

TEST_CASE("chords two faces share are split, and the triangles the splits leave face their surface", "[smoke][mesher]") {
    // At 1/10 and 1/20 of the diagonal the fighter's wing skins come closer
    // than the size near the tips: the upper and the lower skin each join
    // the same two boundary nodes by an interior edge.
    auto model = test::load_example("fighter");
    const KernelView k(model->k(), model->model());
    for (double share : {0.1, 0.05})
        for (bool slide : {true, false}) {
            MeshOptions o;
            o.sizes.h = share * k.diagonal();
            o.slide_edge_nodes = slide;  // the splits' triangles are improved either way
            const SurfaceMesh m = mesh_surface(k, o);
            INFO(share << " of the diagonal, sliding " << slide);
            int splits = 0;
            for (const FaceResult& f : m.faces) splits += f.chord_splits;
            CHECK(splits > 0);
            // Manifold: no edge has more than two triangles.
            CHECK(test::edges_used_more_than_twice(m.triangles) == 0);
            // Every triangle faces its surface, as the host judges.
            int against = 0;
            double smallest = 180;
            for (size_t t = 0; t < m.triangles.size(); ++t) {
                const auto& x = m.triangles[t];
                const P3 &a = m.nodes.p[static_cast<size_t>(x[0])], &b = m.nodes.p[static_cast<size_t>(x[1])],
                         &c = m.nodes.p[static_cast<size_t>(x[2])];
                against += triangle_facing(k, m.triangle_face[t], a, b, c, {}).facing == Facing::against;
                smallest = std::min(smallest, min_angle_deg(a, b, c));
            }
            CHECK(against == 0);
            // No sliver: the fighter's sharpest model corner is 90 degrees.
            CHECK(smallest > kSmallAngleDeg);
        }
}
