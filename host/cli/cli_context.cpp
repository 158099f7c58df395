#include "cli_context.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace capmesh::host {

void configure_logging(const GlobalOptions& options) {
    auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    spdlog::level::level_enum level = spdlog::level::warn;
    if (options.quiet) level = spdlog::level::err;
    else if (options.verbosity == 1) level = spdlog::level::info;
    else if (options.verbosity == 2) level = spdlog::level::debug;
    else if (options.verbosity >= 3) level = spdlog::level::trace;
    console->set_level(level);
    console->set_pattern("capmesh: %^%l%$: %v");
    std::vector<spdlog::sink_ptr> sinks{console};
    if (!options.log_file.empty()) {
        auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(options.log_file, true);
        file->set_level(spdlog::level::trace);
        file->set_pattern("%Y-%m-%d %H:%M:%S.%e [%l] [%t] %v");
        sinks.push_back(file);
    }
    auto logger = std::make_shared<spdlog::logger>("capmesh", sinks.begin(), sinks.end());
    logger->set_level(options.log_file.empty() ? level : spdlog::level::trace);
    spdlog::set_default_logger(logger);
}

std::unique_ptr<PluginRegistry> load_plugins(const GlobalOptions& options, const HostServices& services) {
    PluginSearchOptions search;
    for (const auto& dir : options.plugin_dirs) search.extra_dirs.emplace_back(dir);
    search.use_default_dir = !options.no_default_plugins;
    auto registry = std::make_unique<PluginRegistry>(services.table());
    for (const auto& dir : plugin_search_path(search)) {
        spdlog::debug("scanning plugin folder {}", dir.string());
        registry->load_directory(dir);
    }
    for (const auto& r : registry->rejected())
        spdlog::info("plugin {} rejected: {}", r.path.string(), r.reason);
    return registry;
}

}  // namespace capmesh::host
