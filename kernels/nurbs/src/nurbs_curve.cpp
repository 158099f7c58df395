#include "nurbs_curve.h"

#include <sstream>

namespace capmesh::nurbs {

template <size_t D>
NurbsCurve<D>::NurbsCurve(KnotVector knots, std::vector<Vec<D>> poles, std::vector<double> weights)
    : knots_(std::move(knots)), poles_(std::move(poles)), weights_(std::move(weights)) {}

template <size_t D>
MaybeProblem NurbsCurve<D>::validate() const {
    std::ostringstream why;
    if (static_cast<int>(poles_.size()) != knots_.pole_count()) {
        why << "wrong number of poles: the knots and degree are for " << knots_.pole_count() << " poles, but "
            << poles_.size() << " are given";
        return Problem{"/poles", why.str()};
    }
    if (auto k = knots_.validate()) return k;
    for (size_t i = 0; i < poles_.size(); ++i)
        if (!is_finite(poles_[i])) {
            why << "pole " << i << " has a NaN or infinite coordinate";
            return Problem{"/poles/" + std::to_string(i), why.str()};
        }
    if (!weights_.empty()) {
        if (weights_.size() != poles_.size()) {
            why << "there are " << weights_.size() << " weights for " << poles_.size() << " poles";
            return Problem{"/weights", why.str()};
        }
        for (size_t i = 0; i < weights_.size(); ++i)
            if (!(weights_[i] > 0) || !std::isfinite(weights_[i])) {
                why << "weight " << i << " (" << weights_[i] << ") is not a positive finite number";
                return Problem{"/weights/" + std::to_string(i), why.str()};
            }
    }
    if (knots_.periodic()) {
        const int p = knots_.degree(), n = knots_.pole_count();
        for (int i = 0; i < p; ++i) {
            const bool same_weight = weights_.empty() || weights_[i] == weights_[n - p + i];
            if (!(poles_[i] == poles_[n - p + i]) || !same_weight) {
                why << "a periodic curve repeats its first " << p << " poles at the end: pole " << n - p + i
                    << " differs from pole " << i;
                return Problem{"/poles/" + std::to_string(n - p + i), why.str()};
            }
        }
    }
    return std::nullopt;
}

template <size_t D>
CurveDerivatives<D> NurbsCurve<D>::evaluate(double t, int order) const {
    t = knots_.to_domain(t);
    BasisDerivatives b;
    knots_.basis(t, order, b);
    const int p = knots_.degree();
    // Weighted derivatives A^(k) and w^(k).
    Vec<D> A[3] = {};
    double w[3] = {0, 0, 0};
    for (int j = 0; j <= p; ++j) {
        const int i = b.span - p + j;
        const double wi = weights_.empty() ? 1.0 : weights_[i];
        for (int k = 0; k <= order; ++k) {
            A[k] += poles_[i] * (b.ders[k][j] * wi);
            w[k] += b.ders[k][j] * wi;
        }
    }
    CurveDerivatives<D> out;
    out.p = A[0] / w[0];
    if (order >= 1) out.d1 = (A[1] - out.p * w[1]) / w[0];
    if (order >= 2) out.d2 = (A[2] - out.d1 * (2 * w[1]) - out.p * w[2]) / w[0];
    return out;
}

template class NurbsCurve<2>;
template class NurbsCurve<3>;

double curvature(const CurveDerivatives<3>& d) {
    const double s = norm(d.d1);
    if (s == 0) return 0;
    return norm(cross(d.d1, d.d2)) / (s * s * s);
}

namespace {
// 5-point Gauss-Legendre on [a, b] of |C'|.
double gauss5(const Curve3& c, double a, double b) {
    static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                0.9061798459386640};
    static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                                0.2369268850561891};
    const double h = 0.5 * (b - a), m = 0.5 * (a + b);
    double s = 0;
    for (int i = 0; i < 5; ++i) s += w[i] * norm(c.evaluate(m + h * x[i], 1).d1);
    return s * h;
}
double adaptive(const Curve3& c, double a, double b, double whole, int depth) {
    const double m = 0.5 * (a + b);
    const double left = gauss5(c, a, m), right = gauss5(c, m, b);
    if (depth <= 0 || std::abs(left + right - whole) <= 1e-12 * std::max(1.0, std::abs(whole)))
        return left + right;
    return adaptive(c, a, m, left, depth - 1) + adaptive(c, m, b, right, depth - 1);
}
}  // namespace

double arc_length(const Curve3& curve, double a, double b) {
    if (b < a) std::swap(a, b);
    double total = 0;
    // Integrate span by span: |C'| is smooth inside each knot span.
    std::vector<double> cuts{a};
    for (double k : curve.knots().breaks())
        if (k > a && k < b) cuts.push_back(k);
    cuts.push_back(b);
    for (size_t i = 0; i + 1 < cuts.size(); ++i)
        total += adaptive(curve, cuts[i], cuts[i + 1], gauss5(curve, cuts[i], cuts[i + 1]), 12);
    return total;
}

}  // namespace capmesh::nurbs
