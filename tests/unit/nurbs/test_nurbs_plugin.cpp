// The NURBS kernel through its C ABI, loaded by the host registry like any plugin.
#include "host_services.h"
#include "plugin_registry.h"
#include "geom/kernel_view.h"

#include <capmesh/capmesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

using capmesh::host::HostServices;
using capmesh::host::PluginRegistry;
using capmesh::sized;
namespace fs = std::filesystem;

namespace {

struct NurbsPlugin {
    HostServices services;
    PluginRegistry registry{services.table()};
    const capmesh_kernel* k = nullptr;

    NurbsPlugin() {
        registry.load_directory(CAPMESH_BUNDLED_PLUGIN_DIR);
        const auto* p = registry.find("org.capmesh.nurbs", CAPMESH_PLUGIN_KERNEL);
        REQUIRE(p != nullptr);
        k = p->kernel;
    }
    capmesh_model* load(const char* example) const {
        capmesh_model* m = nullptr;
        const std::string path = (fs::path(CAPMESH_SOURCE_DIR) / "examples/models" / example).string();
        REQUIRE(k->load_file(path.c_str(), "{}", &m) == CAPMESH_OK);
        return m;
    }
    std::vector<int32_t> adjacent(const capmesh_model* m, capmesh_kind from, int32_t i, capmesh_kind to) const {
        size_t total = 0;
        REQUIRE(k->adjacent(m, {from, i}, to, nullptr, 0, &total) == CAPMESH_OK);
        std::vector<int32_t> out(total);
        REQUIRE(k->adjacent(m, {from, i}, to, out.data(), out.size(), &total) == CAPMESH_OK);
        return out;
    }
};


}  // namespace

TEST_CASE("nurbs plugin: topology of the sphere through the ABI", "[smoke][nurbs][abi]") {
    NurbsPlugin p;
    capmesh_model* m = p.load("sphere.json");
    int32_t n = 0;
    REQUIRE(p.k->count(m, CAPMESH_FACE, &n) == CAPMESH_OK);
    CHECK(n == 1);
    REQUIRE(p.k->count(m, CAPMESH_EDGE, &n) == CAPMESH_OK);
    CHECK(n == 3);
    const auto coedges = p.adjacent(m, CAPMESH_LOOP, 0, CAPMESH_COEDGE);
    REQUIRE(coedges.size() == 4);
    int seams = 0, degenerate = 0;
    for (int32_t c : coedges) {
        auto ci = sized<capmesh_coedge_info>();
        REQUIRE(p.k->coedge_info(m, c, &ci) == CAPMESH_OK);
        auto ei = sized<capmesh_edge_info>();
        REQUIRE(p.k->edge_info(m, ci.edge, &ei) == CAPMESH_OK);
        seams += ci.seam_partner >= 0;
        degenerate += ei.degenerate;
        if (ei.degenerate) CHECK(ei.curve == CAPMESH_GEOM_NONE);
    }
    CHECK(seams == 2);
    CHECK(degenerate == 2);
    CHECK(p.adjacent(m, CAPMESH_FACE, 0, CAPMESH_VERTEX).size() == 2);
    CHECK(p.adjacent(m, CAPMESH_VERTEX, 0, CAPMESH_FACE) == std::vector<int32_t>{0});
    auto fi = sized<capmesh_face_info>();
    REQUIRE(p.k->face_info(m, 0, &fi) == CAPMESH_OK);
    CHECK(fi.periodic_u == 1);
    CHECK(fi.period_u == Approx(1.0));
    CHECK(fi.periodic_v == 0);
    p.k->release_model(m);
}

TEST_CASE("nurbs plugin: singularities extension and regularized normal at a pole", "[smoke][nurbs][abi]") {
    NurbsPlugin p;
    capmesh_model* m = p.load("octant.json");
    const auto* ext = static_cast<const capmesh_kernel_singularities*>(p.k->get_extension(CAPMESH_EXT_SINGULARITIES));
    REQUIRE(ext != nullptr);
    size_t total = 0;
    REQUIRE(ext->face_singularities(m, 0, nullptr, 0, &total) == CAPMESH_OK);
    std::vector<capmesh_singularity> list(total);
    REQUIRE(ext->face_singularities(m, 0, list.data(), list.size(), &total) == CAPMESH_OK);
    bool side = false;
    for (const auto& s : list)
        if (s.kind == CAPMESH_SING_COLLAPSED_SIDE) {
            side = true;
            CHECK(s.side == CAPMESH_SIDE_VMAX);
            CHECK(s.p[2] == Approx(1.0));
        }
    CHECK(side);
    // At the pole du x dv vanishes: the normal is the limit, flagged as degraded.
    const double pole[2] = {0.5, 1.0};
    double n[3];
    CHECK(p.k->face_normal(m, 0, pole, n) == CAPMESH_DEGRADED);
    CHECK(n[2] == Approx(1.0).epsilon(1e-6));
    const double regular[2] = {0.5, 0.5};
    CHECK(p.k->face_normal(m, 0, regular, n) == CAPMESH_OK);
    p.k->release_model(m);
}

