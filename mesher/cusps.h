// Cusps: face corners under kCuspDeg, where two curves leave a vertex
// tangent (such as t20_data's thin faces). Near the vertex the face is
// thinner than any triangle of the size can be wide, so every triangle there
// is a sliver; the corner's own triangle has to be one. Each cusp's gap is
// measured once here, for the edge meshing (the first segment reaches past
// the thin part) and the feature sizes (a cusp no first segment can reach
// past is graded along its gap).
#pragma once

#include "geom/corner_angles.h"
#include "geom/kernel_view.h"

#include <optional>
#include <vector>

namespace capmesh::mesher {

using namespace geom;

// Below this, a corner is a cusp: two curves leaving a vertex tangent, no
// angle to bound the triangles between them.
constexpr double kCuspDeg = 1;

// A cusp seen from one of its two edges: how far the other curve is from
// this one at arc lengths from the vertex.
struct CuspEnd {
    bool at_start = false;          // the vertex is the edge's start
    std::vector<double> s, gap;     // arc length from the vertex, distance to the other curve
};

// One cusp corner and its gap along both edges (nullopt where an edge does
// not end at the vertex unambiguously, or the kernel failed on it).
struct Cusp {
    FaceCorner corner;
    std::optional<CuspEnd> along_in, along_out;  // along corner.edge_in, corner.edge_out
    bool failed = false;  // the kernel failed on an edge: their own sampling fails them, with the reason
};

// A cusp corner between two different edges of the model.
bool is_cusp(const FaceCorner& c, int edge_count);

// Every cusp of `corners`, its gap sampled out to kCuspReach times h (the
// largest size a tip can have) or the edge's far end.
std::vector<Cusp> measure_cusps(const KernelView& k, const std::vector<FaceCorner>& corners, double h);

// The arc from the tip where the gap lets the next triangle have
// kCuspNextDeg at size r0 at the tip; 0 where the samples never get there.
double cusp_reach(const CuspEnd& c, double r0);

// The first segment out of a cusp is at most this many times the size at
// the vertex: further on, a face so thin has slivers whatever is done.
constexpr double kCuspReach = 3;

// A model's face corners and its cusps among them, measured once for the
// feature sizes and the edge meshing; h is the global size.
struct ModelCorners {
    std::vector<FaceCorner> all;
    std::vector<Cusp> cusps;
};
ModelCorners measure_corners(const KernelView& k, double h);

// Whether, at size r0 at its tip, the first segment of both edges out of the
// cusp reaches to where the face is wide enough for the next triangle (within
// kCuspReach sizes): then the tip's one sliver is all the cusp costs. Where
// it does not (a cusp that stays thin for many sizes), the face is graded
// along the gap instead (feature_size.h).
bool cusp_reachable(const Cusp& c, double r0);

}  // namespace capmesh::mesher
