// Whether a mesh triangle faces the way its surface does: the one test of
// "inverted against the surface" that the host's measure and the benchmark's
// evaluator both use.
#pragma once

#include "geom/kernel_view.h"
#include "geom/quality.h"

#include <array>

namespace capmesh::geom {

enum class Facing {
    along,    // the triangle's normal agrees with the face's outward normal
    against,  // it disagrees, at the closest point and on its own sheet
    unknown,  // the kernel could not project or give a normal there
};

struct FacingResult {
    Facing facing = Facing::unknown;
    double cosine = 1;      // between the triangle's normal and the surface's at the closest point
    double distance = 0;    // from the centroid to its closest point of the face (the sagitta)
};

// Triangle (a, b, c), counter-clockwise seen from outside, on face `face`.
// Inverted means against the face's outward normal at the point of the face
// closest to the centroid *and* on the triangle's own sheet: near the sharp
// trailing edge of a thin part the centroid of a good triangle can lie
// closer to the other sheet, so the centroid is also projected from the foot
// points of the nodes (`node_uv[k]`, or null to find node k's foot point by
// the kernel's global search), and a triangle agreeing there is not inverted.
// The cheap seeded projections run first; the global search for the closest
// point only when they disagree.
FacingResult triangle_facing(const KernelView& k, int face, const P3& a, const P3& b, const P3& c,
                             const std::array<const double*, 3>& node_uv);

}  // namespace capmesh::geom
