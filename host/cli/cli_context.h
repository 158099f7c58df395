// Options every subcommand shares, and the loaded plugin registry they use.
#pragma once

#include "host_services.h"
#include "plugin_registry.h"
#include "plugin_search_path.h"

#include <memory>
#include <string>
#include <vector>

namespace capmesh::host {

struct GlobalOptions {
    std::vector<std::string> plugin_dirs;  // --plugin-dir, repeatable
    bool no_default_plugins = false;       // --no-default-plugins: only --plugin-dir and the environment
    int verbosity = 0;                     // -v count
    bool quiet = false;                    // -q
    std::string log_file;                  // --log-file
    bool isolate = false;                  // --isolate: plugin work of mesh/run in a child process
};

// Configures spdlog from the options: warnings and errors to stderr by
// default, more with -v, nothing but errors with -q, everything to --log-file.
void configure_logging(const GlobalOptions& options);

// Loads every plugin on the search path into a new registry.
std::unique_ptr<PluginRegistry> load_plugins(const GlobalOptions& options, const HostServices& services);

}  // namespace capmesh::host
