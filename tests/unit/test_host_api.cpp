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

TEST_CASE("the C++ API runs a whole run and a job file as the command does", "[api][smoke]") {
    capmesh::Session session;
    const fs::path dir = fs::temp_directory_path() / "capmesh_api_run";
    fs::remove_all(dir);
    fs::create_directories(dir);
    capmesh::RunRequest request;
    request.model = (kModels / "cone.json").string();
    request.settings.sizes_json = R"({"global": 0.25})";
    request.outputs = {{(dir / "cone.msh").string(), "", false}, {(dir / "cone.stl").string(), "stl", false}};
    request.report = (dir / "cone.report.json").string();
    request.pictures = {(dir / "cone.svg").string()};
    const capmesh::RunResult ok = session.run(request);
    CHECK(ok.exit_code == 0);
    CHECK(ok.summary.find("cone.msh: ") != std::string::npos);
    CHECK(ok.messages.empty());
    for (const char* name : {"cone.msh", "cone.stl", "cone.report.json", "cone.svg"}) CHECK(fs::file_size(dir / name) > 0);

    // A problem is the result's, with nothing written.
    capmesh::RunRequest wrong = request;
    wrong.outputs = {{(dir / "x.msh").string(), "ply", false}};
    const capmesh::RunResult refused = session.run(wrong);
    CHECK(refused.exit_code == 2);
    CHECK(refused.messages.find("unknown format 'ply'") != std::string::npos);
    wrong = request;
    wrong.model = "/no/such/model.json";
    wrong.outputs = {{(dir / "y.msh").string(), "", false}};
    CHECK(session.run(wrong).exit_code == 2);
    CHECK(!fs::exists(dir / "x.msh"));
    CHECK(!fs::exists(dir / "y.msh"));

    const fs::path job = dir / "cone.job.json";
    std::ofstream(job) << nlohmann::json{{"capmesh_job", 1},
                                         {"model", {{"path", request.model}}},
                                         {"sizes", {{"global", 0.25}}},
                                         {"outputs", {{{"path", (dir / "job.vtu").string()}}}}}
                              .dump();
    const capmesh::RunResult valid = session.validate_job(job.string());
    CHECK(valid.exit_code == 0);
    CHECK(valid.summary == job.string() + ": valid (1 output)\n");
    CHECK(!fs::exists(dir / "job.vtu"));
    double last = -1;
    const capmesh::RunResult ran = session.run_job(job.string(), [&](double f, const std::string&) {
        last = f;
        return true;
    });
    CHECK(ran.exit_code == 0);
    CHECK(last > 0);
    CHECK(fs::file_size(dir / "job.vtu") > 0);
    std::ofstream(dir / "broken.job.json") << "{\"model\": ";
    const capmesh::RunResult broken = session.run_job((dir / "broken.job.json").string());
    CHECK(broken.exit_code == 2);
    CHECK(broken.messages.find("broken.job.json") != std::string::npos);
    fs::remove_all(dir);
}
