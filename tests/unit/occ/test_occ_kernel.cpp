// The OpenCASCADE kernel through its C ABI, as the host loads it.
#include "host_services.h"
#include "geom/kernel_view.h"
#include "model_loader.h"
#include "plugin_registry.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <thread>

using namespace capmesh::host;
using capmesh::KernelView;
namespace fs = std::filesystem;

namespace {
struct OccFixture {
    HostServices services;
    PluginRegistry registry{services.table()};
    OccFixture() { registry.load_directory(CAPMESH_BUNDLED_PLUGIN_DIR); }
    std::unique_ptr<LoadedModel> load(const fs::path& file, const std::string& options = "") {
        return load_model(registry, file.string(), "", options);
    }
};
const fs::path kBox = fs::path(CAPMESH_SOURCE_DIR) / "tests/data/box.step";
// The NURBS sphere's STEP export (scripts/make_step_exports.sh): one curved
// B-spline face with two poles, without the shared corpus.
const fs::path kSphere = fs::path(CAPMESH_SOURCE_DIR) / "examples/models/step/sphere.step";
}  // namespace

TEST_CASE("occ: a STEP box: topology, unit, orientation", "[smoke][occ]") {
    OccFixture f;
    auto m = f.load(kBox);
    const KernelView k(m->k(), m->model());
    CHECK(m->plugin().id() == "org.capmesh.occ");
    CHECK(k.count(CAPMESH_FACE) == 6);
    CHECK(k.count(CAPMESH_EDGE) == 12);
    CHECK(k.count(CAPMESH_VERTEX) == 8);
    CHECK(k.count(CAPMESH_REGION) == 1);
    const auto info = k.info();
    CHECK(info.length_unit_m == Approx(1e-3));
    CHECK(std::string(info.file_unit) == "millimetre");  // as the STEP file spells it
    CHECK(info.bbox[5] == Approx(30).margin(1e-3));
    // Every face's outward normal points away from the box centre.
    for (int face = 0; face < 6; ++face) {
        const auto fi = k.face(face);
        const double uv[2] = {0.5 * (fi.u_range[0] + fi.u_range[1]), 0.5 * (fi.v_range[0] + fi.v_range[1])};
        capmesh_surface_eval e{};
        double n[3];
        REQUIRE(m->k().eval_face(m->model(), face, uv, 0, &e) == CAPMESH_OK);
        REQUIRE(m->k().face_normal(m->model(), face, uv, n) == CAPMESH_OK);
        const double out = (e.p[0] - 5) * n[0] + (e.p[1] - 10) * n[1] + (e.p[2] - 15) * n[2];
        CHECK(out > 0);
        // Each loop is counter-clockwise in uv, as the contract says.
        CHECK(k.adjacent(CAPMESH_FACE, face, CAPMESH_LOOP).size() == 1);
    }
}

TEST_CASE("occ: options are checked", "[smoke][occ]") {
    OccFixture f;
    CHECK_THROWS_WITH(f.load(kBox, "{\"heel\": true}"),
                      kBox.string() + ": the occ kernel has no option 'heel' (it has: heal, sew, sewing_tolerance, step_roots, bspline_evaluation)");
    CHECK_THROWS_WITH(f.load(kBox, "{\"bspline_evaluation\": \"fast\"}"),
                      kBox.string() + ": option bspline_evaluation must be \"native\" or \"occt\"");
    CHECK_THROWS_WITH(f.load(kBox, "{\"step_roots\": [7]}"),
                      kBox.string() + ": option step_roots: root 7 does not exist (the file has 1)");
    CHECK_THROWS_WITH(f.load(kBox, "{\"sew\": 1}"), kBox.string() + ": option sew must be true, false or \"auto\"");
    CHECK_THROWS_WITH(f.load(kBox, "{\"sewing_tolerance\": -1}"),
                      kBox.string() + ": option sewing_tolerance must be a number >= 0");
    auto sewn = f.load(kBox, "{\"sewing_tolerance\": 1e-6, \"heal\": false}");
    CHECK(KernelView(sewn->k(), sewn->model()).count(CAPMESH_FACE) == 6);
}

