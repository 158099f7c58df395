#include "host_services.h"
#include "model_loader.h"
#include "plugin_registry.h"
#include "surface_mesher.h"

#include <catch2/catch.hpp>

#include <filesystem>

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
