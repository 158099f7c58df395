// A face's loops unfolded into its uv plane through the coedge pcurves, on
// the shared edge nodes: a seam gives two copies of its nodes one period
// apart (each coedge evaluates its own pcurve), a degenerate edge gives a uv
// segment of nodes that all are the one 3D vertex node.
#pragma once

#include "edge_discretization.h"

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

FaceBoundary unfold_face_boundary(const KernelView& k, int face, const std::vector<EdgeMesh>& edges);

}  // namespace capmesh::mesher
