// Sliding the nodes inside model edges along their curves, once every face
// is meshed. Each face's optimizer moves only its own interior vertices: the
// edge nodes, shared by the faces on both sides, stay where the edge's
// discretization put them, and on a face a few triangles across they set
// most of its shapes. Here each edge node may move along its edge, by up to
// 0.3 of a neighbouring segment, where that raises the gamma of the
// triangles around it on every face that uses the edge:
//   - the ring's gamma sum grows, and its worst gamma does not fall, or
//     stays above 0.7; its smallest angle stays above the lesser of what it
//     was and 40 degrees;
//   - no triangle turns by more than 30 degrees, and each still faces the
//     way its face's outward normal does at its nodes (the host's test);
//   - the two segments along the edge stay within [h/sqrt2, h sqrt2] of
//     their target, or no further out than they were.
// After each sweep of the edges, the face nodes beside an edge node that
// moved go to the surface point nearest the centroid of their neighbours
// (else half way there) under the same tests, with the triangles' facing
// also judged at their centroids' closest points unless the nodes' normals
// lie within 30 degrees of the triangle's: they were smoothed against edge
// nodes that have slid since. The sweeps repeat while anything moves, at
// most `passes` times.
#pragma once

#include "edge_discretization.h"
#include "geom/kernel_view.h"
#include "afront/afront.h"

#include <vector>

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

// Moves edge nodes of `mesh` (positions, params and uv (t, 0)) and the
// matching entries of `edges`, and face nodes (positions and uv); returns
// how many moves were kept. Serial and in node order, so the result does
// not depend on the meshing threads.
int slide_edge_nodes(const KernelView& k, std::vector<EdgeMesh>& edges, SurfaceMesh& mesh, int passes = 4);

}  // namespace capmesh::mesher
