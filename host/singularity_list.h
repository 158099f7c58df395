// The singularities a kernel reports, as JSON (for inspect and reports):
// kind, face, edge or side, parametric location and 3D point. Null when the
// kernel does not report singularities.
#pragma once

#include "kernel_view.h"

#include <nlohmann/json.hpp>

namespace capmesh::host {

nlohmann::json singularities_json(const capmesh::KernelView& k);

}  // namespace capmesh::host
