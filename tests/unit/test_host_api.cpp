// libcapmesh's public API (host/include/capmesh/host.hpp), linked as a user
// links it: the shared library alone, its bundled plugins found beside it.
#include <capmesh/host.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {
const fs::path kModels = fs::path(CAPMESH_SOURCE_DIR) / "examples/models";
}

TEST_CASE("the C++ API loads, meshes, reads the mesh as arrays and writes it", "[api][smoke]") {
    capmesh::Session session;
    const auto plugins = nlohmann::json::parse(session.plugins_json());
    bool afront = false;
    for (const auto& p : plugins["plugins"]) afront = afront || p["id"] == "org.capmesh.afront";
    CHECK(afront);

    const capmesh::Model model = session.load((kModels / "cone.json").string());
    CHECK(model.kernel() == "org.capmesh.nurbs");
    CHECK(nlohmann::json::parse(model.inspect_json())["counts"]["faces"].get<int>() >= 1);
    capmesh::MeshSettings settings;
    settings.sizes_json = R"({"global": 0.2})";
    settings.threads = 2;
    const capmesh::Mesh mesh = session.mesh(model, settings);
    REQUIRE(mesh.triangle_count() > 0);
    CHECK(mesh.node_xyz().size() == 3 * mesh.node_count());
    const auto tris = mesh.triangles();
    CHECK(tris.size() == 3 * mesh.triangle_count());
    for (int64_t n : tris) CHECK((n >= 0 && static_cast<size_t>(n) < mesh.node_count()));
    CHECK(mesh.face_of_triangle().size() == mesh.triangle_count());
    CHECK(mesh.node_dim().size() == mesh.node_count());
    CHECK(mesh.node_param().size() == 2 * mesh.node_count());
    const auto report = nlohmann::json::parse(mesh.report_json());
    CHECK(report["overall"]["triangles"].get<size_t>() == mesh.triangle_count());
    CHECK(report["size"].get<double>() == 0.2);
    CHECK(!mesh.degraded());
    double sum = 0;
    for (double g : mesh.gamma()) sum += g;
    CHECK(sum / static_cast<double>(mesh.triangle_count()) == Approx(report["overall"]["gamma"]["mean"].get<double>()).margin(1e-9));

    const fs::path out = fs::temp_directory_path() / "capmesh_api_cone.vtu";
    mesh.write(out.string());
    CHECK(fs::file_size(out) > 0);
    fs::remove(out);
}

TEST_CASE("the C++ API throws the command line's message and exit code", "[api][smoke]") {
    capmesh::Session session;
    auto code_of = [](auto&& call) {
        try {
            call();
        } catch (const capmesh::Error& e) {
            CHECK(std::string(e.what()).find('\n') == std::string::npos);
            return e.exit_code();
        }
        return 0;
    };
    CHECK(code_of([&] { session.load("/no/such/model.step"); }) == 2);
    const capmesh::Model plane = session.load((kModels / "plane.json").string());
    capmesh::MeshSettings bad;
    bad.parameters_json = R"({"front_order": "sideways"})";
    CHECK(code_of([&] { session.mesh(plane, bad); }) == 2);
    capmesh::MeshSettings nope;
    nope.mesher = "nope";
    CHECK(code_of([&] { session.mesh(plane, nope); }) == 3);
    capmesh::MeshSettings stop;
    stop.progress = [](double, const std::string&) { return false; };
    CHECK(code_of([&] { session.mesh(plane, stop); }) == 130);
    // The session meshes again after a stopped run.
    CHECK(session.mesh(plane).triangle_count() > 0);
    CHECK(code_of([&] { session.make_model_text("no-such-kind"); }) == 2);
}

TEST_CASE("the C++ API makes a kernel's analytic model", "[api][smoke]") {
    capmesh::Session session;
    const std::string text = session.make_model_text("sphere", R"({"radius": 2})");
    const fs::path file = fs::temp_directory_path() / "capmesh_api_sphere.json";
    std::ofstream(file) << text;
    const capmesh::Mesh mesh = session.mesh(session.load(file.string()));
    CHECK(mesh.triangle_count() > 100);
    fs::remove(file);
}