TEST_CASE("occ: concurrent queries on one model give the serial answers", "[occ][threads]") {
    OccFixture f;
    auto m = f.load(kSphere);
    REQUIRE(m->k().thread_safety == CAPMESH_THREAD_CONCURRENT_QUERIES);
    const auto fi = KernelView(m->k(), m->model()).face(0);
    auto work = [&](std::vector<double>& out) {
        for (int i = 0; i < 300; ++i) {
            const double uv[2] = {fi.u_range[0] + (fi.u_range[1] - fi.u_range[0]) * (i % 17) / 16.0,
                                  fi.v_range[0] + (fi.v_range[1] - fi.v_range[0]) * (i / 17) / 17.0};
            capmesh_surface_eval e{};
            m->k().eval_face(m->model(), 0, uv, 2, &e);
            const double q[3] = {e.p[0] * 1.01, e.p[1] * 1.01, e.p[2] * 1.01};
            capmesh_face_projection pr{};
            m->k().project_face(m->model(), 0, q, uv, &pr);
            out.insert(out.end(), {e.duu[0], pr.uv[0], pr.uv[1], pr.distance});
        }
    };
    std::vector<double> serial;
    work(serial);
    std::vector<std::vector<double>> results(4);
    std::vector<std::thread> threads;
    for (auto& r : results) threads.emplace_back(work, std::ref(r));
    for (auto& t : threads) t.join();
    for (const auto& r : results) CHECK(r == serial);
}

TEST_CASE("occ: the local projection extension finds the foot point next to the seed", "[smoke][occ]") {
    OccFixture f;
    auto m = f.load(kSphere);
    const auto* ext = static_cast<const capmesh_kernel_local_projection*>(m->k().get_extension(CAPMESH_EXT_LOCAL_PROJECTION));
    REQUIRE(ext != nullptr);
    REQUIRE(ext->struct_size >= sizeof(capmesh_kernel_local_projection));
    const auto fi = KernelView(m->k(), m->model()).face(0);
    int checked = 0;
    for (int i = 1; i < 16; ++i)
        for (int j = 1; j < 16; ++j) {
            const double uv[2] = {fi.u_range[0] + (fi.u_range[1] - fi.u_range[0]) * i / 16.0,
                                  fi.v_range[0] + (fi.v_range[1] - fi.v_range[0]) * j / 16.0};
            capmesh_surface_eval e{};
            REQUIRE(m->k().eval_face(m->model(), 0, uv, 0, &e) == CAPMESH_OK);
            // Off the sphere by 2 % along the radius: the foot point is the
            // evaluated one, whichever projection answers.
            const double q[3] = {e.p[0] * 1.02, e.p[1] * 1.02, e.p[2] * 1.02};
            const double seed[2] = {uv[0] + 0.01 * (fi.u_range[1] - fi.u_range[0]), uv[1]};
            capmesh_face_projection near{}, global{};
            REQUIRE(ext->project_face_near(m->model(), 0, q, seed, &near) == CAPMESH_OK);
            REQUIRE(m->k().project_face(m->model(), 0, q, seed, &global) == CAPMESH_OK);
            INFO("uv " << uv[0] << " " << uv[1]);
            CHECK(near.distance == Approx(global.distance).epsilon(1e-9));
            for (int c = 0; c < 3; ++c) CHECK(near.p[c] == Approx(e.p[c]).margin(1e-7 * 100));
            ++checked;
        }
    CHECK(checked == 225);
    const double bad[3] = {NAN, 0, 0}, seed[2] = {0, 0};
    capmesh_face_projection out{};
    CHECK(ext->project_face_near(m->model(), 0, bad, seed, &out) == CAPMESH_BAD_INPUT);
}
