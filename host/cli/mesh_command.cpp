#include "mesh_command.h"
#include "mesher_param.h"

#include "exit_codes.h"
#include "run_job.h"
#include "writers/mesh_formats.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <optional>

namespace capmesh::host {

int run_mesh(const PluginRegistry& registry, const MeshCommandOptions& o, HostServices& services) {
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
    MeshRun run;
    run.source = "mesh";
    run.model = o.model;
    run.kernel = o.kernel;
    run.kernel_options = o.kernel_options;
    run.mesher = o.mesher;
    run.threads = o.threads;
    if (o.msh_parametric && *format != MeshFormat::msh41 && *format != MeshFormat::msh41_binary) {
        std::cerr << "capmesh: mesh: --msh-parametric: only MSH 4.1 carries parametric coordinates, not "
                  << format_name(*format) << "\n";
        return kExitBadInput;
    }
    run.outputs.push_back({o.output, *format, o.msh_parametric});
    run.report = o.report;
    run.pictures = o.pictures;
    if (!o.zoom.empty()) {
        if (o.zoom.size() != 4 || !(o.zoom[3] > 0)) {
            std::cerr << "capmesh: mesh: --zoom: expected X,Y,Z,R (a centre and a positive radius)\n";
            return kExitBadInput;
        }
        if (o.pictures.empty()) {
            std::cerr << "capmesh: mesh: --zoom frames the pictures: give --picture FILE.svg or FILE.png too\n";
            return kExitBadInput;
        }
        run.picture_focus = Focus{{o.zoom[0], o.zoom[1], o.zoom[2]}, o.zoom[3]};
    }
    run.quiet = o.quiet;
    run.isolate = o.isolate;
    if (!o.mesher_options.empty()) {
        run.parameters = nlohmann::json::parse(o.mesher_options, nullptr, false);
        if (!run.parameters.is_object()) {
            std::cerr << "capmesh: mesh: --mesher-options: not a JSON object: " << o.mesher_options << "\n";
            return kExitBadInput;
        }
    }
    for (const std::string& kv : o.params)
        if (const auto wrong = set_mesher_param(run.parameters, kv)) {
            std::cerr << "capmesh: mesh: --param " << kv << ": " << *wrong << "\n";
            return kExitBadInput;
        }
    if (o.min_size > 0 && o.max_size > 0 && o.min_size > o.max_size) {
        std::cerr << "capmesh: mesh: --min-size " << o.min_size << " is larger than --max-size " << o.max_size << "\n";
        return kExitBadInput;
    }
    // The sizes go to every mesher in the standard block (capmesh/mesher.h).
    for (const auto& [value, key] : {std::pair{o.size, "global"}, std::pair{o.min_size, "min"},
                                     std::pair{o.max_size, "max"}, std::pair{o.gradation, "gradation"}})
        if (value > 0) run.sizes[key] = value;
    run.min_size = o.min_size;
    run.strict = o.strict;
    run.max_triangles = o.max_triangles;
    run.time_limit_s = o.time_limit_s;
    return execute_mesh_run(registry, run, services);
}

}  // namespace capmesh::host
