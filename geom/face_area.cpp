#include "geom/face_area.h"

#include "geom/quality.h"

#include <array>
#include <cmath>
#include <vector>

namespace capmesh::geom {

namespace {

// Five-point Gauss-Legendre on [-1, 1].
constexpr std::array<double, 5> kX = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                      0.9061798459386640};
constexpr std::array<double, 5> kW = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                      0.2369268850561891};

struct Failed {};

// |dS/du x dS/dv| at (u, v).
double area_density(const KernelView& k, int face, double u, double v) {
    capmesh_surface_eval s{};
    const double uv[2] = {u, v};
    if (!CAPMESH_SUCCEEDED(k.kernel().eval_face(k.model(), face, uv, 1, &s))) throw Failed{};
    const double g = norm(cross(P3{s.du[0], s.du[1], s.du[2]}, P3{s.dv[0], s.dv[1], s.dv[2]}));
    if (!std::isfinite(g)) throw Failed{};
    return g;
}

// A quadrature's value, a second quantity integrated along with it, and a
// bound on the value's error.
struct Sum {
    double value = 0, along = 0, error = 0;
};

// Five-point Gauss on [a, b] of f, which gives {value, along}.
template <class F>
Sum gauss(const F& f, double a, double b) {
    Sum s;
    for (size_t q = 0; q < kX.size(); ++q) {
        const auto [value, along] = f(0.5 * (a + b) + 0.5 * (b - a) * kX[q]);
        s.value += kW[q] * value;
        s.along += kW[q] * along;
    }
    s.value *= 0.5 * (b - a);
    s.along *= 0.5 * (b - a);
    return s;
}

// Adaptive: a piece is split until its halves agree with it within `tol`,
// or `depth` levels down; what they still disagree by is the error.
template <class F>
Sum refine(const F& f, double a, double b, const Sum& whole, double tol, int depth) {
    const double m = 0.5 * (a + b);
    const Sum left = gauss(f, a, m), right = gauss(f, m, b);
    const double miss = std::fabs(left.value + right.value - whole.value);
    if (depth == 0 || miss <= tol) return {left.value + right.value, left.along + right.along, miss};
    const Sum l = refine(f, a, m, left, 0.5 * tol, depth - 1), r = refine(f, m, b, right, 0.5 * tol, depth - 1);
    return {l.value + r.value, l.along + r.along, l.error + r.error};
}

// The integral of f over [a, b], first cut in `pieces`, to about `tol`.
template <class F>
Sum integrate(const F& f, double a, double b, int pieces, double tol, int depth) {
    Sum sum;
    for (int i = 0; i < pieces; ++i) {
        const double x0 = a + (b - a) * i / pieces, x1 = a + (b - a) * (i + 1) / pieces;
        const Sum s = refine(f, x0, x1, gauss(f, x0, x1), tol / pieces, depth);
        sum.value += s.value, sum.along += s.along, sum.error += s.error;
    }
    return sum;
}

// The integral of the density from `from` to `to` along one parameter, the
// other held: along u when `along_u`. A density with a kink or a jump (a C0
// knot line) is refined a few levels only; the error says what is left.
Sum line_integral(const KernelView& k, int face, bool along_u, double from, double to, double fixed, double tol) {
    auto density = [&](double x) {
        return std::pair{along_u ? area_density(k, face, x, fixed) : area_density(k, face, fixed, x), 0.0};
    };
    return integrate(density, from, to, 1, tol, 5);
}

struct PcurvePoint {
    double uv[2], d[2];
};

PcurvePoint pcurve_at(const KernelView& k, int coedge, double t) {
    capmesh_pcurve_eval e{};
    if (!CAPMESH_SUCCEEDED(k.kernel().eval_pcurve(k.model(), coedge, t, 1, &e))) throw Failed{};
    return {{e.uv[0], e.uv[1]}, {e.d1[0], e.d1[1]}};
}

// The 3D length of an edge, roughly: it sets how finely its pcurve is integrated.
double rough_length(const KernelView& k, int edge, double t0, double t1) {
    double length = 0;
    P3 last{};
    for (int i = 0; i <= 8; ++i) {
        capmesh_curve_eval e{};
        if (!CAPMESH_SUCCEEDED(k.kernel().eval_edge(k.model(), edge, t0 + (t1 - t0) * i / 8, 0, &e))) return 0;
        const P3 p{e.p[0], e.p[1], e.p[2]};
        if (i) length += norm(sub(p, last));
        last = p;
    }
    return length;
}

}  // namespace

