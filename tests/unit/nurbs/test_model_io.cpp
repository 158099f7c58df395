#include "nurbs_test_util.h"
#include "model_builder.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>

using namespace capmesh::nurbs;
using namespace capmesh::nurbs::test;
namespace fs = std::filesystem;

TEST_CASE("every bad model file gives its expected one-line error", "[smoke][nurbs]") {
    const fs::path dir = fs::path(CAPMESH_SOURCE_DIR) / "tests/data/bad_models";
    std::ifstream list(dir / "expected.tsv");
    REQUIRE(list);
    int cases = 0;
    for (std::string line; std::getline(list, line);) {
        const auto tab = line.find('\t');
        REQUIRE(tab != std::string::npos);
        const std::string file = line.substr(0, tab), expected = line.substr(tab + 1);
        const std::string path = (dir / file).string();
        INFO(file);
        try {
            read_model_file(path);
            FAIL("the model was accepted");
        } catch (const ModelError& e) {
            CHECK(std::string(e.what()) == path + ": " + expected);
            CHECK(std::string(e.what()).find('\n') == std::string::npos);
        }
        ++cases;
    }
    CHECK(cases >= 15);
}

TEST_CASE("a model written and read back is the same model", "[smoke][nurbs]") {
    for (const auto& info : primitive_catalog()) {
        const Model a = primitive(info.kind);
        const std::string text = write_model(a).dump();
        const Model b = read_model(text, info.kind);
        CHECK(write_model(b).dump() == text);
        CHECK(b.faces.size() == a.faces.size());
        CHECK(b.edges.size() == a.edges.size());
    }
}

namespace {
// Uses of each non-degenerate edge: 2 everywhere means the surface is closed.
std::map<int, int> edge_uses(const Model& m) {
    std::map<int, int> uses;
    for (const auto& c : m.coedges)
        if (!m.edges[static_cast<size_t>(c.edge)].degenerate) ++uses[c.edge];
    return uses;
}
size_t count_kind(const Model& m, Singularity::Kind kind) {
    size_t n = 0;
    for (const auto& f : m.faces)
        for (const auto& s : f.singularities) n += s.kind == kind;
    return n;
}
}  // namespace

TEST_CASE("closed primitives are watertight, with seams and poles where expected", "[smoke][nurbs]") {
    for (const char* kind : {"sphere", "torus"}) {
        const Model m = primitive(kind);
        INFO(kind);
        for (const auto& [edge, n] : edge_uses(m)) CHECK(n == 2);
        for (const auto& c : m.coedges)
            if (!m.edges[static_cast<size_t>(c.edge)].degenerate) CHECK(c.seam_partner >= 0);
    }
    const Model sphere = primitive("sphere");
    CHECK(count_kind(sphere, Singularity::kDegenerateEdge) == 2);
    CHECK(count_kind(sphere, Singularity::kCollapsedSide) == 2);
    CHECK(sphere.faces[0].closed_u);
    CHECK_FALSE(sphere.faces[0].closed_v);

    const Model torus = primitive("torus");
    CHECK(torus.faces[0].closed_u);
    CHECK(torus.faces[0].closed_v);
    CHECK(torus.vertices.size() == 1);
    CHECK(count_kind(torus, Singularity::kCollapsedSide) == 0);
}

TEST_CASE("singular primitives report their collapsed sides", "[smoke][nurbs]") {
    struct Expect {
        const char* kind;
        int side;
    };
    for (const Expect e : {Expect{"cone", 3}, Expect{"octant", 3}, Expect{"triangle", 0}, Expect{"blade", 3}}) {
        const Model m = primitive(e.kind);
        INFO(e.kind);
        REQUIRE(m.faces.size() == 1);
        const auto& s = m.faces[0].singularities;
        size_t sides = 0, degenerate = 0;
        for (const auto& x : s) {
            if (x.kind == Singularity::kCollapsedSide) {
                ++sides;
                CHECK(x.side == e.side);
                // The whole side maps to the reported point.
                for (double t : {0.0, 0.3, 1.0}) {
                    const Vec2 uv = x.uv + (x.uv_end - x.uv) * t;
                    CHECK(distance(m.faces[0].surface.point(uv[0], uv[1]), x.p) < 1e-12);
                }
            }
            degenerate += x.kind == Singularity::kDegenerateEdge;
        }
        CHECK(sides == 1);
        CHECK(degenerate == 1);
    }
    const Model blade = primitive("blade");
    CHECK(blade.faces[0].closed_u);  // wrapped over the trailing edge
    CHECK(blade.faces[0].sense == -1);
}

