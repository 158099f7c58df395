// `capmesh mesh MODEL --size H -o out.msh [--threads N] [--kernel ID] [--mesher ID]`
#pragma once

#include "plugin_registry.h"

#include <string>

namespace capmesh::host {

struct MeshCommandOptions {
    std::string model, output, kernel, kernel_options, mesher = "afront";
    double size = 0;
    int threads = 1;
    bool quiet = false;
};

int run_mesh(const PluginRegistry& registry, const MeshCommandOptions& options, const capmesh_host* host);

}  // namespace capmesh::host
