// A face's loops unfolded into its uv plane through the coedge pcurves, on
// the shared edge nodes: a seam gives two copies of its nodes one period
// apart (each coedge evaluates its own pcurve), a degenerate edge gives a uv
// segment of nodes that all are the one 3D vertex node.
#pragma once

#include "edge_discretization.h"

#include <array>
#include <functional>
#include <stdexcept>
#include <vector>

namespace capmesh::mesher {

struct BoundaryNode {
    int node;         // the shared node id (3D point)
    double uv[2];
    int coedge;       // the coedge it was unfolded from
    double t;         // the edge parameter
};

struct FaceBoundary {
    std::vector<std::vector<BoundaryNode>> loops;  // in loop order, each closed
};

class BoundaryError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The size at a uv point of the face, for the nodes of a cut.
using UvSize = std::function<double(const double uv[2])>;

// A face's loops as its coedges' pcurves unfold them, before any cut, and
// how far each misses closing in uv (a period, for a band without a seam).
// The boundary untangling unfolds every face once per state of its edges
// (boundary_untangling.h), and the face is meshed from the last.
struct FaceLoops {
    std::vector<std::vector<BoundaryNode>> loops;
    std::vector<std::array<double, 2>> gaps;
};

// Throws BoundaryError where a pcurve cannot be evaluated.
FaceLoops unfold_face_loops(const KernelView& k, int face, const std::vector<EdgeMesh>& edges);

// The boundary a face is meshed from. A face closed in u (or v) without a
// seam edge has two loops that close in uv only up to a period (a band
// between two circles). Such a face is cut: a straight uv segment joins the
// two loops, its new face nodes (spaced by `size`, added to `nodes`; none
// where the size exceeds the cut) appear twice, one period apart, exactly
// like a seam, and the two loops become one. Other seamless configurations
// and loops of fewer than three nodes are refused with a BoundaryError.
FaceBoundary close_face_boundary(const KernelView& k, int face, const FaceLoops& loops, NodeTable& nodes,
                                 const UvSize& size);

// Both in one (the unit tests build faces from it).
FaceBoundary unfold_face_boundary(const KernelView& k, int face, const std::vector<EdgeMesh>& edges, NodeTable& nodes,
                                  const UvSize& size);

}  // namespace capmesh::mesher
