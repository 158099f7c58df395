// `capmesh plugins [--json]`: what was loaded, from where, and what was
// rejected and why, from the library's listing (Session::plugins_json).
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>

namespace capmesh::host {

void print_plugins_table(const nlohmann::json& listing, std::ostream& out);

}  // namespace capmesh::host
