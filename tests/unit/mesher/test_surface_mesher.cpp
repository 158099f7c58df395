#include "host_services.h"
#include "model_loader.h"
#include "plugin_registry.h"
#include "corner_angles.h"
#include "surface_mesher.h"

#include <catch2/catch.hpp>

#include <array>
#include <filesystem>
#include <map>

using namespace capmesh;
using namespace capmesh::mesher;
namespace fs = std::filesystem;

TEST_CASE("the mesh does not depend on the number of threads", "[smoke][mesher][threads]") {
    host::HostServices services;
    host::PluginRegistry registry(services.table());
    registry.load_directory(CAPMESH_BUNDLED_PLUGIN_DIR);
    auto model = host::load_model(registry, (fs::path(CAPMESH_SOURCE_DIR) / "examples/models/fighter.json").string(), "", "");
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

TEST_CASE("the fighter's pinched wing tips give a manifold mesh with their corners measured", "[mesher][singular]") {
    host::HostServices services;
    host::PluginRegistry registry(services.table());
    registry.load_directory(CAPMESH_BUNDLED_PLUGIN_DIR);
    auto model = host::load_model(registry, (fs::path(CAPMESH_SOURCE_DIR) / "examples/models/fighter.json").string(), "", "");
    const KernelView k(model->k(), model->model());
    // Each wing tip is a corner across a collapsed side, between the leading
    // and the trailing edge, which both skins of the wing share.
    std::map<std::array<int, 3>, int> skins;
    int tips = 0;
    for (const FaceCorner& c : face_corners(k)) {
        if (!c.across_collapsed_side) continue;
        ++tips;
        CHECK(c.angle_deg > 5);
        CHECK(c.angle_deg < 30);
        ++skins[{c.vertex, std::min(c.edge_in, c.edge_out), std::max(c.edge_in, c.edge_out)}];
    }
    CHECK(tips == 10);  // two faces at each of 4 wing tips and the fin's
    for (const auto& [corner, faces] : skins) CHECK(faces == 2);

    MeshOptions o;
    o.sizes.h = 0.25;  // about 1/50 of the diagonal: the skins pinch at every tip
    const SurfaceMesh m = mesh_surface(k, o);
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : m.triangles)
        for (int i = 0; i < 3; ++i) ++uses[{std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])}];
    int pinched = 0;
    for (const auto& [edge, n] : uses) pinched += n > 2;
    CHECK(pinched == 0);
    // No split left a triangle with a repeated node.
    for (size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& x = m.triangles[t];
        CHECK(x[0] != x[1]);
        CHECK(x[1] != x[2]);
        CHECK(x[0] != x[2]);
    }
}
