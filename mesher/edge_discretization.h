// Meshing the model's edges once, by the 3D size (paper §2): the number of
// segments is the arc-length integral of 1/h, rounded so that every segment
// stays within [h/sqrt2, h sqrt2] of its local target, and nodes sit at equal
// steps of that integral. Every face that uses an edge shares its nodes, so
// the surface mesh is conforming. Degenerate edges get no 3D nodes here: their
// pcurves are subdivided by each face.
#pragma once

#include "afront/afront.h"
#include "cusps.h"
#include "gradation.h"
#include "geom/corner_angles.h"
#include "geom/kernel_view.h"
#include "size_field.h"

#include <array>
#include <string>
#include <vector>

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

struct EdgeMesh {
    bool degenerate = false;
    std::string error;         // the kernel failed on this edge (or a vertex of it): no nodes, its faces fail
    std::vector<double> t;     // node parameters, increasing, t.front() = t0, t.back() = t1
    std::vector<int> nodes;    // node ids (ends are the vertices' nodes)
    std::vector<double> size;  // the size at each node, at most its segments' lengths (a gradation source)
    std::vector<double> target;  // the size field's value at each node
    bool forced = false;       // more segments than the size asks for: a closed edge or a loop needed 3 nodes
    // The start or end is the apex of a sharp wedge: the segment there keeps
    // the apex's size and the next ones grow with the wedge's width.
    std::array<bool, 2> wedge_apex{};
    // The start or end is a cusp's tip: the segment there reaches to where
    // the face is wide enough for the next triangle, beyond the size.
    std::array<bool, 2> cusp_reach{};
};

// A chord coarser than this cuts through the model and folds the faces on
// both sides: a circle gets 7 segments at least (as Gmsh's
// MinimumCirclePoints), whatever the size asks for, down to kTurnFloor times
// the global size (below it, on blade tips whose curvature spikes, the
// refinement made folded elements rather than prevented them).
constexpr double kMaxTurnDeg = 360.0 / 7;
constexpr double kTurnFloor = 0.25;
// A corner at least this wide whose curves close in on each other (a lens's
// blunt end) gets its first segments cut where the chords from the vertex
// still meet at kClosingDeg; a narrower one is a size source at its vertex
// (feature_size.h).
constexpr double kClosingCornerDeg = 12;
// The largest segment that turns by at most kMaxTurnDeg on a curve of curvature kappa.
double turn_limited_size(double kappa);

// The size at a point of an edge: the smallest that the edge and every face
// using it ask for there (face curvature taken at the pcurve's uv).
double edge_point_size(const KernelView& k, const SizeField& sizes, int edge, double t);

// Meshes every edge; vertex nodes come first in `nodes` (node i = vertex i).
// The edges are sampled on up to `threads` threads (the kernel must allow
// concurrent queries); the result does not depend on their number.
// `corners`: the model's face corners and cusps (measure_corners), measured
// once for this and add_feature_sizes.
std::vector<EdgeMesh> discretize_edges(const KernelView& k, const SizeField& sizes, Gradation& gradation,
                                       NodeTable& nodes, const ModelCorners& corners, int threads = 1);

}  // namespace capmesh::mesher
