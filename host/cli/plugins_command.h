// `capmesh plugins [--json]`: what was loaded, from where, and what was rejected and why.
#pragma once

#include "plugin_registry.h"

#include <ostream>

namespace capmesh::host {

void print_plugins_table(const PluginRegistry& registry, std::ostream& out);
void print_plugins_json(const PluginRegistry& registry, std::ostream& out);

}  // namespace capmesh::host
