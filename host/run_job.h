// Running one meshing job: load the model through its kernel, check the
// mesher parameters against the plugin's own schema, mesh, measure, and
// write every output atomically. `capmesh mesh` and `capmesh run` both end
// here, so they behave the same.
#pragma once

#include "host_services.h"
#include "geom/kernel_view.h"
#include "model_loader.h"
#include "plugin_registry.h"
#include "writers/mesh_formats.h"

#include "picture.h"
#include "run_outcome.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace capmesh::host {

struct MeshOutputSpec {
    std::string path;
    MeshFormat format = MeshFormat::msh41;
    bool parametric = false;  // MSH 4.1: nodes carry their parametric coordinates
};

struct MeshRun {
    std::string source;            // for messages: "mesh" or the job file's path
    std::string model, kernel;     // kernel: id, short name, or empty (by extension)
    std::string kernel_options;    // JSON text, or empty
    std::string mesher = "afront";
    nlohmann::json parameters = nlohmann::json::object();  // the mesher's own
    nlohmann::json sizes = nlohmann::json::object();       // the standard sizes block (capmesh/mesher.h)
    int threads = 1;
    std::vector<MeshOutputSpec> outputs;
    std::string report;            // report.json path, or empty
    std::vector<std::string> pictures;  // .svg or .png pictures of the mesh
    std::optional<Focus> picture_focus; // the pictures show only this neighbourhood
    bool quiet = false;
    double max_triangles = 50e6;   // refused before meshing when the estimate is above
    double time_limit_s = 0;       // > 0: stop (nothing written, exit 4) after this long
    bool isolate = false;          // plugin work in a child process (a crash: exit 3, host alive)
    bool strict = false;           // a degraded mesh is a failure: nothing written, exit 4
    double min_size = 0;           // the run's minimum size (--min-size, sizes.min); 0: global size / 100
};

// The global size the run asks for: sizes.global, else the sizes contract's
// default, 1/50 of the bounding-box diagonal.
double global_size(const capmesh::KernelView& view, const MeshRun& run);
// The run's minimum size: the one asked for, else the global size / 100.
// The measure calls a sliver forced where a face is narrower than half of it.
double minimum_size(const capmesh::KernelView& view, const MeshRun& run);
// Why the run would make more triangles than its limit, or nothing.
std::optional<std::string> over_triangle_limit(const capmesh::KernelView& view, const MeshRun& run);

// Everything of a run that calls plugin code (load, mesh, measure, report),
// nothing written or printed: the mesh, the report, the summary, and on
// stderr_text the lines to say, the last one saying why when the run failed
// (exit_code other than kExitOk and kExitDegraded). The library's and the
// Python module's entry point; `outputs` only name the summary's lines.
RunOutcome compute_mesh_run(const PluginRegistry& registry, const MeshRun& run, HostServices& services);
// The same on a model already loaded (run.model, run.kernel and
// run.kernel_options then only name it in messages and the report).
RunOutcome compute_mesh_run(const PluginRegistry& registry, const LoadedModel& model, const MeshRun& run,
                            HostServices& services);

// A whole run, outputs written atomically: the process exit code
// (host/exit_codes.h), the summary for stdout (empty when quiet) and one line
// per problem for stderr. Nothing is printed.
struct RunLines {
    int exit_code = 0;
    std::string stdout_text, stderr_text;
};
RunLines execute_mesh_run(const PluginRegistry& registry, const MeshRun& run, HostServices& services);

}  // namespace capmesh::host
