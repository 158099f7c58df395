// The initial parametric mesh of one face (paper §3.2, first part): the
// constrained triangulation of its unfolded boundary, refined by the
// longest/shortest-edge loop with lengths measured through the parametric
// metric of the 3D size (eq. 11).
#pragma once

#include "face_boundary.h"
#include "parametric_refinement.h"
#include "tri_mesh.h"

#include <algorithm>
#include <array>
#include <vector>

namespace capmesh::mesher {

struct FaceMesh {
    int face = -1;
    // The face's sense (capmesh_face_info): +1 where du x dv points out of
    // the model, -1 where it points in. Read once; the hot tests use it.
    int sense = 1;
    TriMesh uv;
    std::vector<int> node;                    // per uv vertex: the shared node id, or -1 for interior vertices
    std::vector<std::array<double, 3>> xyz;   // per uv vertex: its 3D point
    int boundary_vertices = 0;
    // Interior vertices on a ridge of the surface (surface_ridges.h), sorted:
    // no smoothing moves them off it, and their normal is two-sided.
    std::vector<int> pinned;
    bool is_pinned(int v) const { return std::binary_search(pinned.begin(), pinned.end(), v); }
    // What smoothing and collapses may move: interior and not pinned.
    bool movable(int v) const { return node[static_cast<size_t>(v)] < 0 && !is_pinned(v); }
    // A cache, not part of the mesh: du x dv per uv vertex with the uv it was
    // evaluated at (optimize_3d.h, agrees_with_surface), so a corner tested
    // by the front and again by the optimizer is evaluated once per position.
    struct CornerNormal {
        enum State : char { kUnknown, kRegular, kSingular };
        std::array<double, 3> n{};
        std::array<double, 2> uv{};
        State state = kUnknown;
    };
    mutable std::vector<CornerNormal> corner_normals;
};

// With `refine` false, only the constrained triangulation of the boundary
// (the start of the advancing front).
FaceMesh initial_face_mesh(const KernelView& k, int face, const FaceBoundary& boundary, const NodeTable& nodes,
                           const SizeField& sizes, const Gradation& gradation, bool refine = true);

// The length of a uv segment of a face in units of the local size: |J d| / h
// at its uv midpoint (the refinement's measure).
EdgeLength face_edge_length(const KernelView& k, int face, const SizeField& sizes, const Gradation& gradation);

// The 3D points of the uv vertices from `first` on, evaluated on the surface
// (vertices the refinement added); they are interior vertices (node -1).
void evaluate_new_vertices(const KernelView& k, FaceMesh& fm, int first);

// The size at a point of a face: the size field in its tangent plane, graded.
double face_point_size(const KernelView& k, const SizeField& sizes, const Gradation& gradation, int face,
                       const double uv[2]);

}  // namespace capmesh::mesher
