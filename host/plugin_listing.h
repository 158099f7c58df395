// The loaded and the rejected plugins as JSON (`capmesh plugins --json`):
// {"host": {version, abi}, "plugins": [...], "rejected": [{path, reason}]}.
#pragma once

#include "plugin_registry.h"

#include <nlohmann/json_fwd.hpp>

namespace capmesh::host {

nlohmann::json plugins_json(const PluginRegistry& registry);

}  // namespace capmesh::host