TEST_CASE("the fighter: one closed shell, the lifting surfaces cut into the fuselage, singular tips", "[smoke][nurbs]") {
    const Model m = primitive("fighter");
    CHECK(m.faces.size() == 13);
    CHECK(m.shells.size() == 1);
    // Every edge that is not degenerate is used twice: the model is closed.
    std::map<int, int> uses;
    for (const auto& c : m.coedges) {
        const Edge& e = m.edges[static_cast<size_t>(c.edge)];
        if (!e.degenerate) ++uses[c.edge];
    }
    size_t roots = 0;
    for (const auto& [edge, n] : uses) {
        CHECK(n == 2);
        const Edge& e = m.edges[static_cast<size_t>(edge)];
        if (e.name.find("_root") == std::string::npos) continue;
        ++roots;
        // A root is an intersection curve: on its lifting face and on the
        // fuselage's midbody, whose five holes it bounds.
        std::vector<std::string> faces;
        for (int c : e.coedges) faces.push_back(m.faces[static_cast<size_t>(m.coedges[static_cast<size_t>(c)].face)].name);
        CHECK(std::count(faces.begin(), faces.end(), "fuselage_mid") == 1);
        // The root lies on the midbody's cylinder.
        const double r = std::hypot(m.edge_point(edge, 0.37)[1], m.edge_point(edge, 0.37)[2]);
        CHECK(r == Approx(0.6).margin(1e-6));
    }
    CHECK(roots == 10);  // upper and lower root of 5 lifting surfaces
    for (const auto& f : m.faces)
        if (f.name == "fuselage_mid") CHECK(f.loops.size() == 6);  // the outer loop and five holes
    // 10 lifting faces collapse to their tips, and the fuselage has a nose and a tail pole.
    CHECK(count_kind(m, Singularity::kCollapsedSide) == 12);
    CHECK_THROWS_WITH(primitive("fighter", {{"length", 4}}), "the fighter's length must be 8 to 30 times its fuselage_radius");
}

TEST_CASE("primitive parameters are checked", "[smoke][nurbs]") {
    CHECK_THROWS_WITH(primitive("cone", {{"radius", -1}}), "parameter 'radius' of 'cone' must be positive");
    CHECK_THROWS_WITH(primitive("cone", {{"radios", 1}}), "'cone' has no parameter 'radios' (it has: radius, height)");
    CHECK_THROWS_WITH(primitive("dodecahedron"), Catch::StartsWith("unknown primitive 'dodecahedron'"));
    CHECK_THROWS_WITH(primitive("torus", {{"minor_radius", 2}}),
                      "parameter 'minor_radius' of 'torus' must be smaller than 'major_radius'");
}

TEST_CASE("every shipped example model loads", "[smoke][nurbs]") {
    size_t loaded = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(CAPMESH_SOURCE_DIR) / "examples/models")) {
        if (entry.path().extension() != ".json") continue;
        INFO(entry.path());
        const Model m = read_model_file(entry.path().string());
        CHECK_FALSE(m.faces.empty());
        ++loaded;
    }
    CHECK(loaded >= 10);
}

TEST_CASE("an interior block of coincident control points is reported as a collapsed point", "[smoke][nurbs]") {
    // A bicubic 5x5 patch over the unit square with poles (2,2), (2,3), (3,2), (3,3) pinched together.
    std::vector<Vec3> poles;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) {
            const bool pinched = (i == 2 || i == 3) && (j == 2 || j == 3);
            poles.push_back(pinched ? Vec3{{0.6, 0.6, 0.3}} : Vec3{{i / 4.0, j / 4.0, 0}});
        }
    NurbsSurface s(KnotVector(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, 5, false),
                   KnotVector(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, 5, false), poles);
    Model m;
    m.vertices = {{{{0, 0, 0}}, ""}};
    Face f;
    f.surface = s;
    m.faces.push_back(f);
    // No loops: only the singularity detection is exercised here.
    m.faces[0].singularities.clear();
    const auto problem = finalize_model(m);
    REQUIRE(problem);  // a face needs a loop...
    CHECK(problem->where == "/faces/0/loops");
    // ...so check the detection on a valid model built from the same surface.
    capmesh::nurbs::ModelBuilder b;
    b.patch_face(s, 1, "pinched");
    const Model pinched = b.finish();
    size_t points = 0;
    for (const auto& x : pinched.faces[0].singularities)
        if (x.kind == Singularity::kCollapsedPoint) {
            ++points;
            CHECK(distance(x.p, Vec3{{0.6, 0.6, 0.3}}) < 0.2);
            CHECK(x.uv[0] > 0.2);
            CHECK(x.uv[0] < 0.8);
        }
    CHECK(points == 1);
}
