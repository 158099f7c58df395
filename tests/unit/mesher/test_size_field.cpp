#include "gradation.h"
#include "size_field.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

using namespace capmesh::mesher;

TEST_CASE("metric intersection by simultaneous reduction keeps the smaller size in every direction", "[smoke][mesher]") {
    const Metric3 a = isotropic(2.0), b = isotropic(0.5);
    const double x[3] = {1, 0, 0}, d[3] = {1, 2, 3};
    CHECK(size_along(intersect(a, b), x) == Approx(0.5));
    CHECK(size_along(intersect(b, a), d) == Approx(0.5));
    // Anisotropic: 0.1 along x, 1 elsewhere, against 0.5 everywhere.
    const Metric3 aniso = {100, 0, 0, 0, 1, 0, 0, 0, 1};
    const Metric3 m = intersect(aniso, isotropic(0.5));
    const double y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
    CHECK(size_along(m, x) == Approx(0.1));
    CHECK(size_along(m, y) == Approx(0.5));
    CHECK(size_along(m, z) == Approx(0.5));
    // Rotated anisotropy: the intersection is no larger than either in any direction.
    const double c = std::cos(0.7), s = std::sin(0.7);
    const Metric3 rot = {c * c * 25 + s * s, c * s * (25 - 1), 0, c * s * (25 - 1), s * s * 25 + c * c, 0, 0, 0, 4};
    const Metric3 both = intersect(rot, aniso);
    for (int k = 0; k < 24; ++k) {
        const double dir[3] = {std::cos(k * 0.26), std::sin(k * 0.26), 0.3};
        CHECK(size_along(both, dir) <= std::min(size_along(rot, dir), size_along(aniso, dir)) * (1 + 1e-9));
    }
}

TEST_CASE("curvature sizes: chordal deviation and angle per element", "[smoke][mesher]") {
    SizeOptions o;
    o.h = 1;
    o.chordal_tolerance = 0.01;
    const SizeField chordal(o, 50);
    CHECK(chordal.curvature_size(1.0 / 2) == Approx(std::sqrt(8 * 0.01 * 2)));
    o.chordal_tolerance = 0;
    o.max_angle_deg = 10;
    const SizeField angle(o, 50);
    CHECK(angle.curvature_size(1.0 / 3) == Approx(10 * M_PI / 180 * 3));
    // A sphere of radius 3 meshed at h = 1 with 10 degrees per element: h = 0.5236.
    capmesh_curvature k{1.0 / 3, 1.0 / 3, {1, 0, 0}, {0, 1, 0}};
    const double p[3] = {0, 0, 3}, t1[3] = {1, 0, 0}, t2[3] = {0, 1, 0};
    CHECK(angle.tangent_size(-1, -1, p, &k, t1, t2) == Approx(10 * M_PI / 180 * 3).epsilon(1e-6));
    // Without curvature refinement the global size holds, and overrides win.
    o.max_angle_deg = 0;
    o.face_h[4] = 0.25;
    const SizeField plain(o, 50);
    CHECK(plain.tangent_size(-1, -1, p, &k, t1, t2) == Approx(1));
    CHECK(plain.tangent_size(4, -1, p, &k, t1, t2) == Approx(0.25));
    CHECK(plain.h_max() == Approx(1));
    CHECK(plain.h_min() == Approx(0.01));
}

TEST_CASE("a metric box refines only inside it", "[smoke][mesher]") {
    SizeOptions o;
    o.h = 1;
    o.boxes.push_back({{0, 0, 0}, {1, 1, 1}, isotropic(0.2)});
    const SizeField f(o, 50);
    const double in[3] = {0.5, 0.5, 0.5}, out[3] = {2, 0.5, 0.5}, t1[3] = {1, 0, 0}, t2[3] = {0, 1, 0};
    CHECK(f.tangent_size(-1, -1, in, nullptr, t1, t2) == Approx(0.2));
    CHECK(f.tangent_size(-1, -1, out, nullptr, t1, t2) == Approx(1));
}

TEST_CASE("gradation bounds the growth of the size away from small sizes", "[smoke][mesher]") {
    Gradation g(1.5, 0.5);
    const double src[3] = {0, 0, 0};
    g.add(src, 0.1);
    for (double x : {0.0, 0.3, 1.0, 2.0, 10.0}) {
        const double p[3] = {x, 0, 0};
        CHECK(g.apply(p, 5.0) == Approx(std::min(5.0, 0.1 + 0.5 * x)));
    }
    Gradation off(1.0, 1);
    off.add(src, 0.1);
    CHECK(off.apply(src, 5.0) == 5.0);
}

TEST_CASE("gradation answers the same from one tree as from many, and against a scan", "[smoke][mesher]") {
    // 1000 sources make trees of several sizes plus a pending buffer; the
    // consolidated index must give the same doubles, and both the brute
    // minimum of h_i + slope |p - x_i|.
    Gradation many(1.2, 0.1);
    std::vector<std::array<double, 4>> sources;
    unsigned state = 12345;
    auto next = [&] {
        state = state * 1103515245u + 12345u;
        return static_cast<double>((state >> 8) & 0xffff) / 65536.0;
    };
    for (int i = 0; i < 1000; ++i) {
        const std::array<double, 4> s{next() * 10, next() * 10, next(), 0.05 + next()};
        sources.push_back(s);
        many.add(s.data(), s[3]);
    }
    Gradation one = many;
    one.consolidate();
    CHECK(one.size() == many.size());
    for (int q = 0; q < 500; ++q) {
        const double p[3] = {next() * 12 - 1, next() * 12 - 1, next() * 2 - 0.5};
        double scan = 2.0;
        for (const auto& s : sources)
            scan = std::min(scan, s[3] + 0.2 * std::sqrt((p[0] - s[0]) * (p[0] - s[0]) + (p[1] - s[1]) * (p[1] - s[1]) +
                                                         (p[2] - s[2]) * (p[2] - s[2])));
        CHECK(one.apply(p, 2.0) == many.apply(p, 2.0));
        CHECK(one.apply(p, 2.0) == Approx(scan).epsilon(1e-14));
    }
    // Adds after consolidating still count.
    const double fine[3] = {5, 5, 0.5};
    one.add(fine, 0.001);
    CHECK(one.apply(fine, 2.0) == 0.001);
}
