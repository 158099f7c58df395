#include "check.h"
#include "constrained_triangulation.h"
#include "mesh_checker.h"
#include "parametric_refinement.h"
#include "predicates.h"
#include "tri_mesh.h"

#include <catch2/catch.hpp>

#include <set>

#include <cmath>
#include <random>

using namespace capmesh::mesher;

namespace {

std::string problems_text(const TriMesh& m) {
    std::string text;
    for (const auto& p : check_mesh(m)) text += p + "\n";
    return text;
}

#define REQUIRE_VALID(m)                        \
    do {                                        \
        const std::string why = problems_text(m); \
        INFO(why);                              \
        REQUIRE(why.empty());                   \
    } while (false)

// A unit square boundary with n nodes per side, triangulated.
TriMesh square(int n, std::vector<int>* loop_out = nullptr) {
    TriMesh m;
    std::vector<int> loop;
    for (int s = 0; s < 4; ++s)
        for (int k = 0; k < n; ++k) {
            const double t = double(k) / n;
            const double uv[4][2] = {{t, 0}, {1, t}, {1 - t, 1}, {0, 1 - t}};
            loop.push_back(m.add_vertex(uv[s][0], uv[s][1]));
        }
    triangulate_domain(m, {loop});
    if (loop_out) *loop_out = loop;
    return m;
}

}  // namespace

TEST_CASE("triangulating a square: valid, with every boundary segment present", "[smoke][mesher]") {
    const TriMesh m = square(5);
    REQUIRE_VALID(m);
    CHECK(m.constrained_count() == 20);
    CHECK(m.triangle_count() == 18);  // 20 boundary nodes, no interior: 20 - 2
}

TEST_CASE("a square with a square hole, loops in either orientation", "[smoke][mesher]") {
    for (int flip = 0; flip < 2; ++flip) {
        TriMesh m;
        std::vector<int> outer, hole;
        const double o[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}}, h[4][2] = {{1, 1}, {1, 2}, {2, 2}, {2, 1}};
        for (auto& p : o) outer.push_back(m.add_vertex(p[0], p[1]));
        for (auto& p : h) hole.push_back(m.add_vertex(p[0], p[1]));
        if (flip) std::reverse(hole.begin(), hole.end());
        triangulate_domain(m, {outer, hole});
        REQUIRE_VALID(m);
        CHECK(m.triangle_count() == 8);
        // Nothing inside the hole.
        const double centre[2] = {1.5, 1.5};
        int where;
        CHECK(m.locate(centre, 0, &where) == TriMesh::kNone);
    }
}

TEST_CASE("random insertions in faces and on edges keep the mesh valid", "[smoke][mesher]") {
    TriMesh m = square(4);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> d(0.001, 0.999);
    int inserted = 0;
    for (int k = 0; k < 300; ++k) {
        const int v = m.add_vertex(d(rng), d(rng));
        if (m.insert(v)) ++inserted;
        if (k % 3 == 0) delaunay_swaps_around(m, v);
        REQUIRE_VALID(m);
    }
    CHECK(inserted == 300);
}

TEST_CASE("near-degenerate input: collinear points, points 1e-12 apart, points on edges", "[smoke][mesher]") {
    TriMesh m = square(4);
    // Collinear along the diagonal, then twins 1e-12 from each.
    for (int k = 1; k < 20; ++k) {
        const double t = k / 20.0;
        REQUIRE(m.insert(m.add_vertex(t, t)));
        REQUIRE_VALID(m);
        REQUIRE(m.insert(m.add_vertex(t + 1e-12, t)));
        REQUIRE_VALID(m);
        REQUIRE(m.insert(m.add_vertex(t, t + 1e-12)));
        REQUIRE_VALID(m);
    }
    // An exact duplicate is refused and changes nothing.
    const int count = m.triangle_count();
    CHECK_FALSE(m.insert(m.add_vertex(0.5, 0.5)));
    CHECK(m.triangle_count() == count);
    REQUIRE_VALID(m);
    // A point outside is refused.
    CHECK_FALSE(m.insert(m.add_vertex(1.5, 0.5)));
}

