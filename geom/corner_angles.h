// The angles of a model's faces at their corners, measured in 3D on the
// surface. A face corner sharper than an element's smallest allowed angle
// bounds the mesh's minimum angle from above: no mesh that keeps the model's
// vertices can do better there. Quality checks use this to tell a poor element
// from one the geometry forces.
#pragma once

#include "geom/kernel_view.h"

#include <vector>

namespace capmesh::geom {

struct FaceCorner {
    int face = -1;
    int vertex = -1;
    double angle_deg = 180;  // interior angle, in (0, 360)
    int edge_in = -1, edge_out = -1;     // the model edges meeting there, along the loop
    bool across_collapsed_side = false;  // degenerate edges lie between them
};

// Every corner between two consecutive non-degenerate coedges of a loop,
// degenerate coedges between them skipped. Where the surface has no tangent
// plane (across a collapsed side, or where its first derivatives vanish) the
// angle is the one between the two edge curves, taken as convex.
std::vector<FaceCorner> face_corners(const KernelView& k);

// How many of `all` lie at c's vertex between c's two edges: more than one
// where two faces meet there between the same edges (the skins of a wing at
// its tip).
int faces_at_corner(const std::vector<FaceCorner>& all, const FaceCorner& c);

}  // namespace capmesh::geom
