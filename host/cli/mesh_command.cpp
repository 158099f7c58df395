#include "mesh_command.h"
#include "mesher_param.h"

#include "exit_codes.h"
#include "writers/mesh_formats.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <sstream>

namespace capmesh::host {

capmesh::RunResult run_mesh(capmesh::Session& session, const MeshCommandOptions& o, const capmesh::ProgressFn& progress) {
    namespace fs = std::filesystem;
    auto refuse = [](const std::string& line) { return capmesh::RunResult{kExitBadInput, "", "capmesh: mesh: " + line + "\n"}; };
    if (o.output.empty()) return refuse("give the output file with -o FILE");
    std::optional<MeshFormat> format =
        o.format.empty() ? format_from_extension(o.output) : format_from_name(o.format);
    if (!format)
        return refuse(o.format.empty() ? o.output + ": cannot tell the format from the extension (.msh, .vtu, .stl, .obj); give --format"
                                       : "--format " + o.format + ": unknown format (known: " + format_names() + ")");
    if (!fs::is_directory(fs::absolute(o.output).parent_path())) return refuse(o.output + ": the output folder does not exist");
    capmesh::RunRequest run;
    run.model = o.model;
    run.kernel = o.kernel;
    run.kernel_options = o.kernel_options;
    capmesh::MeshSettings& settings = run.settings;
    settings.mesher = o.mesher;
    settings.threads = o.threads;
    settings.progress = progress;
    if (o.msh_parametric && *format != MeshFormat::msh41 && *format != MeshFormat::msh41_binary)
        return refuse(std::string("--msh-parametric: only MSH 4.1 carries parametric coordinates, not ") + format_name(*format));
    run.outputs.push_back({o.output, format_name(*format), o.msh_parametric});
    run.report = o.report;
    run.pictures = o.pictures;
    if (!o.zoom.empty()) {
        if (o.zoom.size() != 4 || !(o.zoom[3] > 0)) return refuse("--zoom: expected X,Y,Z,R (a centre and a positive radius)");
        if (o.pictures.empty()) return refuse("--zoom frames the pictures: give --picture FILE.svg or FILE.png too");
        run.zoom = o.zoom;
    }
    run.isolate = o.isolate;
    nlohmann::json parameters = nlohmann::json::object();
    if (!o.mesher_options.empty()) {
        parameters = nlohmann::json::parse(o.mesher_options, nullptr, false);
        if (!parameters.is_object()) return refuse("--mesher-options: not a JSON object: " + o.mesher_options);
    }
    for (const std::string& kv : o.params)
        if (const auto wrong = set_mesher_param(parameters, kv)) return refuse("--param " + kv + ": " + *wrong);
    settings.parameters_json = parameters.dump();
    if (o.min_size > 0 && o.max_size > 0 && o.min_size > o.max_size) {
        std::ostringstream line;
        line << "--min-size " << o.min_size << " is larger than --max-size " << o.max_size;
        return refuse(line.str());
    }
    // The sizes go to every mesher in the standard block (capmesh/mesher.h).
    nlohmann::json sizes = nlohmann::json::object();
    for (const auto& [value, key] : {std::pair{o.size, "global"}, std::pair{o.min_size, "min"},
                                     std::pair{o.max_size, "max"}, std::pair{o.gradation, "gradation"}})
        if (value > 0) sizes[key] = value;
    settings.sizes_json = sizes.dump();
    settings.strict = o.strict;
    settings.max_triangles = o.max_triangles;
    settings.time_limit_s = o.time_limit_s;
    return session.run(run);
}

}  // namespace capmesh::host