TEST_CASE("a segment crossed by a long fan is recovered, however many rounds of swaps it takes", "[smoke][mesher]") {
    // A strip 1e-4 wide and 17.5 long opening into a wide part whose
    // border, at the strip's top, is a row of 100 nodes graded out from the
    // strip: the strip's last segment is crossed by a fan joining the far
    // side's nodes to that row, which the swaps undo one edge a round (it
    // took 96 rounds, more than a fixed 64).
    TriMesh m;
    std::vector<int> loop;
    const double w = 1e-4, top = 17.4625, dv = 0.13;
    loop.push_back(m.add_vertex(0, 0));
    for (double v = 0; v < top - 1e-9; v += dv) loop.push_back(m.add_vertex(w, v));
    loop.push_back(m.add_vertex(w, top));
    double u = w, step = w / 2;
    for (int i = 0; i < 100; ++i, step *= 1.05) loop.push_back(m.add_vertex(u += step, top));
    loop.push_back(m.add_vertex(u, top + 1));
    loop.push_back(m.add_vertex(0, top + 1));
    for (double v = top + 1 - 1.3 * dv; v > 1e-9; v -= 1.3 * dv) loop.push_back(m.add_vertex(0, v));
    REQUIRE_NOTHROW(triangulate_domain(m, {loop}));
    REQUIRE_VALID(m);
    for (size_t i = 0; i < loop.size(); ++i) CHECK(m.constrained(loop[i], loop[(i + 1) % loop.size()]));
}

TEST_CASE("swaps, collapses and edge recovery keep the mesh valid", "[smoke][mesher]") {
    TriMesh m = square(6);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(0.01, 0.99);
    for (int k = 0; k < 150; ++k) REQUIRE(m.insert(m.add_vertex(d(rng), d(rng))));
    int swaps = 0, collapses = 0, recovered = 0;
    for (int k = 0; k < 400; ++k) {
        const int t = static_cast<int>(rng() % static_cast<unsigned>(m.triangle_slots()));
        if (!m.alive(t)) continue;
        const int i = static_cast<int>(rng() % 3);
        if (k % 2) swaps += m.swap(t, i);
        else collapses += m.collapse(t, i);
        REQUIRE_VALID(m);
    }
    for (int k = 0; k < 60; ++k) {
        const int a = static_cast<int>(rng() % static_cast<unsigned>(m.vertex_count()));
        const int b = static_cast<int>(rng() % static_cast<unsigned>(m.vertex_count()));
        if (a == b || m.vertex_triangle(a) == TriMesh::kNone || m.vertex_triangle(b) == TriMesh::kNone) continue;
        if (m.recover_edge(a, b)) {
            ++recovered;
            CHECK((m.find_edge(a, b) != TriMesh::kNone || m.find_edge(b, a) != TriMesh::kNone));
        }
        REQUIRE_VALID(m);
    }
    CHECK(swaps > 20);
    CHECK(collapses > 20);
    CHECK(recovered > 10);
}

TEST_CASE("boundary edges are never swapped or collapsed", "[smoke][mesher]") {
    std::vector<int> loop;
    TriMesh m = square(3, &loop);
    for (int t = 0; t < m.triangle_slots(); ++t)
        for (int i = 0; i < 3 && m.alive(t); ++i) {
            const auto& x = m.tri(t);
            if (m.constrained(x.v[static_cast<size_t>((i + 1) % 3)], x.v[static_cast<size_t>((i + 2) % 3)])) {
                CHECK_FALSE(m.swap(t, i));
                CHECK_FALSE(m.collapse(t, i));
            }
        }
    REQUIRE_VALID(m);
    CHECK(m.constrained_count() == loop.size());
}

TEST_CASE("the checker finds broken meshes, and checks can throw", "[smoke][mesher]") {
    TriMesh m;
    const int a = m.add_vertex(0, 0), b = m.add_vertex(1, 0), c = m.add_vertex(0, 1);
    m.add_triangle(a, c, b);  // clockwise
    m.build_adjacency();
    const auto problems = check_mesh(m, false);
    REQUIRE_FALSE(problems.empty());
    CHECK(problems[0] == "triangle 0 is not counter-clockwise in uv (inverted or flat)");
    m.set_constrained(a, 2);
    CHECK_FALSE(check_mesh(m, false).empty());

    auto broken_invariant = [] { CAPMESH_CHECK(1 + 1 == 3, "arithmetic"); };
    CHECK_THROWS_AS(broken_invariant(), CheckFailure);
    CHECK_THROWS_WITH(broken_invariant(), Catch::Contains("check failed: 1 + 1 == 3: arithmetic"));
}

TEST_CASE("the longest/shortest loop brings every interior edge into range", "[smoke][mesher]") {
    TriMesh m = square(10);  // boundary spacing 0.1
    const double h = 0.1;
    auto length = [&](const double* a, const double* b) { return std::hypot(a[0] - b[0], a[1] - b[1]) / h; };
    const RefinementStats s = refine_longest_shortest(m, length, 10000);
    REQUIRE_VALID(m);
    CHECK(s.splits > 50);
    double longest = 0;
    for (int t = 0; t < m.triangle_slots(); ++t) {
        if (!m.alive(t)) continue;
        const auto& x = m.tri(t);
        for (int i = 0; i < 3; ++i)
            longest = std::max(longest, length(m.uv(x.v[static_cast<size_t>((i + 1) % 3)]), m.uv(x.v[static_cast<size_t>((i + 2) % 3)])));
    }
    CHECK(longest <= std::sqrt(2.0) + 1e-9);
}

