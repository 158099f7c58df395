// capmesh-bench-eval MODEL MESH.msh --size H: measures one mesh, whichever
// tool wrote it, and prints one JSON object (the benchmark's table row, with
// the defects the judgement finds: bench/mesh_eval.h).
// Exit 0 when measured, 2 for bad input (unreadable mesh or model), 3 when
// no kernel plugin takes the model.
#include "mesh_eval.h"

#include "host_services.h"
#include "model_loader.h"
#include "plugin_search_path.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <iostream>

using namespace capmesh;

int main(int argc, char** argv) {
    CLI::App app{"Measure a surface mesh (MSH 4.1 or 2.2, ASCII) against its CAD model"};
    std::string model_path, mesh_path, kernel;
    double h = 0;
    bool no_geometry = false;
    app.add_option("model", model_path, "The CAD model the mesh was made from")->required();
    app.add_option("mesh", mesh_path, "The mesh file")->required();
    app.add_option("--size", h, "The target size both tools were given")->required()->check(CLI::PositiveNumber);
    app.add_option("--kernel", kernel, "Kernel id or name (default: by the model's extension)");
    double min_size = 0;
    int threads = 1;
    app.add_option("--min-size", min_size, "The run's minimum size (default: the size / 100, as the host's)")
        ->check(CLI::PositiveNumber);
    app.add_option("--threads", threads, "Threads for the geometric checks")->check(CLI::Range(1, 1024));
    app.add_flag("--no-geometry", no_geometry, "Skip the inversion check (no model needed; fast)");
    CLI11_PARSE(app, argc, argv);
    spdlog::set_level(spdlog::level::err);

    bench::SurfaceMesh mesh;
    try {
        mesh = bench::read_msh(mesh_path);
    } catch (const std::exception& e) {
        std::cerr << "capmesh-bench-eval: " << e.what() << "\n";
        return 2;
    }
    host::HostServices services;
    host::PluginRegistry registry(services.table());
    std::unique_ptr<host::LoadedModel> model;
    if (!no_geometry) {
        for (const auto& dir : host::plugin_search_path({})) registry.load_directory(dir);
        try {
            model = host::load_model(registry, model_path, kernel, "");
        } catch (const host::LoadError& e) {
            std::cerr << "capmesh-bench-eval: " << e.what() << "\n";
            return e.exit_code;
        }
    }
    const bench::MeshMeasures r =
        bench::measure_mesh(mesh, h, model ? &model->k() : nullptr, model ? model->model() : nullptr, min_size, threads);
    nlohmann::json defects = nlohmann::json::array();
    for (const auto& d : r.defects)
        defects.push_back({{"class", d.name}, {"count", d.count}, {"what", d.what}, {"face", d.worst.face},
                           {"at", {d.worst.point[0], d.worst.point[1], d.worst.point[2]}}});
    nlohmann::json j = {{"triangles", r.triangles},
                        {"nodes", r.nodes},
                        {"gamma_mean", r.gamma_mean},
                        {"gamma_min", r.gamma_min},
                        {"min_angle_deg", r.min_angle_deg},
                        {"band_share", r.band_share},
                        {"inverted", no_geometry ? nlohmann::json() : nlohmann::json(r.inverted)},
                        {"reversed_surfaces", r.reversed_surfaces},
                        {"unmatched_surfaces", r.unmatched_surfaces},
                        {"open_edges", r.open_edges},
                        {"nonmanifold_edges", r.nonmanifold_edges},
                        {"defects", no_geometry ? nlohmann::json() : defects}};
    std::cout << j.dump() << "\n";
    return 0;
}