TEST_CASE("nurbs plugin: errors are statuses with a located message, never exceptions", "[smoke][nurbs][abi]") {
    NurbsPlugin p;
    capmesh_model* m = nullptr;
    const std::string bad = (fs::path(CAPMESH_SOURCE_DIR) / "tests/data/bad_models/12_missing_vertex.json").string();
    CHECK(p.k->load_file(bad.c_str(), nullptr, &m) == CAPMESH_BAD_INPUT);
    CHECK(std::string(p.k->last_error()) == bad + ": /edges/1/vertices/1: vertex 9 does not exist (the model has 2 vertices)");
    CHECK(p.k->load_file("/no/such/file.json", nullptr, &m) == CAPMESH_BAD_INPUT);
    CHECK(std::string(p.k->last_error()) == "/no/such/file.json: /: cannot open the file");
    const char text[] = "{\"format\": \"capmesh-nurbs\"";
    CHECK(p.k->load_memory(text, sizeof text - 1, "inline", nullptr, &m) == CAPMESH_BAD_INPUT);
    CHECK_THAT(std::string(p.k->last_error()), Catch::StartsWith("inline: line 1, column"));
    m = p.load("cone.json");
    capmesh_model* other = nullptr;
    const std::string cone = (fs::path(CAPMESH_SOURCE_DIR) / "examples/models/cone.json").string();
    CHECK(p.k->load_file(cone.c_str(), "{\"heal\": true}", &other) == CAPMESH_BAD_INPUT);
    CHECK(std::string(p.k->last_error()) == cone + ": the nurbs kernel has no option 'heal'");
    auto fi = sized<capmesh_face_info>();
    CHECK(p.k->face_info(m, 5, &fi) == CAPMESH_BAD_INPUT);
    CHECK(std::string(p.k->last_error()) == "no face 5 (the model has 1)");
    capmesh_curve_eval ce{};
    CHECK(p.k->eval_edge(m, 0, 7.0, 0, &ce) == CAPMESH_DEGRADED);  // clamped into the range
    p.k->release_model(m);
}

TEST_CASE("nurbs plugin: concurrent queries on one model give the serial answers", "[nurbs][abi][threads]") {
    NurbsPlugin p;
    capmesh_model* m = p.load("blade.json");
    REQUIRE(p.k->thread_safety == CAPMESH_THREAD_CONCURRENT_QUERIES);
    auto work = [&](std::vector<double>& out) {
        for (int i = 0; i < 400; ++i) {
            const double uv[2] = {(i % 20) / 19.0, (i / 20) / 19.0};
            capmesh_surface_eval e{};
            p.k->eval_face(m, 0, uv, 2, &e);
            const double q[3] = {e.p[0] + 0.01, e.p[1], e.p[2]};
            capmesh_face_projection pr{};
            p.k->project_face(m, 0, q, uv, &pr);
            out.push_back(pr.uv[0]);
            out.push_back(pr.uv[1]);
            out.push_back(pr.distance);
        }
    };
    std::vector<double> serial;
    work(serial);
    std::vector<std::vector<double>> results(4);
    std::vector<std::thread> threads;
    for (auto& r : results) threads.emplace_back(work, std::ref(r));
    for (auto& t : threads) t.join();
    for (const auto& r : results) CHECK(r == serial);
    p.k->release_model(m);
}

TEST_CASE("nurbs plugin: the model factory makes every primitive", "[smoke][nurbs][abi]") {
    NurbsPlugin p;
    const auto* f = static_cast<const capmesh_kernel_model_factory*>(p.k->get_extension(CAPMESH_EXT_MODEL_FACTORY));
    REQUIRE(f != nullptr);
    for (const char* kind : {"cone", "sphere", "octant", "triangle", "blade", "cylinder", "torus", "plane", "fighter"}) {
        const char* text = nullptr;
        size_t size = 0;
        REQUIRE(f->make(kind, nullptr, &text, &size) == CAPMESH_OK);
        capmesh_model* m = nullptr;
        CHECK(p.k->load_memory(text, size, kind, nullptr, &m) == CAPMESH_OK);
        p.k->release_model(m);
    }
    const char* text = nullptr;
    size_t size = 0;
    CHECK(f->make("cone", "{\"radius\": 0}", &text, &size) == CAPMESH_BAD_INPUT);
    CHECK(std::string(p.k->last_error()) == "parameter 'radius' of 'cone' must be positive");
}
