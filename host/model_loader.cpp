#include "model_loader.h"

#include "exit_codes.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace capmesh::host {

std::unique_ptr<LoadedModel> load_model(const PluginRegistry& registry, const std::string& path,
                                        const std::string& kernel, const std::string& options_json) {
    // The same line whichever kernel would have read it.
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw LoadError(kExitBadInput, path + ": no such file");
    const LoadedPlugin* plugin = nullptr;
    if (!kernel.empty()) {
        plugin = registry.find(kernel, CAPMESH_PLUGIN_KERNEL);
        if (!plugin) throw LoadError(kExitPluginError, "no kernel plugin '" + kernel + "' is loaded (see capmesh plugins)");
    } else {
        std::string ext = std::filesystem::path(path).extension().string();
        if (!ext.empty()) ext.erase(0, 1);
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        plugin = registry.kernel_for_extension(ext);
        if (!plugin)
            throw LoadError(kExitPluginError, path + ": no loaded kernel reads '." + ext +
                                                  "' files (name one with --kernel; see capmesh plugins)");
    }
    if (!plugin->kernel->load_file)
        throw LoadError(kExitPluginError, "kernel '" + std::string(plugin->name()) + "' cannot load files");
    capmesh_model* model = nullptr;
    const capmesh_status status = plugin->kernel->load_file(path.c_str(), options_json.c_str(), &model);
    if (status != CAPMESH_OK || !model) {
        std::string why = plugin->kernel->last_error();
        if (why.empty()) why = path + ": the " + std::string(plugin->name()) + " kernel could not load it";
        throw LoadError(status == CAPMESH_BAD_INPUT ? kExitBadInput : kExitPluginError, why);
    }
    return std::make_unique<LoadedModel>(*plugin, model);
}

}  // namespace capmesh::host