std::optional<FaceArea> face_area(const KernelView& k, int face, double h) {
    const auto info = k.face(face);
    const double period[2] = {info.periodic_u ? info.period_u : 0, info.periodic_v ? info.period_v : 0};
    struct Piece {
        int coedge;
        double t0, t1;  // walked from t0 to t1 (the loop's direction)
        double shift[2];  // added to the pcurve's uv, so the loop is continuous in uv
        int pieces;
    };
    std::vector<Piece> pieces;
    bool wraps_u = false, wraps_v = false;
    try {
        for (int loop : k.adjacent(CAPMESH_FACE, face, CAPMESH_LOOP)) {
            double shift[2] = {0, 0}, last[2] = {0, 0}, first[2] = {0, 0};
            bool started = false;
            for (int c : k.adjacent(CAPMESH_LOOP, loop, CAPMESH_COEDGE)) {
                const auto ci = k.coedge(c);
                const auto ei = k.edge(ci.edge);
                const double t0 = ci.sense > 0 ? ei.t_range[0] : ei.t_range[1];
                const double t1 = ci.sense > 0 ? ei.t_range[1] : ei.t_range[0];
                const PcurvePoint start = pcurve_at(k, c, t0), end = pcurve_at(k, c, t1);
                // Where this pcurve starts a period away from where the last
                // ended, it is shifted onto the last one's sheet.
                for (int d = 0; d < 2; ++d)
                    if (started && period[d] > 0)
                        shift[d] += period[d] * std::round((last[d] - (start.uv[d] + shift[d])) / period[d]);
                if (!started)
                    for (int d = 0; d < 2; ++d) first[d] = start.uv[d];
                started = true;
                for (int d = 0; d < 2; ++d) last[d] = end.uv[d] + shift[d];
                const double length = ei.degenerate ? 0 : rough_length(k, ci.edge, ei.t_range[0], ei.t_range[1]);
                const int n = 2 + static_cast<int>(std::min(62.0, h > 0 ? length / h : 0.0));
                pieces.push_back({c, t0, t1, {shift[0], shift[1]}, n});
            }
            if (!started) continue;
            for (int d = 0; d < 2; ++d)
                if (period[d] > 0 && std::fabs(last[d] - first[d]) > 0.5 * period[d]) (d == 0 ? wraps_u : wraps_v) = true;
        }
        if (wraps_u && wraps_v) return std::nullopt;
        // Area = the loop integral of F dv, F(u, v) the density integrated
        // along u from the box's edge, or of -G du with G along v. A loop
        // that wraps around the u period has dv = 0 along it, so it needs the
        // second form; one wrapping in v the first.
        const bool along_u = !wraps_u;
        // Tolerances from the face's own scale: its box in (u, v) times the
        // mean density on a 3 x 3 grid. Relative to each piece, a piece whose
        // integrand is nought (a pcurve along u in the first form) would be
        // refined to the last level.
        const double du = info.u_range[1] - info.u_range[0], dv = info.v_range[1] - info.v_range[0];
        double density = 0;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                density += area_density(k, face, info.u_range[0] + du * (a + 0.5) / 3, info.v_range[0] + dv * (b + 0.5) / 3) / 9;
        const double scale = density * du * dv;
        if (!(scale > 0)) return FaceArea{0, 0};
        const double outer_tol = 1e-4 * scale / static_cast<double>(pieces.size());
        Sum total;
        for (const Piece& p : pieces) {
            // The outer integrand, and the inner integral's error weighted
            // the same way, integrated along.
            auto integrand = [&](double t) {
                const PcurvePoint c = pcurve_at(k, p.coedge, t);
                const double u = c.uv[0] + p.shift[0], v = c.uv[1] + p.shift[1];
                const double span = std::fabs(along_u ? u - info.u_range[0] : v - info.v_range[0]);
                const double inner_tol = 1e-5 * density * span;
                const Sum inner = along_u ? line_integral(k, face, true, info.u_range[0], u, v, inner_tol)
                                          : line_integral(k, face, false, info.v_range[0], v, u, inner_tol);
                const double weight = along_u ? c.d[1] : -c.d[0];
                return std::pair{weight * inner.value, std::fabs(weight) * inner.error};
            };
            const Sum s = integrate(integrand, p.t0, p.t1, p.pieces, outer_tol, 5);
            total.value += s.value;
            total.error += s.error + std::fabs(s.along);
        }
        if (!std::isfinite(total.value) || !std::isfinite(total.error)) return std::nullopt;
        return FaceArea{std::fabs(total.value), total.error};
    } catch (const Failed&) {
        return std::nullopt;
    }
}

}  // namespace capmesh::geom
