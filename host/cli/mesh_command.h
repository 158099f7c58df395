// `capmesh mesh MODEL --size H -o out.msh [--threads N] [--kernel ID] [--mesher ID]`
#pragma once

#include <capmesh/host.hpp>

#include <string>
#include <vector>

namespace capmesh::host {

struct MeshCommandOptions {
    std::string model, output, kernel, kernel_options, mesher = "afront";
    std::string format;                  // empty: from the output's extension
    bool msh_parametric = false;         // MSH 4.1 nodes with their parametric coordinates
    std::string report;                  // report.json path, or empty
    std::vector<std::string> pictures;   // --picture FILE.svg|png
    std::vector<double> zoom;            // --zoom X,Y,Z,R: the pictures show only that neighbourhood
    double max_triangles = 50e6;
    double time_limit_s = 0;
    std::string mesher_options;          // a JSON object of mesher parameters
    std::vector<std::string> params;     // KEY=VALUE, VALUE read as JSON when it parses
    double size = 0, min_size = 0, max_size = 0, gradation = 0;  // 0: not given
    int threads = 1;
    bool strict = false;                 // --strict: a degraded mesh is exit 4, nothing written
    bool isolate = false;
};

// The whole run through the library; the options' problems as a refused run.
capmesh::RunResult run_mesh(capmesh::Session& session, const MeshCommandOptions& options, const capmesh::ProgressFn& progress);

}  // namespace capmesh::host
