#include "surface_cut.h"

#include "curve_fit.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace capmesh::nurbs {

namespace {

constexpr double kPi = 3.14159265358979323846;

// v* on the iso-u line u: the single sign change of inside() from v0 to v1.
double crossing(const NurbsSurface& s, const std::function<double(const Vec3&)>& inside, double u) {
    const double v0 = s.v_knots().start(), v1 = s.v_knots().end();
    constexpr int kScan = 64;
    int changes = 0;
    double lo = v0, hi = v1;
    double previous = inside(s.point(u, v0));
    if (!(previous < 0)) throw std::invalid_argument("its root section is not inside the body");
    for (int k = 1; k <= kScan; ++k) {
        const double v = v0 + (v1 - v0) * k / kScan;
        const double f = inside(s.point(u, v));
        if ((f > 0) != (previous > 0)) {
            if (changes++ == 0) {
                lo = v0 + (v1 - v0) * (k - 1) / kScan;
                hi = v;
            }
        }
        previous = f;
    }
    if (!(previous > 0)) throw std::invalid_argument("its tip is not outside the body");
    if (changes != 1) throw std::invalid_argument("it leaves the body more than once along its span");
    for (int i = 0; i < 200 && hi - lo > 1e-15 * (v1 - v0); ++i) {
        const double mid = 0.5 * (lo + hi);
        (inside(s.point(u, mid)) < 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

SurfaceCut cut_surface(const NurbsSurface& s, const std::function<double(const Vec3&)>& inside, const NurbsSurface& body,
                       const ParamBox& body_box, double tolerance) {
    const double u0 = s.u_knots().start(), u1 = s.u_knots().end();
    // Samples denser at both ends (a leading edge curves fastest there), more
    // of them until the interpolants agree between samples within a tenth of
    // the tolerance.
    for (int n = 32; n <= 4096; n *= 2) {
        std::vector<double> t(static_cast<size_t>(n) + 1);
        std::vector<Vec2> on_s, on_b;
        std::vector<Vec3> xyz;
        double seed[2] = {0, 0};
        for (int k = 0; k <= n; ++k) {
            const double u = u0 + (u1 - u0) * 0.5 * (1 - std::cos(kPi * k / n));
            t[static_cast<size_t>(k)] = u;
            const double v = crossing(s, inside, u);
            const Vec3 p = s.point(u, v);
            const SurfaceProjection f = project_to_surface(body, p, k == 0 ? nullptr : seed, body_box);
            if (!(f.distance <= 0.1 * tolerance))
                throw std::invalid_argument("the intersection leaves the body's face (" + std::to_string(f.distance) +
                                            " from it)");
            seed[0] = f.u;
            seed[1] = f.v;
            on_s.push_back({{u, v}});
            on_b.push_back({{f.u, f.v}});
            xyz.push_back(p);
        }
        SurfaceCut cut{interpolate_curve<3>(t, xyz), interpolate_curve<2>(t, on_s), interpolate_curve<2>(t, on_b),
                       on_s.front()[1], on_s.back()[1]};
        double worst = 0;
        for (size_t k = 0; k + 1 < t.size(); ++k) {
            const double m = 0.5 * (t[k] + t[k + 1]);
            const Vec3 c = cut.curve.point(m);
            const Vec2 a = cut.on_surface.point(m), b = cut.on_body.point(m);
            worst = std::max({worst, distance(s.point(a[0], a[1]), c), distance(body.point(b[0], b[1]), c)});
        }
        if (worst <= 0.1 * tolerance) return cut;
    }
    throw std::invalid_argument("the intersection curve could not be fitted within the model tolerance");
}

}  // namespace capmesh::nurbs
