// How many triangles a run will make, estimated before meshing from each
// face's area (a midpoint rule on its parametric box, so trimmed faces count
// in full: an upper estimate) and the size asked for on it. The limit on
// triangles per job is checked against this before any work starts.
#pragma once

#include "geom/kernel_view.h"

#include <nlohmann/json.hpp>

namespace capmesh::host {

// `h` is the global size; `sizes` (the standard block) may hold per-face sizes.
double estimate_triangles(const capmesh::KernelView& k, double h, const nlohmann::json& sizes);

}  // namespace capmesh::host
