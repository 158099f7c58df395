// What a loaded model holds, as JSON (`capmesh inspect --json`): units,
// tolerance, box, entity counts, degenerate, seam and free edges, each face's
// surface and ranges, and the singularities.
#pragma once

#include "model_loader.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace capmesh::host {

nlohmann::json inspect_model(const LoadedModel& model, const std::string& path);

}  // namespace capmesh::host
