// A surface's point and derivatives (A3.6 on the weighted net, the rational
// quotient rule of A4.4): every surface evaluation runs through here, so this
// file is built at -O3 (kernels/nurbs/CMakeLists.txt).
#include "nurbs_surface.h"

#include <algorithm>

namespace capmesh::nurbs {

namespace {

// Homogeneous sums H[k][l] = sum_a sum_b Nu^(k)_a Nv^(l)_b (w P, w) for
// k + l <= Order, contracted along v first (one row sum per a), then along u:
// (p+1)(q+1)(Order+1) + (p+1)(Order+1)(Order+2)/2 four-vector updates
// instead of (p+1)(q+1)(Order+1)(Order+2)/2. Order is a template argument so
// the accumulators stay in registers: the generic loop spent most of its time
// storing and reloading them, and evaluation was most of a blade's meshing.
template <int Order>
void homogeneous_sums(const BasisDerivatives& bu, const BasisDerivatives& bv, int pu, int pv, int nv,
                      const std::array<double, 4>* net, double H[3][3][4]) {
    for (int a = 0; a <= pu; ++a) {
        const size_t first = static_cast<size_t>((bu.span - pu + a) * nv + bv.span - pv);
        double R[Order + 1][4] = {};
        for (int b = 0; b <= pv; ++b) {
            const std::array<double, 4>& q = net[first + static_cast<size_t>(b)];
            for (int l = 0; l <= Order; ++l) {
                const double n = bv.ders[static_cast<size_t>(l)][static_cast<size_t>(b)];
                for (size_t c = 0; c < 4; ++c) R[l][c] += n * q[c];
            }
        }
        for (int k = 0; k <= Order; ++k) {
            const double n = bu.ders[static_cast<size_t>(k)][static_cast<size_t>(a)];
            for (int l = 0; l + k <= Order; ++l)
                for (int c = 0; c < 4; ++c) H[k][l][c] += n * R[l][c];
        }
    }
}

}  // namespace

SurfaceDerivatives NurbsSurface::evaluate(double u, double v, int order) const {
    order = std::clamp(order, 0, 2);
    u = u_.to_domain(u);
    v = v_.to_domain(v);
    BasisDerivatives bu, bv;
    u_.basis(u, order, bu);
    v_.basis(v, order, bv);
    double H[3][3][4] = {};
    switch (order) {
        case 0: homogeneous_sums<0>(bu, bv, u_.degree(), v_.degree(), nv(), homogeneous_.data(), H); break;
        case 1: homogeneous_sums<1>(bu, bv, u_.degree(), v_.degree(), nv(), homogeneous_.data(), H); break;
        default: homogeneous_sums<2>(bu, bv, u_.degree(), v_.degree(), nv(), homogeneous_.data(), H); break;
    }
    auto A = [&](int k, int l) { return Vec3{{H[k][l][0], H[k][l][1], H[k][l][2]}}; };
    auto W = [&](int k, int l) { return H[k][l][3]; };
    // A4.4 with binomials for order <= 2.
    SurfaceDerivatives d;
    const double w0 = W(0, 0);
    d.p = A(0, 0) / w0;
    if (order >= 1) {
        d.du = (A(1, 0) - d.p * W(1, 0)) / w0;
        d.dv = (A(0, 1) - d.p * W(0, 1)) / w0;
    }
    if (order >= 2) {
        d.duu = (A(2, 0) - d.du * (2 * W(1, 0)) - d.p * W(2, 0)) / w0;
        d.dvv = (A(0, 2) - d.dv * (2 * W(0, 1)) - d.p * W(0, 2)) / w0;
        d.duv = (A(1, 1) - d.du * W(0, 1) - d.dv * W(1, 0) - d.p * W(1, 1)) / w0;
    }
    return d;
}

}  // namespace capmesh::nurbs
