// One `--param KEY=VALUE` of the command line into the mesher's parameters.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace capmesh::host {

// Sets KEY to VALUE in `parameters`. VALUE is read as JSON (true, 3, "x",
// {...}) and kept as a string when it is not JSON. A dotted KEY names a member
// of an object parameter: `singularities.layers=false`. Returns what is wrong
// with `kv` (no '=', an empty key or key part, a part that is not an object),
// or nothing when it was set.
std::optional<std::string> set_mesher_param(nlohmann::json& parameters, const std::string& kv);

}  // namespace capmesh::host
