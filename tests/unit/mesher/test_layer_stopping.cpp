// What ends the layers around a singular point: a stripe folding on itself
// within the size (a thin tip) and the mean size along a stripe.
#include "singular_layers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace capmesh::mesher;
using namespace capmesh::geom;

namespace {

LayerPoint at(double x, double y, double z = 0) {
    LayerPoint p;
    p.xyz = P3{x, y, z};
    p.uv[0] = x;
    p.uv[1] = y;
    return p;
}

// n + 1 points on an arc of radius r over `sweep` radians; a full turn ends
// where it starts, as a stripe around a cone's apex does.
std::vector<LayerPoint> arc(double r, double sweep, int n) {
    std::vector<LayerPoint> s;
    for (int i = 0; i <= n; ++i) {
        const double t = sweep * i / n;
        s.push_back(at(r * std::cos(t), r * std::sin(t)));
    }
    if (std::abs(sweep - 2 * M_PI) < 1e-12) s.back() = s.front();
    return s;
}

// A thin lens around a pointed tip: from the trailing edge (x = chord) along
// the upper side to the leading edge (x = 0) and back along the lower side.
std::vector<LayerPoint> thin_section(double chord, double thickness, int n) {
    std::vector<LayerPoint> s;
    for (int i = 0; i <= 2 * n; ++i) {
        const double x = chord * std::abs(double(n - i)) / n;
        const double half = 0.5 * thickness * std::sin(M_PI * x / chord);
        s.push_back(at(x, i < n ? half : -half, 0.001 * i));
    }
    return s;
}

}  // namespace

TEST_CASE("a circle of any radius never folds, open or closed", "[smoke][mesher]") {
    for (double r : {0.01, 0.5, 1.0, 10.0}) {
        CHECK_FALSE(stripe_folds_within(arc(r, 2 * M_PI, 12), 100 * r));
        CHECK_FALSE(stripe_folds_within(arc(r, M_PI / 2, 6), 100 * r));
        CHECK_FALSE(stripe_folds_within(arc(r, M_PI, 9), 100 * r));
    }
}

TEST_CASE("a thin section folds while it is thinner than the size", "[smoke][mesher]") {
    const auto stripe = thin_section(1.0, 0.05, 8);
    CHECK(stripe_folds_within(stripe, 0.1));       // 0.05 thick, size 0.1: elements would span it
    CHECK_FALSE(stripe_folds_within(stripe, 0.01));  // size under the thickness: the front sees both sides
    // A straight stripe, and one of two points, never fold.
    CHECK_FALSE(stripe_folds_within({at(0, 0), at(1, 0), at(2, 0), at(3, 0)}, 10));
    CHECK_FALSE(stripe_folds_within({at(0, 0), at(1, 0)}, 10));
}

TEST_CASE("the size of a stripe is the mean of the size at its points", "[smoke][mesher]") {
    StripeRequest request;
    request.size = [](const double uv[2]) { return 1 + uv[0]; };
    CHECK(stripe_mean_size(request, {at(0, 0), at(1, 0), at(2, 5)}) == Approx(2));
    CHECK(stripe_mean_size(request, {}) == 0);
}
