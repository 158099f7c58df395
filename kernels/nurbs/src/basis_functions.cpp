// The basis functions of a knot vector and their derivatives (The NURBS Book,
// A2.1 and A2.3): every curve and surface evaluation runs through here, so
// this file is built at -O3 (kernels/nurbs/CMakeLists.txt).
#include "knots.h"

#include <algorithm>

namespace capmesh::nurbs {

int KnotVector::find_span(double t) const {
    if (t >= u_[n_]) {
        int s = n_ - 1;
        while (s > p_ && u_[s] == u_[s + 1]) --s;  // last non-empty span
        return s;
    }
    if (t <= u_[p_]) {
        int s = p_;
        while (s < n_ - 1 && u_[s] == u_[s + 1]) ++s;
        return s;
    }
    // Binary search for knots[s] <= t < knots[s+1].
    const auto it = std::upper_bound(u_.begin() + p_, u_.begin() + n_ + 1, t);
    return static_cast<int>(it - u_.begin()) - 1;
}

namespace {

// A2.3 for degree p (a template argument for the small degrees, so the
// arrays are (p+1)^2 and the loops unroll; kDynamic for any other), on the
// knots u around span s.
constexpr int kDynamic = -1;

// `inv` holds the span's inverse knot differences (1 / ndu[j][r] of A2.3 at
// j * (j - 1) / 2 + r): no division is left.
template <int P, int Order>
void basis_at(const double* u, const double* inv, int s, int degree, double t, BasisDerivatives& out) {
    constexpr int kSize = P == kDynamic ? kMaxDegree + 1 : P + 1;
    const int p = P == kDynamic ? degree : P;
    constexpr int order = Order;
    out.span = s;
    auto inverse = [inv](int j, int r) { return inv[j * (j - 1) / 2 + r]; };
    // ndu holds the basis functions (upper triangle).
    double ndu[kSize][kSize];
    double left[kSize], right[kSize];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = t - u[s + 1 - j];
        right[j] = u[s + j] - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double temp = ndu[r][j - 1] * inverse(j, r);
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    for (int j = 0; j <= p; ++j) out.ders[0][static_cast<size_t>(j)] = ndu[j][p];
    const int n = std::min(order, p);
    for (int k = n + 1; k <= order; ++k)
        for (int j = 0; j <= p; ++j) out.ders[static_cast<size_t>(k)][static_cast<size_t>(j)] = 0.0;
    double a[2][kSize];
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= n; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] * inverse(pk + 1, rk);
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) * inverse(pk + 1, rk + j);
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] * inverse(pk + 1, r);
                d += a[s2][k] * ndu[r][pk];
            }
            out.ders[static_cast<size_t>(k)][static_cast<size_t>(r)] = d;
            std::swap(s1, s2);
        }
    }
    double factor = p;
    for (int k = 1; k <= n; ++k) {
        for (int j = 0; j <= p; ++j) out.ders[static_cast<size_t>(k)][static_cast<size_t>(j)] *= factor;
        factor *= (p - k);
    }
}

}  // namespace

void KnotVector::basis(double t, int order, BasisDerivatives& out) const {
    const int s = find_span(t);
    const double* inv = &inverse_differences_[static_cast<size_t>((s - p_) * (p_ * (p_ + 1) / 2))];
    auto at_degree = [&]<int P>() {
        switch (order) {
            case 0: return basis_at<P, 0>(u_.data(), inv, s, p_, t, out);
            case 1: return basis_at<P, 1>(u_.data(), inv, s, p_, t, out);
            default: return basis_at<P, 2>(u_.data(), inv, s, p_, t, out);
        }
    };
    switch (p_) {
        case 1: return at_degree.operator()<1>();
        case 2: return at_degree.operator()<2>();
        case 3: return at_degree.operator()<3>();
        case 4: return at_degree.operator()<4>();
        case 5: return at_degree.operator()<5>();
        default: return at_degree.operator()<kDynamic>();
    }
}

}  // namespace capmesh::nurbs
