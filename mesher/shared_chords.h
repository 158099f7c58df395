// Two faces that pinch together (the upper and lower skins of a wing near
// its tip, closer than the size) can each join the same two boundary nodes
// by an interior edge. Each face's mesh is valid alone, but the model's mesh
// then has an edge shared by four triangles. The repair splits that chord in
// every face but one at the face's own surface point under its middle, so
// each skin keeps its own interior node and the mesh is manifold again. It
// is the model optimizer's first step (model_optimizer.h), which then
// improves the thin triangles the splits leave.
#pragma once

#include "afront/afront.h"

namespace capmesh::mesher {

// Splits every edge used by more than two triangles in all but one of the
// faces where it is interior (used twice by that face); a face whose
// boundary holds the edge keeps it. Returns the nodes added, one per split.
std::vector<int> split_shared_chords(const KernelView& k, SurfaceMesh& mesh);

}  // namespace capmesh::mesher
