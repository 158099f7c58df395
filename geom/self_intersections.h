// Pairs of triangles of a surface mesh that cross each other: where a
// surface mesh folds through itself at a thin trailing edge or across a
// narrow gap, and a volume mesher given it then fails.
#pragma once

#include "geom/quality.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace capmesh::geom {

struct SelfIntersections {
    size_t pairs = 0;                 // intersecting pairs of triangles, but the model's own
    size_t in_model = 0;              // pairs `models_own` says the model's surfaces cross at
    size_t degenerate = 0;            // triangles with collinear corners, not tested
    std::array<size_t, 2> first{};   // the pair whose centroids are lowest in (x, y, z), when pairs > 0
    P3 place{};                       // the midpoint of their centroids
};

// Triangles index `points`. Two triangles intersect when they share no corner
// and touch at all; when they share one corner and the edge opposite it in
// either crosses the other; when they share an edge and fold onto each other
// (coplanar, on the same side of it); and when they share all three. Points
// at exactly the same place count as one corner, so meshes whose faces do not
// share their boundary nodes are judged by their geometry. The predicates are
// exact (CGAL's Epick kernel); candidate pairs come from box intersection,
// (CGAL's box_intersection_d). `models_own(a, b, x)`, when given, is asked about
// each crossing pair (a, b) with a point x where they cross: true when the
// model itself crosses or touches there (solids of an assembly that meet),
// and the pair is then counted apart; it is called from the calling thread
// only, in the pairs' order. The exact tests run on `threads` threads.
SelfIntersections find_self_intersections(const std::vector<P3>& points,
                                          const std::vector<std::array<uint32_t, 3>>& triangles,
                                          const std::function<bool(size_t, size_t, const P3&)>& models_own = {},
                                          int threads = 1);

}  // namespace capmesh::geom
