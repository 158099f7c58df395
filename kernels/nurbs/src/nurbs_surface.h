// A rational tensor-product B-spline surface.
#pragma once

#include "knots.h"
#include "vec.h"

#include <array>
#include <string>
#include <vector>

namespace capmesh::nurbs {

struct SurfaceDerivatives {
    Vec3 p, du, dv, duu, duv, dvv;
};

struct PrincipalCurvatures {
    double k1 = 0, k2 = 0;  // k1 >= k2, signed against the normal du x dv
    Vec3 dir1, dir2;
    bool valid = false;     // false where the first fundamental form is singular
};

class NurbsSurface {
public:
    NurbsSurface() = default;
    // poles[i * nv + j] is pole (i, j): i along u, j along v. `weights` empty
    // means non-rational.
    NurbsSurface(KnotVector u, KnotVector v, std::vector<Vec3> poles, std::vector<double> weights = {});

    // Nothing when valid, else the first problem located under the surface
    // object ("/knots/1/4", "/poles/2/3", "/weights/0/1").
    MaybeProblem validate() const;

    const KnotVector& u_knots() const { return u_; }
    const KnotVector& v_knots() const { return v_; }
    int nu() const { return u_.pole_count(); }
    int nv() const { return v_.pole_count(); }
    const Vec3& pole(int i, int j) const { return poles_[static_cast<size_t>(i * nv() + j)]; }
    double weight(int i, int j) const { return weights_.empty() ? 1.0 : weights_[static_cast<size_t>(i * nv() + j)]; }
    const std::vector<Vec3>& poles() const { return poles_; }
    const std::vector<double>& weights() const { return weights_; }

    // Position and derivatives up to `order` (<= 2): A3.6 on the weighted net
    // and the rational quotient rule of A4.4. uv is brought into the domain.
    SurfaceDerivatives evaluate(double u, double v, int order = 0) const;
    Vec3 point(double u, double v) const { return evaluate(u, v, 0).p; }

    // Bounding box of the control net (contains the surface: convex hull property).
    void control_box(double box[6]) const;

private:
    KnotVector u_, v_;
    std::vector<Vec3> poles_;
    std::vector<double> weights_;
    std::vector<std::array<double, 4>> homogeneous_;  // (w P, w) per pole, for evaluate()
    std::array<double, 6> control_box_{};              // for control_box()
};

// From the fundamental forms (Weingarten map, paper eq. 10).
PrincipalCurvatures principal_curvatures(const SurfaceDerivatives& d);

}  // namespace capmesh::nurbs
