// The quality around a singular point, from the mesh and the inversion flags
// measured once for the whole mesh.
#include "singular_quality.h"

#include <catch2/catch.hpp>

using namespace capmesh::host;

namespace {

// A fan of four right triangles around the origin, and one far away.
MeshData fan() {
    MeshData m;
    const double p[6][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {50, 50, 0}};
    for (int i = 0; i < 6; ++i) {
        capmesh_node n{};
        n.id = i;
        for (int c = 0; c < 3; ++c) n.p[c] = p[i][c];
        n.dim = CAPMESH_FACE;
        m.nodes.push_back(n);
    }
    const int64_t t[5][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {5, 1, 2}};
    for (const auto& c : t) m.triangles.push_back({{c[0], c[1], c[2]}, 0});
    return m;
}

}  // namespace

TEST_CASE("the triangles near a singular point and their inverted count come from the flags", "[smoke][host]") {
    const MeshData m = fan();
    // Triangles 1 and 4 flagged: only 1 has a node within the radius.
    const std::vector<char> inverted = {0, 1, 0, 0, 1};
    const NearSingularity n = measure_near(m, inverted, {0, 0, 0}, 1.0, 1.5);
    CHECK(n.triangles == 5);  // the far triangle has nodes 1 and 2 within the radius
    CHECK(n.inverted == 2);
    const NearSingularity close = measure_near(m, inverted, {0, 0, 0}, 1.0, 0.5);
    CHECK(close.triangles == 4);
    CHECK(close.inverted == 1);
    CHECK(close.min_angle_deg == Approx(45));
    // The nodes are 1 apart at the least: no pair closer than a quarter of h = 1.
    CHECK(close.closest_nodes == Approx(1));
    CHECK(close.close_pairs == 0);
}

TEST_CASE("the fan at a singular point: its angles there, their sum, and the rest apart", "[smoke][host]") {
    const MeshData m = fan();
    // Within 1.5: the four fan triangles (90 degrees each at the origin)
    // and the far one, which has no corner there.
    const NearSingularity n = measure_near(m, {0, 0, 0, 0, 0}, {0, 0, 0}, 1.0, 1.5);
    CHECK(n.apex_triangles == 4);
    CHECK(n.apex_angle_sum_deg == Approx(360));
    CHECK(n.apex_min_angle_deg == Approx(90));
    // The angles not at the origin: 45 in the fan, less in the far needle.
    CHECK(n.min_angle_away_deg == Approx(1.157).margin(0.01));
    CHECK(n.min_angle_away_deg == Approx(n.min_angle_deg));
    CHECK(n.gamma_mean_away < 0.05);  // the needle alone
    const NearSingularity close = measure_near(m, {0, 0, 0, 0, 0}, {0, 0, 0}, 1.0, 0.5);
    CHECK(close.min_angle_away_deg == Approx(45));
    CHECK(close.gamma_mean_away == 0);  // every triangle has a corner at the point
}

TEST_CASE("every singularity of a list gets its near quality, and the worst is returned", "[smoke][host]") {
    const MeshData m = fan();
    nlohmann::json list = nlohmann::json::array({{{"point", {0, 0, 0}}}, {{"point", {100, 100, 0}}}});
    const NearSingularity worst = add_near_quality(list, m, {0, 0, 0, 0, 0}, 0.1, 1e-9);
    CHECK(list[0]["near"]["triangles"] == 4);
    CHECK(list[1]["near"]["triangles"] == 0);
    CHECK(worst.triangles == 4);
    CHECK(worst.inverted == 0);
    CHECK(worst.places == 2);
}

TEST_CASE("entries at one point (a degenerate edge and its collapsed side) are one place, counted once", "[smoke][host]") {
    const MeshData m = fan();
    nlohmann::json list = nlohmann::json::array(
        {{{"point", {0, 0, 0}}, {"kind", "degenerate-edge"}}, {{"point", {0, 0, 1e-12}}, {"kind", "collapsed-side"}}});
    const NearSingularity worst = add_near_quality(list, m, {0, 1, 0, 0, 0}, 0.1, 1e-9);
    CHECK(worst.places == 1);
    CHECK(list[0]["place"] == 0);
    CHECK(list[1]["place"] == 0);
    CHECK(list[1]["near"] == list[0]["near"]);
    // Each triangle near the place counts once, not once per entry.
    CHECK(worst.triangles == 4);
    CHECK(worst.inverted == 1);
}
