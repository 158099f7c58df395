// Where the host looks for plugins, in priority order (the first plugin with
// a given id wins): folders from --plugin-dir, then CAPMESH_PLUGIN_PATH
// (colon-separated), then the folder beside the executable
// (<prefix>/lib/capmesh/plugins for <prefix>/bin/capmesh), which is where
// both the build tree and an install put the bundled plugins.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace capmesh::host {

struct PluginSearchOptions {
    std::vector<std::filesystem::path> extra_dirs;  // from --plugin-dir, in order
    bool use_environment = true;                    // read CAPMESH_PLUGIN_PATH
    bool use_default_dir = true;                    // the folder beside the executable
};

// The folders to scan, without duplicates (compared after canonicalization).
std::vector<std::filesystem::path> plugin_search_path(const PluginSearchOptions& options);

// <dir of the running executable>/<CAPMESH_PLUGIN_DIR_FROM_BIN>.
std::filesystem::path default_plugin_dir();

}  // namespace capmesh::host
