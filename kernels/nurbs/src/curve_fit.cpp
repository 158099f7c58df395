#include "curve_fit.h"

#include <cmath>
#include <stdexcept>

namespace capmesh::nurbs {

template <size_t D>
NurbsCurve<D> interpolate_curve(const std::vector<double>& t, const std::vector<Vec<D>>& points, int degree) {
    const size_t n = t.size();
    if (n != points.size() || n < static_cast<size_t>(degree) + 1 || degree < 1)
        throw std::invalid_argument("interpolation needs as many parameters as points, and more points than the degree");
    for (size_t k = 1; k < n; ++k)
        if (!(t[k] > t[k - 1])) throw std::invalid_argument("interpolation parameters must increase strictly");
    const size_t p = static_cast<size_t>(degree);
    // Knots by averaging p consecutive parameters (NURBS Book eq. 9.8).
    std::vector<double> knots(n + p + 1);
    for (size_t i = 0; i <= p; ++i) {
        knots[i] = t.front();
        knots[n + i] = t.back();
    }
    for (size_t j = 1; j + p < n; ++j) {
        double sum = 0;
        for (size_t i = j; i < j + p; ++i) sum += t[i];
        knots[j + p] = sum / static_cast<double>(p);
    }
    const KnotVector kv(degree, knots, static_cast<int>(n), false);
    // The collocation matrix is banded (p + 1 non-zeros a row) and totally
    // positive, so elimination without pivoting is stable; it is small.
    std::vector<double> a(n * n, 0.0);
    BasisDerivatives b;
    for (size_t k = 0; k < n; ++k) {
        kv.basis(t[k], 0, b);
        for (size_t j = 0; j <= p; ++j) a[k * n + static_cast<size_t>(b.span) - p + j] = b.ders[0][j];
    }
    std::vector<Vec<D>> rhs = points;
    for (size_t c = 0; c < n; ++c) {
        const double pivot = a[c * n + c];
        if (!(std::abs(pivot) > 1e-300)) throw std::invalid_argument("interpolation: singular collocation matrix");
        for (size_t r = c + 1; r < n && r <= c + p + 1; ++r) {
            const double f = a[r * n + c] / pivot;
            if (f == 0) continue;
            for (size_t j = c; j < n && j <= c + 2 * p + 1; ++j) a[r * n + j] -= f * a[c * n + j];
            rhs[r] = rhs[r] - rhs[c] * f;
        }
    }
    std::vector<Vec<D>> poles(n);
    for (size_t c = n; c-- > 0;) {
        Vec<D> x = rhs[c];
        for (size_t j = c + 1; j < n && j <= c + 2 * p + 1; ++j) x = x - poles[j] * a[c * n + j];
        poles[c] = x * (1 / a[c * n + c]);
    }
    return NurbsCurve<D>(kv, std::move(poles));
}

template NurbsCurve<2> interpolate_curve<2>(const std::vector<double>&, const std::vector<Vec<2>>&, int);
template NurbsCurve<3> interpolate_curve<3>(const std::vector<double>&, const std::vector<Vec<3>>&, int);

}  // namespace capmesh::nurbs
