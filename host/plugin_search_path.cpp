#include "plugin_search_path.h"

#include <cstdlib>
#include <sstream>

#ifndef CAPMESH_PLUGIN_DIR_FROM_BIN
#error "CAPMESH_PLUGIN_DIR_FROM_BIN must be defined by the build"
#endif

namespace capmesh::host {

namespace fs = std::filesystem;

fs::path default_plugin_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    return (exe.parent_path() / CAPMESH_PLUGIN_DIR_FROM_BIN).lexically_normal();
}

std::vector<fs::path> plugin_search_path(const PluginSearchOptions& options) {
    std::vector<fs::path> candidates = options.extra_dirs;
    if (options.use_environment) {
        if (const char* env = std::getenv("CAPMESH_PLUGIN_PATH")) {
            std::stringstream list(env);
            for (std::string dir; std::getline(list, dir, ':');)
                if (!dir.empty()) candidates.emplace_back(dir);
        }
    }
    if (options.use_default_dir) {
        if (fs::path dir = default_plugin_dir(); !dir.empty()) candidates.push_back(dir);
    }
    std::vector<fs::path> result;
    std::vector<fs::path> seen;
    for (const auto& dir : candidates) {
        std::error_code ec;
        fs::path key = fs::weakly_canonical(dir, ec);
        if (ec) key = dir.lexically_normal();
        bool duplicate = false;
        for (const auto& s : seen) duplicate = duplicate || s == key;
        if (duplicate) continue;
        seen.push_back(key);
        result.push_back(dir);
    }
    return result;
}

}  // namespace capmesh::host
