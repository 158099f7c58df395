// The constrained triangulation of a parametric domain bounded by closed
// loops of boundary nodes (paper §3.2, first part): incremental insertion with
// Lawson swaps inside a bounding box, recovery of every boundary segment, and
// removal of what lies outside the outer loop or inside holes.
#pragma once

#include "tri_mesh.h"

#include <stdexcept>
#include <vector>

namespace capmesh::mesher {

class TriangulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `loops` hold vertex indices of `mesh` (already added), each loop closed
// (its last node connects to its first). Inside is decided by parity, so loop
// orientation does not matter. Throws TriangulationError when two boundary
// nodes coincide or a segment cannot be recovered (a self-crossing boundary).
void triangulate_domain(TriMesh& mesh, const std::vector<std::vector<int>>& loops);

// Lawson swaps around vertex v until every non-constrained edge near it is
// locally Delaunay in uv. Returns the number of swaps.
int delaunay_swaps_around(TriMesh& mesh, int v);

}  // namespace capmesh::mesher
