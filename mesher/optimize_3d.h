// Optimization of a face mesh evaluated in 3D (paper §3.2): edge swaps that
// raise the worse quality of the two triangles, and smoothing that moves an
// interior vertex towards the 3D centroid of its neighbours, projected back
// onto the surface; then the vertices of triangles under 40 degrees are moved
// by a small pattern search that opens the smallest angle without lowering
// the ring's gamma, and those of triangles under gamma 0.9 by one that raises
// the ring's gamma without closing its angles. All keep the parametric mesh valid (the operators check
// orient2d) and never turn a triangle against the surface normal.
#pragma once

#include "initial_mesh.h"
#include "geom/kernel_view.h"
#include "geom/quality.h"

#include <vector>

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

struct OptimizeStats {
    int swaps = 0, moves = 0;
    // The last sweep checks every triangle as the finished mesh is judged
    // (agrees_at_closest_point) and swaps away what it can: when it ran
    // (passes > 0), the slots of the triangles still failing, sorted, so a
    // caller scoring the mesh as it was left need not check them all again.
    bool closest_checked = false;
    std::vector<int> against_at_closest;
};

OptimizeStats optimize_face_mesh(const KernelView& k, FaceMesh& mesh, int passes = 4);

// Triangles still against the surface after the swaps span more of its bend
// than one flat triangle can follow (a blade skin wrapped round a tip
// thinner than the size): each gets a free edge (not on the face's boundary
// or a ridge), the longest that works, split at the surface point nearest
// its middle, when no more of the new triangles are against the surface
// or disagree at their corners (agrees_with_surface) than of the two they
// replace are against it (a bend may need two splits before one triangle
// follows it). The rounds are bounded, and if the face does not end
// with fewer such triangles, it gets its mesh from before the splits back.
// `left`: the slots failing before (sorted), then those failing after.
// Returns the number of splits kept.
int split_out_inverted(const KernelView& k, FaceMesh& mesh, std::vector<int>& left);

// True when the 3D triangle (a, b, c) of a face, as ordered in uv, faces the
// same way as the surface's outward normal at its uv centroid and as du x dv
// at its regular corners (kept in the mesh's cache, FaceMesh::corner_normals:
// the front tests every new triangle, the optimizer every candidate, and
// each corner belongs to about six).
bool agrees_with_surface(const KernelView& k, const FaceMesh& mesh, int a, int b, int c);
// The check a reader of the finished mesh makes (the host's): the normal at
// the surface point closest to the triangle's 3D centroid, seeded by its uv
// centroid and, where that disagrees, found by the kernel's unseeded search.
// Stricter than the above where a triangle is large against the surface's
// radius of curvature, or spans a collapsed side; too costly for inner loops.
bool agrees_at_closest_point(const KernelView& k, const FaceMesh& mesh, int a, int b, int c);

}  // namespace capmesh::mesher
