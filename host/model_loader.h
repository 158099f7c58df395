// Loading a model file through the right kernel plugin: the one named, or
// the one that claims the file's extension. The model is released with the
// LoadedModel.
#pragma once

#include "plugin_registry.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace capmesh::host {

// A load that failed: `exit_code` is kExitBadInput for bad input and
// kExitPluginError when no kernel could take the file; what() is one line.
class LoadError : public std::runtime_error {
public:
    LoadError(int code, const std::string& what) : std::runtime_error(what), exit_code(code) {}
    int exit_code;
};

class LoadedModel {
public:
    LoadedModel(const LoadedPlugin& kernel, capmesh_model* model) : kernel_(&kernel), model_(model) {}
    ~LoadedModel() { kernel_->kernel->release_model(model_); }
    LoadedModel(const LoadedModel&) = delete;
    LoadedModel& operator=(const LoadedModel&) = delete;

    const capmesh_kernel& k() const { return *kernel_->kernel; }
    const LoadedPlugin& plugin() const { return *kernel_; }
    const capmesh_model* model() const { return model_; }

private:
    const LoadedPlugin* kernel_;
    capmesh_model* model_;
};

// `kernel` is an id or short name, or empty to choose by extension.
std::unique_ptr<LoadedModel> load_model(const PluginRegistry& registry, const std::string& path,
                                        const std::string& kernel, const std::string& options_json);

}  // namespace capmesh::host
