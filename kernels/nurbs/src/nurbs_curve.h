// A rational B-spline curve in D dimensions (D = 3 for edges, 2 for pcurves).
#pragma once

#include "knots.h"
#include "vec.h"

#include <string>
#include <vector>

namespace capmesh::nurbs {

template <size_t D>
struct CurveDerivatives {
    Vec<D> p, d1, d2;  // C(t), C'(t), C''(t)
};

template <size_t D>
class NurbsCurve {
public:
    NurbsCurve() = default;
    // `weights` empty means non-rational (all 1).
    NurbsCurve(KnotVector knots, std::vector<Vec<D>> poles, std::vector<double> weights = {});

    // Nothing when valid, else the first problem, located under the curve
    // object ("/weights/3": "weight 3 (-1) is not a positive finite number").
    MaybeProblem validate() const;

    const KnotVector& knots() const { return knots_; }
    const std::vector<Vec<D>>& poles() const { return poles_; }
    const std::vector<double>& weights() const { return weights_; }
    bool rational() const { return !weights_.empty(); }
    double start() const { return knots_.start(); }
    double end() const { return knots_.end(); }

    // Position and derivatives up to `order` (<= 2), by A3.2 on the weighted
    // poles and the rational quotient rule (A4.2). t is brought into the domain.
    CurveDerivatives<D> evaluate(double t, int order = 0) const;
    Vec<D> point(double t) const { return evaluate(t, 0).p; }

private:
    KnotVector knots_;
    std::vector<Vec<D>> poles_;
    std::vector<double> weights_;
};

using Curve3 = NurbsCurve<3>;
using Curve2 = NurbsCurve<2>;

// Curvature |C' x C''| / |C'|^3 of a 3D curve; 0 where C' vanishes.
double curvature(const CurveDerivatives<3>& d);

// Length of a 3D curve over [a, b] by adaptive Gauss-Legendre quadrature.
double arc_length(const Curve3& curve, double a, double b);

}  // namespace capmesh::nurbs
