// Running one meshing job: load the model through its kernel, check the
// mesher parameters against the plugin's own schema, mesh, measure, and
// write every output atomically. `capmesh mesh` and `capmesh run` both end
// here, so they behave the same.
#pragma once

#include "plugin_registry.h"
#include "writers/mesh_formats.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace capmesh::host {

struct MeshOutputSpec {
    std::string path;
    MeshFormat format = MeshFormat::msh41;
};

struct MeshRun {
    std::string source;            // for messages: "mesh" or the job file's path
    std::string model, kernel;     // kernel: id, short name, or empty (by extension)
    std::string kernel_options;    // JSON text, or empty
    std::string mesher = "afront";
    nlohmann::json parameters = nlohmann::json::object();
    int threads = 1;
    std::vector<MeshOutputSpec> outputs;
    std::string report;            // report.json path, or empty
    std::vector<std::string> pictures;  // .svg or .png pictures of the mesh
    bool quiet = false;
};

// Returns the process exit code (host/exit_codes.h) and prints one line per
// problem on stderr.
int execute_mesh_run(const PluginRegistry& registry, const MeshRun& run, const capmesh_host* host);

}  // namespace capmesh::host
