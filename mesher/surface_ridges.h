// Ridges inside one face: lines along which the surface turns through a
// large angle within much less than the element size, without a model edge
// there. A C0 crease (a knot of full multiplicity, coincident control rows)
// is one; so is a blade's leading edge whose radius is a small fraction of
// the size. A triangle that straddles such a line has its corners on both
// flanks and faces neither (the blade family's folds); with mesh edges along
// the crest, every triangle lies on one flank.
//
// Found from normals only (first derivatives, any kernel): the face's uv box
// is sampled on a grid about half a size apart in 3D; a grid edge whose end
// normals differ by kRidgeTurnDeg or more is searched by bisection for the
// crest, the point whose normal is equidistant from both ends' normals; the
// crest counts when most of the turn (kRidgeConcentration) happens within
// kRidgeHalfWidth sizes of it. Crests on the edges of one grid cell are
// linked (marching squares), the chains resampled at the local size and each
// resampled point put back on the crest.
#pragma once

#include "geom/kernel_view.h"
#include "geom/quality.h"

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace capmesh::mesher {

using namespace geom;

constexpr double kRidgeTurnDeg = 30;
constexpr double kRidgeHalfWidth = 0.125;
constexpr double kRidgeConcentration = 0.75;

struct RidgePoint {
    double uv[2];
    P3 xyz;
};
using RidgeChain = std::vector<RidgePoint>;

// The runs of consecutive set flags among flags[from..to], as (first, last)
// index pairs: a ridge's or a kink's samples, found one window at a time.
std::vector<std::pair<size_t, size_t>> flag_runs(const std::vector<char>& flags, size_t from, size_t to);

// Whether a face's kind of surface can hold a ridge at all: planes and the
// quadrics and tori are smooth everywhere (an apex or a pole is a singular
// point, found elsewhere).
bool surface_may_have_ridges(capmesh_geometry_type surface);

struct RidgeSearchStats {
    long evaluations = 0;  // surface evaluations the search made
};

// The ridges of `face`, each a chain of points about one local size apart
// (`size` at a uv point), at least one size long. Evaluation failures skip
// the sample, never the face.
std::vector<RidgeChain> find_surface_ridges(const KernelView& k, int face, const std::function<double(const double uv[2])>& size,
                                            RidgeSearchStats* stats = nullptr);

}  // namespace capmesh::mesher
