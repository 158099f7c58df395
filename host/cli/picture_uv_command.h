// `capmesh picture-uv MODEL --face ID -o uv.svg [--size H] [--param K=V] [--window U0,U1,V0,V1]`:
// meshes one face and draws its mesh in the parametric plane.
#pragma once

#include "plugin_registry.h"

#include <string>
#include <vector>

namespace capmesh::host {

struct PictureUvOptions {
    std::string model, output, kernel, kernel_options, mesher = "afront";
    int face = -1;
    double size = 0;
    std::vector<std::string> params;
    std::vector<double> window;  // --window U0,U1,V0,V1: only that part of the plane
};

int run_picture_uv(const PluginRegistry& registry, const PictureUvOptions& options, const capmesh_host* host);

}  // namespace capmesh::host
