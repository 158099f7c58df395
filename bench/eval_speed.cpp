// eval-speed [--calls N]: nanoseconds per surface evaluation with first and
// second derivatives, the NURBS kernel's evaluator against OpenCASCADE's
// GeomAdaptor_Surface::D1/D2 on the same surfaces (converted pole for pole),
// at the same pseudo-random points, in one run. Prints a table, and the
// largest difference between the two evaluators' points and derivatives
// (relative to the surface's size) so that a fast wrong answer shows.
#include "knots.h"
#include "nurbs_surface.h"
#include "occ_nurbs.h"

#include <CLI/CLI.hpp>
#include <GeomAdaptor_Surface.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace capmesh::nurbs;

namespace {

// A clamped knot vector of `spans` equal spans, uneven by `jitter`.
KnotVector clamped(int degree, int spans, std::mt19937& rng) {
    std::vector<double> k(static_cast<size_t>(degree + 1), 0.0);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    for (int s = 1; s < spans; ++s) k.push_back((s + jitter(rng)) / spans);
    k.insert(k.end(), static_cast<size_t>(degree + 1), 1.0);
    return KnotVector(degree, k, static_cast<int>(k.size()) - degree - 1, false);
}

// A wavy patch of degree (p, p) over `spans` x `spans` spans; rational with
// weights in [0.5, 2] when asked.
NurbsSurface patch(int p, int spans, bool rational, unsigned seed) {
    std::mt19937 rng(seed);
    KnotVector u = clamped(p, spans, rng), v = clamped(p, spans, rng);
    std::uniform_real_distribution<double> bump(-0.1, 0.1), weight(0.5, 2.0);
    std::vector<Vec3> poles;
    std::vector<double> weights;
    for (int i = 0; i < u.pole_count(); ++i)
        for (int j = 0; j < v.pole_count(); ++j) {
            poles.push_back(Vec3{{static_cast<double>(i) / (u.pole_count() - 1), static_cast<double>(j) / (v.pole_count() - 1), bump(rng)}});
            if (rational) weights.push_back(weight(rng));
        }
    return NurbsSurface(u, v, poles, weights);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Row {
    std::string name;
    double ours_d1, occ_d1, ours_d2, occ_d2, difference;
};

Row measure(const std::string& name, const NurbsSurface& s, size_t calls) {
    const auto occ = capmesh::bench::to_occ_surface(s);
    GeomAdaptor_Surface adaptor(occ);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> uv(2 * calls);
    for (double& x : uv) x = unit(rng);
    Row r{name, 0, 0, 0, 0, 0};
    double sink = 0;
    for (int order : {1, 2}) {
        auto start = std::chrono::steady_clock::now();
        for (size_t i = 0; i < calls; ++i) {
            const SurfaceDerivatives d = s.evaluate(uv[2 * i], uv[2 * i + 1], order);
            sink += d.p[0] + d.du[1] + d.duv[2];
        }
        (order == 1 ? r.ours_d1 : r.ours_d2) = seconds_since(start) * 1e9 / static_cast<double>(calls);
        start = std::chrono::steady_clock::now();
        gp_Pnt p;
        gp_Vec du, dv, duu, dvv, duv;
        for (size_t i = 0; i < calls; ++i) {
            if (order == 1) adaptor.D1(uv[2 * i], uv[2 * i + 1], p, du, dv);
            else adaptor.D2(uv[2 * i], uv[2 * i + 1], p, du, dv, duu, dvv, duv);
            sink += p.X() + du.Y() + duv.Z();
        }
        (order == 1 ? r.occ_d1 : r.occ_d2) = seconds_since(start) * 1e9 / static_cast<double>(calls);
    }
    // The two agree: points and derivatives, relative to the patch's size (1).
    for (size_t i = 0; i < std::min<size_t>(calls, 10000); ++i) {
        const SurfaceDerivatives d = s.evaluate(uv[2 * i], uv[2 * i + 1], 2);
        gp_Pnt p;
        gp_Vec du, dv, duu, dvv, duv;
        adaptor.D2(uv[2 * i], uv[2 * i + 1], p, du, dv, duu, dvv, duv);
        const double scale = 1 + std::max({std::abs(duu.X()), std::abs(duu.Y()), std::abs(duu.Z())});
        for (int c = 0; c < 3; ++c) {
            r.difference = std::max(r.difference, std::abs(d.p[static_cast<size_t>(c)] - p.Coord(c + 1)));
            r.difference = std::max(r.difference, std::abs(d.du[static_cast<size_t>(c)] - du.Coord(c + 1)) / scale);
            r.difference = std::max(r.difference, std::abs(d.duu[static_cast<size_t>(c)] - duu.Coord(c + 1)) / scale);
            r.difference = std::max(r.difference, std::abs(d.duv[static_cast<size_t>(c)] - duv.Coord(c + 1)) / scale);
        }
    }
    if (sink == 1234.5) std::puts("");  // keeps the loops
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"ns per surface evaluation: the NURBS kernel against OpenCASCADE"};
    size_t calls = 400000;
    app.add_option("--calls", calls, "evaluations per surface and order");
    CLI11_PARSE(app, argc, argv);
    const std::vector<std::pair<std::string, NurbsSurface>> surfaces = {
        {"rational bicubic 8x8 spans", patch(3, 8, true, 1)},
        {"rational biquadratic 8x8 spans", patch(2, 8, true, 2)},
        {"bicubic 8x8 spans", patch(3, 8, false, 3)},
        {"rational bicubic 64x64 spans", patch(3, 64, true, 4)},
    };
    std::printf("%-32s %10s %10s %7s %10s %10s %7s %10s\n", "surface", "ours D1", "OCC D1", "ratio", "ours D2", "OCC D2",
                "ratio", "max diff");
    for (const auto& [name, s] : surfaces) {
        const Row r = measure(name, s, calls);
        std::printf("%-32s %8.1fns %8.1fns %6.2fx %8.1fns %8.1fns %6.2fx %10.1e\n", r.name.c_str(), r.ours_d1, r.occ_d1,
                    r.occ_d1 / r.ours_d1, r.ours_d2, r.occ_d2, r.occ_d2 / r.ours_d2, r.difference);
    }
    return 0;
}
