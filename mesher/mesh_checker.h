// The validity checker of the parametric mesh: every triangle
// counter-clockwise by the exact predicate, adjacency symmetric, every
// constrained edge present, every open edge constrained (the boundary is
// intact), the vertex map consistent. It runs on every face's finished mesh
// (a failure fails the face) and, in the unit tests, after the operators.
#pragma once

#include "tri_mesh.h"

#include <string>
#include <vector>

namespace capmesh::mesher {

// Empty when the mesh is valid; otherwise one line per problem (at most `limit`).
std::vector<std::string> check_mesh(const TriMesh& mesh, bool require_closed_boundary = true, size_t limit = 20);

}  // namespace capmesh::mesher
