// The longest/shortest-edge loop of paper §3.2 (first part): interior edges
// kept sorted by length, the longest split and the shortest collapsed, with
// purely 2D information (a length in units of the local target size, measured
// through the parametric metric), until every edge is in range or nothing
// more can be done. Boundary (constrained) edges are never touched.
#pragma once

#include "tri_mesh.h"

#include <functional>

namespace capmesh::mesher {

// Length of the uv segment a-b in units of the target size (1 is ideal).
using EdgeLength = std::function<double(const double a[2], const double b[2])>;

struct RefinementStats {
    int splits = 0, collapses = 0, swaps = 0;
};

// New vertices are reported through `on_vertex` (to attach 3D data).
RefinementStats refine_longest_shortest(TriMesh& mesh, const EdgeLength& length, int max_vertices,
                                        const std::function<void(int)>& on_vertex = {});

}  // namespace capmesh::mesher
