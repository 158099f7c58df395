// Drives the third-party C sphere kernel through the registry and the raw C
// ABI: proves that a plugin built from the public headers alone can be loaded,
// queried and evaluated, and that its answers honour the kernel contract.
#include "host_services.h"
#include "plugin_registry.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

using capmesh::host::HostServices;
using capmesh::host::PluginRegistry;
namespace fs = std::filesystem;

namespace {

struct SphereFixture {
    HostServices services;
    PluginRegistry registry{services.table()};
    const capmesh_kernel* k = nullptr;
    capmesh_model* model = nullptr;
    fs::path file = fs::temp_directory_path() / "capmesh_test_radius2.sphere";

    SphereFixture() {
        registry.load_directory(fs::path(CAPMESH_TEST_PLUGIN_ROOT) / "sphere");
        REQUIRE(registry.plugins().size() == 1);
        k = registry.plugins()[0].kernel;
        std::ofstream(file) << "radius 2\n";
        REQUIRE(k->load_file(file.c_str(), nullptr, &model) == CAPMESH_OK);
    }
    ~SphereFixture() { k->release_model(model); }

    std::vector<int32_t> adjacent(capmesh_kind from, int32_t index, capmesh_kind to) const {
        size_t total = 0;
        REQUIRE(k->adjacent(model, {from, index}, to, nullptr, 0, &total) == CAPMESH_OK);
        std::vector<int32_t> out(total);
        REQUIRE(k->adjacent(model, {from, index}, to, out.data(), out.size(), &total) == CAPMESH_OK);
        return out;
    }
    std::array<double, 2> pcurve_point(int32_t coedge, double t) const {
        capmesh_pcurve_eval e{};
        REQUIRE(k->eval_pcurve(model, coedge, t, 0, &e) == CAPMESH_OK);
        return {e.uv[0], e.uv[1]};
    }
};

// A C out-struct with its struct_size set, as the ABI asks callers to do.
template <class T>
T sized() {
    T value{};
    value.struct_size = sizeof(T);
    return value;
}

double dist3(const double* a, const double* b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

TEST_CASE("sphere kernel: loops are closed in uv and pcurves lie on their edges", "[smoke][kernel]") {
    SphereFixture f;
    const auto loops = f.adjacent(CAPMESH_FACE, 0, CAPMESH_LOOP);
    REQUIRE(loops.size() == 1);
    const auto coedges = f.adjacent(CAPMESH_LOOP, loops[0], CAPMESH_COEDGE);
    REQUIRE(coedges.size() == 4);
    for (size_t i = 0; i < coedges.size(); ++i) {
        auto ci = sized<capmesh_coedge_info>(), next = sized<capmesh_coedge_info>();
        REQUIRE(f.k->coedge_info(f.model, coedges[i], &ci) == CAPMESH_OK);
        REQUIRE(f.k->coedge_info(f.model, coedges[(i + 1) % 4], &next) == CAPMESH_OK);
        auto ei = sized<capmesh_edge_info>(), en = sized<capmesh_edge_info>();
        REQUIRE(f.k->edge_info(f.model, ci.edge, &ei) == CAPMESH_OK);
        REQUIRE(f.k->edge_info(f.model, next.edge, &en) == CAPMESH_OK);
        const double end_t = ci.sense > 0 ? ei.t_range[1] : ei.t_range[0];
        const double start_t = next.sense > 0 ? en.t_range[0] : en.t_range[1];
        const auto a = f.pcurve_point(coedges[i], end_t);
        const auto b = f.pcurve_point(coedges[(i + 1) % 4], start_t);
        CHECK(std::hypot(a[0] - b[0], a[1] - b[1]) < 1e-12);
        // Sampled along the coedge, the surface at the pcurve is the edge's 3D point.
        for (int s = 0; s <= 8; ++s) {
            const double t = ei.t_range[0] + (ei.t_range[1] - ei.t_range[0]) * s / 8.0;
            const auto uv = f.pcurve_point(coedges[i], t);
            capmesh_surface_eval se{};
            capmesh_curve_eval ce{};
            REQUIRE(f.k->eval_face(f.model, 0, uv.data(), 0, &se) == CAPMESH_OK);
            REQUIRE(f.k->eval_edge(f.model, ci.edge, t, 0, &ce) == CAPMESH_OK);
            CHECK(dist3(se.p, ce.p) < 1e-12);
        }
    }
    auto seam = sized<capmesh_coedge_info>();
    REQUIRE(f.k->coedge_info(f.model, 1, &seam) == CAPMESH_OK);
    CHECK(seam.seam_partner == 3);
}

TEST_CASE("sphere kernel: derivatives match finite differences; projection round-trips", "[smoke][kernel]") {
    SphereFixture f;
    const double h = 1e-6;
    for (double u : {0.3, 2.0, 5.9}) {
        for (double v : {-1.2, 0.0, 0.7}) {
            const double uv[2] = {u, v};
            capmesh_surface_eval e{}, eu{}, ev{};
            REQUIRE(f.k->eval_face(f.model, 0, uv, 2, &e) == CAPMESH_OK);
            const double uvu[2] = {u + h, v}, uvv[2] = {u, v + h};
            REQUIRE(f.k->eval_face(f.model, 0, uvu, 1, &eu) == CAPMESH_OK);
            REQUIRE(f.k->eval_face(f.model, 0, uvv, 1, &ev) == CAPMESH_OK);
            for (int c = 0; c < 3; ++c) {
                CHECK((eu.p[c] - e.p[c]) / h == Approx(e.du[c]).margin(1e-5));
                CHECK((ev.p[c] - e.p[c]) / h == Approx(e.dv[c]).margin(1e-5));
                CHECK((eu.du[c] - e.du[c]) / h == Approx(e.duu[c]).margin(1e-5));
                CHECK((ev.dv[c] - e.dv[c]) / h == Approx(e.dvv[c]).margin(1e-5));
                CHECK((ev.du[c] - e.du[c]) / h == Approx(e.duv[c]).margin(1e-5));
            }
            capmesh_face_projection pr{};
            REQUIRE(f.k->project_face(f.model, 0, e.p, uv, &pr) == CAPMESH_OK);
            CHECK(dist3(pr.p, e.p) < 1e-9);
            CHECK(pr.distance < 1e-9);
        }
    }
}

TEST_CASE("sphere kernel: poles give a degraded but correct normal; bad input is refused", "[smoke][kernel]") {
    SphereFixture f;
    const double north[2] = {1.0, M_PI / 2};
    double n[3];
    CHECK(f.k->face_normal(f.model, 0, north, n) == CAPMESH_DEGRADED);
    CHECK(n[2] == Approx(1.0));
    auto pole = sized<capmesh_edge_info>();
    REQUIRE(f.k->edge_info(f.model, 2, &pole) == CAPMESH_OK);
    CHECK(pole.degenerate != 0);
    CHECK(pole.curve == CAPMESH_GEOM_NONE);
    capmesh_curve_eval ce{};
    REQUIRE(f.k->eval_edge(f.model, 2, 1.0, 1, &ce) == CAPMESH_OK);
    CHECK(ce.p[2] == Approx(2.0));
    CHECK(ce.d1[0] == 0.0);

    auto fi = sized<capmesh_face_info>();
    CHECK(f.k->face_info(f.model, 7, &fi) == CAPMESH_BAD_INPUT);
    CHECK(std::string(f.k->last_error()) == "no such face");

    const fs::path bad = fs::temp_directory_path() / "capmesh_test_bad.sphere";
    std::ofstream(bad) << "radius -1\n";
    capmesh_model* model = nullptr;
    CHECK(f.k->load_file(bad.c_str(), nullptr, &model) == CAPMESH_BAD_INPUT);
    CHECK(std::string(f.k->last_error()) == bad.string() + ":1: expected 'radius <positive number>'");
}
