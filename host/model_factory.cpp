#include "model_factory.h"

#include "exit_codes.h"

namespace capmesh::host {

namespace {

const LoadedPlugin& kernel_plugin(const PluginRegistry& registry, const std::string& kernel) {
    const LoadedPlugin* k = registry.find(kernel, CAPMESH_PLUGIN_KERNEL);
    if (!k) throw LoadError(kExitPluginError, "make-model: no kernel plugin '" + kernel + "' is loaded (see capmesh plugins)");
    return *k;
}

}  // namespace

const capmesh_kernel_model_factory& model_factory(const PluginRegistry& registry, const std::string& kernel) {
    const LoadedPlugin& k = kernel_plugin(registry, kernel);
    const auto* factory = static_cast<const capmesh_kernel_model_factory*>(
        k.kernel->get_extension ? k.kernel->get_extension(CAPMESH_EXT_MODEL_FACTORY) : nullptr);
    if (!factory) throw LoadError(kExitPluginError, "make-model: kernel '" + kernel + "' cannot make models");
    return *factory;
}

std::string make_model_text(const PluginRegistry& registry, const std::string& kernel, const std::string& kind,
                            const std::string& parameters_json) {
    const capmesh_kernel_model_factory& factory = model_factory(registry, kernel);
    const char* text = nullptr;
    size_t size = 0;
    const capmesh_status status = factory.make(kind.c_str(), parameters_json.c_str(), &text, &size);
    if (status != CAPMESH_OK)
        throw LoadError(status == CAPMESH_BAD_INPUT ? kExitBadInput : kExitPluginError,
                        std::string("make-model: ") + kernel_plugin(registry, kernel).kernel->last_error());
    return std::string(text, size);
}

}  // namespace capmesh::host
