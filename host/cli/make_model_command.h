// `capmesh make-model KIND [--NAME VALUE ...] -o FILE`: writes one of a
// kernel's parametrised models (the NURBS primitives) through the kernel's
// model-factory extension. `--list` prints the catalogue.
#pragma once

#include <capmesh/host.hpp>

#include <string>
#include <vector>

namespace capmesh::host {

struct MakeModelOptions {
    std::string kind;
    std::vector<std::string> params;  // "--name value" pairs, as typed
    std::string output;
    std::string kernel = "nurbs";
    bool list = false;
};

int run_make_model(capmesh::Session& session, const MakeModelOptions& options);

}  // namespace capmesh::host
