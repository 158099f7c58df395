// `capmesh inspect MODEL [--json]`: what a model holds, through any kernel:
// entity counts, per-face surface kind and periodicity, degenerate, seam and
// free edges, the bounding box, and the singularities the kernel reports.
#pragma once

#include "model_inspection.h"

#include <nlohmann/json_fwd.hpp>

#include <ostream>

namespace capmesh::host {

void print_inspection(const nlohmann::json& report, std::ostream& out);

}  // namespace capmesh::host
