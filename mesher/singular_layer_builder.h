// Seeding a face's advancing front with the semi-structured layers of paper
// §4.2 at each collapsed side of its boundary: the stripes of
// singular_layers.h are inserted into the uv mesh and connected, stripe by
// stripe, as frozen triangles of the front.
#pragma once

#include "front_state.h"

#include <utility>
#include <vector>

namespace capmesh::mesher::front_detail {

// `boundary_edges`: the face's directed boundary edges, interior on the
// left, collapsed ones included. Returns one record per collapsed side.
std::vector<SingularLayers> build_singular_layers(Front& front, const std::vector<std::pair<int, int>>& boundary_edges,
                                                  int max_layers);

}  // namespace capmesh::mesher::front_detail
