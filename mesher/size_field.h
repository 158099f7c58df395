// The target size of elements, evaluated in 3D (paper §2): a global size with
// per-face and per-edge overrides, curvature refinement from the principal
// curvatures (chordal deviation or angle per element), an optional
// anisotropic user metric (constant, or in boxes), intersected by
// simultaneous reduction (eqs. 11-12), then clamped and graded.
#pragma once

#include "afront/afront.h"

#include <capmesh/kernel.h>

#include <array>
#include <map>
#include <optional>
#include <vector>

namespace capmesh::mesher {

// Intersection of two metrics by simultaneous reduction: the largest metric
// (smallest size) in every direction that both ask for.
Metric3 intersect(const Metric3& a, const Metric3& b);
// The size a metric asks for in direction d (not necessarily unit).
double size_along(const Metric3& m, const double d[3]);

class SizeField {
public:
    SizeField(SizeOptions options, double bbox_diagonal);

    const SizeOptions& options() const { return o_; }
    double h() const { return o_.h; }
    double h_min() const { return o_.h_min; }
    double h_max() const { return o_.h_max; }

    // The 3D metric at p on `face` (or -1), with the surface curvature there
    // (nullable) and the tangent plane (t1, t2).
    Metric3 metric(int face, int edge, const double p[3], const capmesh_curvature* k) const;
    // The isotropic size in the tangent plane spanned by t1, t2: the smallest
    // size the metric asks for there, clamped to [h_min, h_max].
    double tangent_size(int face, int edge, const double p[3], const capmesh_curvature* k, const double t1[3],
                        const double t2[3]) const;
    // The size along one direction (for edges).
    double direction_size(int face, int edge, const double p[3], const capmesh_curvature* k, const double d[3]) const;

    // Curvature size for a curvature value (infinite when no refinement is asked for).
    double curvature_size(double kappa) const;

private:
    double base(int face, int edge) const;
    SizeOptions o_;
};

}  // namespace capmesh::mesher
