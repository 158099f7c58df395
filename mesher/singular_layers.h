// The points of the semi-structured layers around a collapsed side of a face
// (paper §4.2), from zeroth-order evaluations only: near the singularity the
// derivatives vanish, so nothing here asks the kernel for them.
//
// A collapsed side maps to one 3D point A; the two boundary curves that leave
// A (B on one side, C on the other; the two copies of a seam on a cone) carry
// the nodes B_k and C_k of the edge discretization. Layer k is a stripe of
// points from B_k to C_k, all at the layer's distance d_k from A (the mean of
// |B_k - A| and |C_k - A|): between two neighbours P and Q, the point X at
// distance d_k from A and equidistant from P and Q is sought by alternating
// 1D searches, across the singular side (the distance to A) and along it
// (the equidistance), and the same is done recursively on P-X and X-Q while
// the segment is longer than the size or the surface folds between its ends.
// Each point gets a level (its depth in that recursion) and a key (its dyadic
// position between B_k, key 0, and C_k, key 1); points of two stripes with
// the same key come from the same recursion path, and the connection of the
// stripes matches them.
#pragma once

#include "geom/kernel_view.h"
#include "geom/quality.h"

#include <functional>
#include <optional>
#include <vector>

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

struct LayerPoint {
    double uv[2] = {0, 0};
    P3 xyz{};
    int level = 0;    // 0 for B_k and C_k, else 1 + the larger level of its two ancestors
    double key = 0;   // dyadic position in [0, 1] along the stripe
    int vertex = -1;  // the uv mesh vertex once inserted
};

struct StripeRequest {
    int face = -1;
    P3 apex{};                      // the singular point
    double distance = 0;            // d_k
    double across[2] = {0, 0};      // unit uv direction away from the singular side, into the face
    double along[2] = {0, 0};       // unit uv direction of the singular side
    double box[4] = {0, 0, 0, 0};   // u0, u1, v0, v1: the face's parametric box
    std::function<double(const double uv[2])> size;  // the target size at a uv point
};

// The stripe from B (key 0) to C (key 1), ordered by key, or nothing when a
// point cannot be found (the search leaves the box or does not converge).
std::optional<std::vector<LayerPoint>> make_stripe(const KernelView& k, const StripeRequest& request, const LayerPoint& b,
                                                   const LayerPoint& c);

// The 3D length of a stripe's polyline.
double stripe_length(const std::vector<LayerPoint>& stripe);

// Why layering stops (written down, as the paper leaves it open). The first
// layer, the fan on the singular point, is always built: every edge of it
// abuts the collapsed side, where the front cannot work. A further layer is
// built only while both hold:
// - the mapping is still distorted at the scale of the elements: the new
//   stripe is more than kLayerGrowthStop times as long as the one inside it
//   (around a polar-like point the stripes grow with their distance to it);
// - and the front could not take that distortion on: either the size grows
//   from the inner stripe to the new one by more than kLayerSizeGrowth (then
//   an element spans the same polar stretch, 1 + h/d, at every distance and
//   the distortion never decays), or the inner stripe folds within its size
//   (a thin pointed tip, whose two sides the front would bridge).
// At an even size on an open cone or sphere the stretch 1 + h/d decays from
// the first layer on, and one layer is enough, as the paper finds on its
// cone; a graded apex or a thin tip keeps them going.
constexpr double kLayerGrowthStop = 1.25;
constexpr double kLayerSizeGrowth = 1.1;

// The mean target size at a stripe's points.
double stripe_mean_size(const StripeRequest& request, const std::vector<LayerPoint>& stripe);

// Whether a stripe comes back on itself within `size`: two of its points
// closer than `size` in 3D and than kFoldedStripe times the stripe's length
// between them (around a closed ring, the shorter way). A circle never
// folds (its chords are at least 2/pi of their arcs); a thin pointed tip
// does, its upper and lower points facing each other across the thickness.
constexpr double kFoldedStripe = 0.5;
bool stripe_folds_within(const std::vector<LayerPoint>& stripe, double size);

}  // namespace capmesh::mesher