TEST_CASE("the edge key set agrees with std::set through inserts, erases and regrowth", "[smoke][mesher]") {
    EdgeKeySet keys;
    std::set<uint64_t> reference;
    uint64_t state = 12345;
    auto next = [&] {  // a small xorshift: ids below 2^31, as the mesh's are
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return state;
    };
    for (int round = 0; round < 200000; ++round) {
        const uint64_t lo = next() % 3000, hi = lo + 1 + next() % 3000;
        const uint64_t key = (lo << 32) | hi;
        if (next() % 3 == 0) {
            CHECK(keys.erase(key) == (reference.erase(key) == 1));
        } else {
            CHECK(keys.insert(key) == reference.insert(key).second);
        }
        if (round % 997 == 0) REQUIRE(keys.size() == reference.size());
    }
    REQUIRE(keys.size() == reference.size());
    std::set<uint64_t> listed;
    keys.for_each([&](uint64_t k) { listed.insert(k); });
    CHECK(listed == reference);
    for (uint64_t k : reference) CHECK(keys.contains(k));
    CHECK_FALSE(keys.contains((uint64_t{7} << 32) | 7));  // a vertex's "edge" with itself is never a key
}

TEST_CASE("find_edge turns around boundary and interior vertices as a search of every triangle does",
          "[smoke][mesher]") {
    TriMesh m = square(6);
    // Interior vertices with fans of many sizes.
    refine_longest_shortest(m, [](const double* a, const double* b) { return 9 * std::hypot(b[0] - a[0], b[1] - a[1]); },
                            400);
    REQUIRE_VALID(m);
    int checked = 0, present = 0;
    for (int a = 0; a < m.vertex_count(); ++a)
        for (int b = 0; b < m.vertex_count(); ++b) {
            if (a == b) continue;
            int expected = TriMesh::kNone, expected_index = -1;
            for (int t = 0; t < m.triangle_slots(); ++t)
                if (m.alive(t) && m.edge_index(t, a, b) >= 0) {
                    expected = t;
                    expected_index = m.edge_index(t, a, b);
                }
            int index = -1;
            const int t = m.find_edge(a, b, &index);
            ++checked;
            REQUIRE(t == expected);
            if (t != TriMesh::kNone) {
                ++present;
                CHECK(index == expected_index);
            }
        }
    CHECK(present == 3 * m.triangle_count());  // every half-edge found once
    CHECK(checked > 1000);
}

TEST_CASE("the ring of a vertex holds each triangle through it once, however many", "[smoke][mesher]") {
    // A quarter disc whose arc holds n nodes: no triangle of three arc
    // nodes has an empty circumcircle (the disc's centre is in it), so the
    // triangulation is the fan of n triangles at the centre, the valence of
    // a slender strip's end vertex in the boundary's triangulation.
    const int n = 20000;
    TriMesh m;
    std::vector<int> loop{m.add_vertex(0, 0)};
    for (int k = 0; k <= n; ++k) {
        const double a = 0.5 * M_PI * k / n;
        loop.push_back(m.add_vertex(std::cos(a), std::sin(a)));
    }
    triangulate_domain(m, {loop});
    REQUIRE_VALID(m);
    const std::vector<int> fan = m.ring(loop[0]);
    CHECK(fan.size() == static_cast<size_t>(n));
    std::vector<int> sorted = fan;
    std::sort(sorted.begin(), sorted.end());
    CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    for (int t : fan) {
        const auto& v = m.tri(t).v;
        CHECK(std::count(v.begin(), v.end(), loop[0]) == 1);
    }
    // Each node of the right side is in one or two of them.
    CHECK(m.ring(loop[1]).size() == 1);
    CHECK(m.ring(loop[2]).size() == 2);
    // A vertex inside a square: a closed fan, each triangle once.
    TriMesh s = square(4);
    const int c = s.add_vertex(0.5, 0.5);
    int where = -1;
    const int t = s.locate(s.uv(c), 0, &where);
    REQUIRE(t != TriMesh::kNone);
    REQUIRE((where < 0 ? s.insert_in_face(t, c) : s.insert_on_edge(t, where, c)));
    const std::vector<int> closed = s.ring(c);
    CHECK(closed.size() == static_cast<size_t>(where < 0 ? 3 : 4));
    std::vector<int> closed_sorted = closed;
    std::sort(closed_sorted.begin(), closed_sorted.end());
    CHECK(std::adjacent_find(closed_sorted.begin(), closed_sorted.end()) == closed_sorted.end());
}
