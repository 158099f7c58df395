// A kernel's model factory (capmesh/ext/model_factory.h): the analytic
// models it makes (`capmesh make-model`, the library's make_model_text).
#pragma once

#include "model_loader.h"
#include "plugin_registry.h"

#include <capmesh/ext/model_factory.h>

#include <string>

namespace capmesh::host {

// The factory of kernel `kernel` (id or short name). LoadError when no such
// kernel is loaded (exit 3) or it makes no models (exit 3).
const capmesh_kernel_model_factory& model_factory(const PluginRegistry& registry, const std::string& kernel);

// The text of model `kind` with `parameters_json`; LoadError with the
// kernel's reason when it refuses (exit 2 for bad parameters, else 3).
std::string make_model_text(const PluginRegistry& registry, const std::string& kernel, const std::string& kind,
                            const std::string& parameters_json);

}  // namespace capmesh::host
