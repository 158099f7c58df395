#include "predicates.h"

#include <cmath>
#include <limits>

namespace capmesh::mesher {

namespace {

// Exact error-free transformations (Shewchuk 1997; Dekker, Knuth).
inline void two_sum(double a, double b, double& x, double& y) {
    x = a + b;
    const double bv = x - a, av = x - bv;
    y = (a - av) + (b - bv);
}
inline void two_diff(double a, double b, double& x, double& y) {
    x = a - b;
    const double bv = a - x, av = x + bv;
    y = (a - av) + (bv - b);
}
inline void two_product(double a, double b, double& x, double& y) {
    x = a * b;
    y = std::fma(a, b, -x);  // exact with a fused multiply-add
}

// Adds b to the expansion e (n nonoverlapping components, increasing
// magnitude) exactly, writing the result to h without zero components
// (Shewchuk's grow_expansion_zeroelim). Returns its length.
int grow_expansion(int n, const double* e, double b, double* h) {
    double q = b;
    int len = 0;
    for (int i = 0; i < n; ++i) {
        double sum, err;
        two_sum(q, e[i], sum, err);
        if (err != 0) h[len++] = err;
        q = sum;
    }
    if (q != 0 || len == 0) h[len++] = q;
    return len;
}

// Exact orient2d: det = (ax - cx)(by - cy) - (ay - cy)(bx - cx), each
// difference and product expanded exactly.
double orient2d_exact(const double a[2], const double b[2], const double c[2]) {
    double acx[2], acy[2], bcx[2], bcy[2];
    two_diff(a[0], c[0], acx[1], acx[0]);
    two_diff(a[1], c[1], acy[1], acy[0]);
    two_diff(b[0], c[0], bcx[1], bcx[0]);
    two_diff(b[1], c[1], bcy[1], bcy[0]);
    // (acx1 + acx0)(bcy1 + bcy0) - (acy1 + acy0)(bcx1 + bcx0): 8 exact products.
    double terms[16];
    int n = 0;
    const double* L[2] = {acx, acy};
    const double* R[2] = {bcy, bcx};
    for (int side = 0; side < 2; ++side)
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                double x, y;
                two_product(L[side][i], R[side][j], x, y);
                if (side == 1) {
                    x = -x;
                    y = -y;
                }
                terms[n++] = y;
                terms[n++] = x;
            }
    // Accumulate the 16 components exactly.
    double acc[40], next[40];
    int len = 0;
    for (int t = 0; t < n; ++t) {
        if (terms[t] == 0) continue;
        len = grow_expansion(len, acc, terms[t], next);
        for (int s = 0; s < len; ++s) acc[s] = next[s];
    }
    // The largest component carries the sign.
    return len ? acc[len - 1] : 0.0;
}

}  // namespace

double orient2d_value(const double a[2], const double b[2], const double c[2]) {
    const double detleft = (a[0] - c[0]) * (b[1] - c[1]);
    const double detright = (a[1] - c[1]) * (b[0] - c[0]);
    const double det = detleft - detright;
    // Shewchuk's error bound for the floating-point evaluation.
    constexpr double eps = std::numeric_limits<double>::epsilon() * 0.5;
    const double bound = (3.0 + 16.0 * eps) * eps * (std::abs(detleft) + std::abs(detright));
    if (det > bound || -det > bound) return det;
    return orient2d_exact(a, b, c);
}

int orient2d(const double a[2], const double b[2], const double c[2]) {
    const double d = orient2d_value(a, b, c);
    return d > 0 ? 1 : d < 0 ? -1 : 0;
}

int incircle(const double a[2], const double b[2], const double c[2], const double d[2]) {
    const double adx = a[0] - d[0], ady = a[1] - d[1];
    const double bdx = b[0] - d[0], bdy = b[1] - d[1];
    const double cdx = c[0] - d[0], cdy = c[1] - d[1];
    const double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy, clift = cdx * cdx + cdy * cdy;
    const double det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) + clift * (adx * bdy - bdx * ady);
    const double permanent = alift * (std::abs(bdx * cdy) + std::abs(cdx * bdy)) +
                             blift * (std::abs(cdx * ady) + std::abs(adx * cdy)) +
                             clift * (std::abs(adx * bdy) + std::abs(bdx * ady));
    constexpr double eps = std::numeric_limits<double>::epsilon() * 0.5;
    const double bound = (10.0 + 96.0 * eps) * eps * permanent;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    // Near-cocircular: recompute in extended precision.
    using L = long double;
    const L ax = L(a[0]) - d[0], ay = L(a[1]) - d[1], bx = L(b[0]) - d[0], by = L(b[1]) - d[1];
    const L cx = L(c[0]) - d[0], cy = L(c[1]) - d[1];
    const L e = (ax * ax + ay * ay) * (bx * cy - cx * by) + (bx * bx + by * by) * (cx * ay - ax * cy) +
                (cx * cx + cy * cy) * (ax * by - bx * ay);
    return e > 0 ? 1 : e < 0 ? -1 : 0;
}

}  // namespace capmesh::mesher
