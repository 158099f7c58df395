// The target size of elements, evaluated in 3D (paper §2): a global size with
// per-face and per-edge overrides, curvature refinement from the principal
// curvatures (chordal deviation or angle per element), an optional
// anisotropic user metric (constant, or in boxes), intersected by
// simultaneous reduction (eqs. 11-12), then clamped and graded.
#pragma once

#include <capmesh/kernel.h>

#include <array>
#include <map>
#include <optional>
#include <vector>

namespace capmesh::mesher {

using Metric3 = std::array<double, 9>;  // symmetric 3x3, row-major

struct MetricBox {
    double lo[3], hi[3];
    Metric3 metric;
};

struct SizeOptions {
    double h = 0;                  // global target size; 0: 1/50 of the bounding-box diagonal
    double h_min = 0;              // smallest size; 0: h / 100
    double h_max = 0;              // largest size; 0: h (or the largest override)
    std::map<int, double> face_h;  // per-face target sizes
    std::map<int, double> edge_h;  // per-edge target sizes
    double chordal_tolerance = 0;  // > 0: the distance from chord to surface stays below it
    double max_angle_deg = 0;      // > 0: the surface turns at most this much per element
    double gradation = 1.2;        // > 1: sizes grow by at most (ratio - 1) per unit length; <= 1: off
    std::optional<Metric3> metric; // a constant anisotropic 3D metric
    std::vector<MetricBox> boxes;  // metrics applying inside boxes
};

// Intersection of two metrics by simultaneous reduction: the largest metric
// (smallest size) in every direction that both ask for.
Metric3 intersect(const Metric3& a, const Metric3& b);
// The isotropic metric of size h.
Metric3 isotropic(double h);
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
