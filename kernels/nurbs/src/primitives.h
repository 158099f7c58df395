// Analytic primitives with deliberately collapsed control points (paper §4, §5):
// each is a valid model with shared topology, watertight where it is closed.
#pragma once

#include "model.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace capmesh::nurbs {

struct PrimitiveInfo {
    std::string kind;
    std::string description;
    std::vector<std::pair<std::string, double>> parameters;  // name and default
};

// Every primitive make_primitive() knows, with its parameters.
const std::vector<PrimitiveInfo>& primitive_catalog();

// Builds a primitive. `params` is a JSON object of numbers overriding the
// defaults. Throws std::invalid_argument for an unknown kind or parameter, or
// a value out of range, with a one-line message.
Model make_primitive(const std::string& kind, const nlohmann::json& params);

}  // namespace capmesh::nurbs
