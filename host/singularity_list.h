// The singularities of a model, as JSON (for inspect and reports): kind,
// face, edge or side, parametric location, 3D point, and their source: the
// kernel's report when it has the extension, numerical detection otherwise.
#pragma once

#include "geom/kernel_view.h"

#include <nlohmann/json.hpp>

namespace capmesh::host {

nlohmann::json singularities_json(const capmesh::KernelView& k);

}  // namespace capmesh::host
