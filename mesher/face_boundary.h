// A face's loops unfolded into its uv plane through the coedge pcurves, on
// the shared edge nodes: a seam gives two copies of its nodes one period
// apart (each coedge evaluates its own pcurve), a degenerate edge gives a uv
// segment of nodes that all are the one 3D vertex node.
#pragma once

#include "edge_discretization.h"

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

// A face closed in u (or v) without a seam edge has two loops that close in
// uv only up to a period (a band between two circles). Such a face is cut:
// a straight uv segment joins the two loops, its new face nodes appear twice,
// one period apart, exactly like a seam, and the two loops become one.
// Other seamless configurations are refused with a BoundaryError.
FaceBoundary unfold_face_boundary(const KernelView& k, int face, const std::vector<EdgeMesh>& edges, NodeTable& nodes,
                                  const UvSize& size);

}  // namespace capmesh::mesher
