#include "mesh_command.h"

#include "atomic_file.h"
#include "exit_codes.h"
#include "mesh_data.h"
#include "mesh_quality.h"
#include "kernel_view.h"
#include "model_loader.h"
#include "report.h"
#include "writers/mesh_formats.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

namespace capmesh::host {

int run_mesh(const PluginRegistry& registry, const MeshCommandOptions& o, const capmesh_host* host) {
    namespace fs = std::filesystem;
    if (o.output.empty()) {
        std::cerr << "capmesh: mesh: give the output file with -o FILE\n";
        return kExitBadInput;
    }
    std::optional<MeshFormat> format =
        o.format.empty() ? format_from_extension(o.output) : format_from_name(o.format);
    if (!format) {
        if (o.format.empty())
            std::cerr << "capmesh: mesh: " << o.output
                      << ": cannot tell the format from the extension (.msh, .vtu, .stl, .obj); give --format\n";
        else
            std::cerr << "capmesh: mesh: --format " << o.format << ": unknown format (known: " << format_names() << ")\n";
        return kExitBadInput;
    }
    if (!fs::is_directory(fs::absolute(o.output).parent_path())) {
        std::cerr << "capmesh: mesh: " << o.output << ": the output folder does not exist\n";
        return kExitBadInput;
    }
    std::error_code ec;
    if (fs::exists(o.output, ec) && fs::equivalent(o.output, o.model, ec)) {
        std::cerr << "capmesh: mesh: the output " << o.output << " is the input model\n";
        return kExitBadInput;
    }
    const LoadedPlugin* mesher = registry.find(o.mesher, CAPMESH_PLUGIN_MESHER);
    if (!mesher) {
        std::cerr << "capmesh: mesh: no mesher plugin '" << o.mesher << "' is loaded (see capmesh plugins)\n";
        return kExitPluginError;
    }
    std::unique_ptr<LoadedModel> model;
    try {
        model = load_model(registry, o.model, o.kernel, o.kernel_options);
    } catch (const LoadError& e) {
        std::cerr << "capmesh: " << e.what() << "\n";
        return e.exit_code;
    }
    nlohmann::json params = nlohmann::json::object();
    if (!o.mesher_options.empty()) {
        params = nlohmann::json::parse(o.mesher_options, nullptr, false);
        if (!params.is_object()) {
            std::cerr << "capmesh: mesh: --mesher-options: not a JSON object: " << o.mesher_options << "\n";
            return kExitBadInput;
        }
    }
    for (const std::string& kv : o.params) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) {
            std::cerr << "capmesh: mesh: --param " << kv << ": expected KEY=VALUE\n";
            return kExitBadInput;
        }
        const std::string value = kv.substr(eq + 1);
        nlohmann::json v = nlohmann::json::parse(value, nullptr, false);
        params[kv.substr(0, eq)] = v.is_discarded() ? nlohmann::json(value) : v;
    }
    if (o.size > 0) params["size"] = o.size;
    const std::string params_text = params.dump();
    MeshData data;
    const capmesh_mesh_sink sink = make_sink(data);
    capmesh_mesh_request request{};
    request.struct_size = sizeof request;
    request.kernel = &model->k();
    request.model = model->model();
    request.parameters_json = params_text.c_str();
    request.host = host;
    request.threads = std::max(1, o.threads);
    char message[1024] = "";
    const auto start = std::chrono::steady_clock::now();
    const capmesh_status status = mesher->mesher->mesh(&request, &sink, message, sizeof message);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (status == CAPMESH_CANCELLED) {
        std::cerr << "capmesh: mesh: interrupted; nothing written\n";
        return kExitInterrupted;
    }
    if (!CAPMESH_SUCCEEDED(status)) {
        std::cerr << "capmesh: mesh: " << o.model << ": " << message << "\n";
        return status == CAPMESH_BAD_INPUT ? kExitBadInput : kExitMeshingFailed;
    }
    ModelCounts counts;
    int32_t n = 0;
    model->k().count(model->model(), CAPMESH_VERTEX, &n);
    counts.vertices = n;
    model->k().count(model->model(), CAPMESH_EDGE, &n);
    counts.edges = n;
    model->k().count(model->model(), CAPMESH_FACE, &n);
    counts.faces = n;
    MeshOutput output{data, counts, {}};
    const capmesh::KernelView view(model->k(), model->model());
    for (int f = 0; f < counts.faces; ++f) output.face_names.push_back(view.name(CAPMESH_FACE, f));
    try {
        write_file_atomically(o.output, render_mesh(output, *format));
    } catch (const std::exception& e) {
        std::cerr << "capmesh: mesh: " << e.what() << "\n";
        return kExitBadInput;
    }
    double h = o.size;
    if (!(h > 0)) {  // the mesher's documented default: 1/50 of the bounding-box diagonal
        auto info = capmesh::sized<capmesh_model_info>();
        model->k().model_info(model->model(), &info);
        h = std::sqrt(std::pow(info.bbox[3] - info.bbox[0], 2) + std::pow(info.bbox[4] - info.bbox[1], 2) +
                      std::pow(info.bbox[5] - info.bbox[2], 2)) / 50;
    }
    const MeshQuality q = measure(data, model->k(), model->model(), h);
    std::printf("%s: %zu triangles, %zu nodes in %.3f s; min angle %.2f deg, gamma mean %.4f min %.4f; %zu inverted, %zu open edges\n",
                o.output.c_str(), q.triangles, q.nodes, seconds, q.min_angle_deg, q.gamma_mean, q.gamma_min, q.inverted,
                q.open_edges);
    RunInfo run;
    run.model = o.model;
    run.kernel = model->plugin().descriptor->id;
    run.mesher = mesher->descriptor->id;
    run.size = h;
    run.seconds = seconds;
    run.threads = std::max(1, o.threads);
    run.status = status == CAPMESH_DEGRADED ? "degraded" : "ok";
    run.message = message;
    std::printf("%s", summary_table(run, q).c_str());
    if (!o.report.empty()) {
        try {
            write_file_atomically(o.report, make_report(run, q, data).dump(2) + "\n");
        } catch (const std::exception& e) {
            std::cerr << "capmesh: mesh: " << e.what() << "\n";
            return kExitBadInput;
        }
    }
    if (status == CAPMESH_DEGRADED) {
        std::cerr << "capmesh: mesh: degraded: " << message << "\n";
        return kExitDegraded;
    }
    return kExitOk;
}

}  // namespace capmesh::host
