// The whole model's mesh, once every face is meshed: the one optimizer of
// what lies between faces. Each face's optimizer (optimize_3d.h) moves only
// its own interior vertices; the nodes inside model edges, shared by the
// faces on both sides, stay where the edge's discretization put them, and on
// a face a few triangles across they set most of its shapes. Here:
//   1. chords two faces share are split (shared_chords.h), so the mesh is
//      manifold;
//   2. one pass over the model, with one ring-move primitive and one cache
//      of the faces' outward normals at the nodes:
//      - each edge node may slide along its edge, by up to 0.3 of a
//        neighbouring segment, keeping the two segments along the edge
//        within [h/sqrt2, h sqrt2] of their target or no further out than
//        they were;
//      - the face nodes beside an edge node that moved, and those of the
//        triangles a chord split made, go to the surface point nearest the
//        centroid of their neighbours (else half way there);
//      - every move passes the same test: the ring's gamma sum grows, and
//        its worst gamma does not fall or stays above 0.7; its smallest
//        angle stays above the lesser of what it was and 40 degrees; no
//        triangle turns by more than 30 degrees, and each still faces the
//        way its face's outward normal does at its nodes and, unless those
//        lie within 30 degrees of it, at its centroid's closest point (the
//        host's test);
//      - beside the chord splits, edges inside a face are flipped where that
//        raises the smallest angle of the pair, under the same facing test.
//    The sweeps repeat while anything changes, at most `passes` times.
#pragma once

#include "edge_discretization.h"
#include "geom/kernel_view.h"
#include "afront/afront.h"

#include <vector>

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

struct ModelPasses {
    int passes = 4;
    bool slide_edges = true;  // false: only the triangles chord splits made are improved
};

struct ModelRepairs {
    int chord_splits = 0;  // also counted on each face (FaceResult::chord_splits)
    int moves = 0;         // node moves kept
    int flips = 0;
};

// Changes `mesh` (triangles beside chord splits, positions, params and uv of
// the nodes moved) and the matching entries of `edges`. Serial and in node
// order, so the result does not depend on the meshing threads.
ModelRepairs optimize_model(const KernelView& k, std::vector<EdgeMesh>& edges, SurfaceMesh& mesh, const ModelPasses& how = {});

}  // namespace capmesh::mesher
