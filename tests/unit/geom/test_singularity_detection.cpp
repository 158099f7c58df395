// Numerical detection of singularities on any kernel, checked against what
// the NURBS kernel reports on every primitive, and against the known poles
// and apexes of OpenCASCADE's cones and spheres in the corpus.
#include "host_services.h"
#include "model_loader.h"
#include "plugin_registry.h"
#include "geom/singularity_detection.h"

#include "shared_corpus.h"
#include "static_nurbs.h"
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace capmesh;
using namespace capmesh::geom;
namespace fs = std::filesystem;

namespace {

// The OpenCASCADE kernel is a plugin: the corpus case loads it.
host::PluginRegistry& registry() {
    static host::HostServices services;
    static host::PluginRegistry r(services.table());
    static const bool loaded = (r.load_directory(CAPMESH_BUNDLED_PLUGIN_DIR), true);
    (void)loaded;
    return r;
}

int count(const std::vector<capmesh_singularity>& list, capmesh_singularity_kind kind) {
    return static_cast<int>(std::count_if(list.begin(), list.end(), [&](const auto& s) { return s.kind == kind; }));
}

}  // namespace

TEST_CASE("detected singularities agree with the NURBS kernel's on every primitive", "[mesher][singularities][smoke]") {
    int compared = 0;
    for (const auto& e : fs::directory_iterator(fs::path(CAPMESH_SOURCE_DIR) / "examples/models")) {
        if (e.path().extension() != ".json") continue;
        INFO(e.path().filename().string());
        auto model = test::load_nurbs(e.path());
        const KernelView k(model->k(), model->model());
        REQUIRE(k.singularities() != nullptr);
        for (int f = 0; f < k.count(CAPMESH_FACE); ++f) {
            INFO("face " << f);
            const auto reported = k.face_singularities(f);
            const auto found = detect_singularities(k, f);
            for (auto kind : {CAPMESH_SING_DEGENERATE_EDGE, CAPMESH_SING_COLLAPSED_SIDE, CAPMESH_SING_COLLAPSED_POINT})
                CHECK(count(found, kind) == count(reported, kind));
            // Every reported one is found at the same place.
            for (const auto& r : reported) {
                const bool matched = std::any_of(found.begin(), found.end(), [&](const capmesh_singularity& s) {
                    return s.kind == r.kind && s.side == r.side && std::hypot(s.p[0] - r.p[0], s.p[1] - r.p[1]) < 1e-6 &&
                           std::abs(s.p[2] - r.p[2]) < 1e-6 &&
                           std::hypot(s.uv[0] - r.uv[0], s.uv[1] - r.uv[1]) + std::hypot(s.uv_end[0] - r.uv_end[0], s.uv_end[1] - r.uv_end[1]) < 1e-9;
                });
                CHECK(matched);
                ++compared;
            }
        }
    }
    CHECK(compared == 36);  // the fighter alone has 24
}

TEST_CASE("poles and apexes of OpenCASCADE's cones and spheres are found, and none where there is none",
          "[mesher][singularities][corpus]") {
    CAPMESH_SKIP_WITHOUT_CORPUS();
    const fs::path corpus = capmesh::test::shared_geometry();
    struct Case {
        const char* file;
        int degenerate_edges, collapsed_sides, collapsed_points;
    };
    const Case cases[] = {{"gmsh__Cone_1.brep", 1, 1, 0},
                          {"gmsh__full_sphere.brep", 4, 4, 0},  // two B-spline halves, a pole at each end of each
                          {"gmsh__sphere_Rhino3D_default.igs", 2, 2, 0},
                          {"gmsh__Torus_1.brep", 0, 0, 0},
                          {"gmsh__cube_filet.stp", 8, 8, 0}};  // the eight spherical corner blends
    for (const Case& c : cases) {
        INFO(c.file);
        auto model = host::load_model(registry(), (corpus / c.file).string(), "", "");
        const KernelView k(model->k(), model->model());
        int edges = 0, sides = 0, points = 0;
        for (int f = 0; f < k.count(CAPMESH_FACE); ++f) {
            const auto found = detect_singularities(k, f);
            edges += count(found, CAPMESH_SING_DEGENERATE_EDGE);
            sides += count(found, CAPMESH_SING_COLLAPSED_SIDE);
            points += count(found, CAPMESH_SING_COLLAPSED_POINT);
        }
        CHECK(edges == c.degenerate_edges);
        CHECK(sides == c.collapsed_sides);
        CHECK(points == c.collapsed_points);
    }
}
