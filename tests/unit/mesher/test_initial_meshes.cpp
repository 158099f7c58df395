// Issue-level checks of everything before the advancing front, on every file
// of the shared corpus and every NURBS primitive: shared boundary nodes,
// edge segments in band, and initial parametric meshes valid in uv.
#include "edge_discretization.h"
#include "face_boundary.h"
#include "host_services.h"
#include "initial_mesh.h"
#include "mesh_checker.h"
#include "model_loader.h"
#include "plugin_registry.h"

#include "shared_corpus.h"
#include "static_nurbs.h"
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

using namespace capmesh;
using namespace capmesh::mesher;
using namespace capmesh::geom;
namespace fs = std::filesystem;

namespace {

// The .json models in `dir`, or its CAD files.
std::vector<fs::path> models_in(const fs::path& dir, bool cad) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        if (cad ? (ext == ".brep" || ext == ".stp" || ext == ".step" || ext == ".igs" || ext == ".iges") : ext == ".json")
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

double diagonal(const KernelView& k) {
    const auto info = k.info();
    return std::sqrt(std::pow(info.bbox[3] - info.bbox[0], 2) + std::pow(info.bbox[4] - info.bbox[1], 2) +
                     std::pow(info.bbox[5] - info.bbox[2], 2));
}

// Segments in the size band, boundary nodes on the surface and shared by
// the faces, and a valid initial mesh of every face.
template <class Load>
void check_initial_meshes(const std::vector<fs::path>& files, Load load) {
    for (const fs::path& file : files) {
        const auto start = std::chrono::steady_clock::now();
        auto model = load(file);
        const KernelView k(model->k(), model->model());
        const double diag = diagonal(k);
        const SizeField sizes(SizeOptions{}, diag);
        Gradation gradation(0, sizes.h());
        NodeTable nodes;
        const auto edges = discretize_edges(k, sizes, gradation, nodes, measure_corners(k, sizes.h()));

        // Segment lengths against the local target size.
        size_t segments = 0, in_band = 0, short_edges = 0;
        for (int e = 0; e < k.count(CAPMESH_EDGE); ++e) {
            const EdgeMesh& em = edges[static_cast<size_t>(e)];
            if (em.degenerate) continue;
            double total = 0;
            std::vector<double> lengths, targets;
            for (size_t i = 0; i + 1 < em.nodes.size(); ++i) {
                const auto& a = nodes.p[static_cast<size_t>(em.nodes[i])];
                const auto& b = nodes.p[static_cast<size_t>(em.nodes[i + 1])];
                const double l = std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
                lengths.push_back(l);
                // The size the edge aimed at: the point size, graded along the edge.
                targets.push_back(std::min(edge_point_size(k, sizes, e, 0.5 * (em.t[i] + em.t[i + 1])),
                                           0.5 * (em.target[i] + em.target[i + 1])));
                total += l;
            }
            // Exempt: an edge shorter than h (one segment), and an edge that had
            // to take more segments than its size asks for (closed, or in a
            // loop that needed 3 nodes).
            if ((em.nodes.size() == 2 && total < targets[0]) || em.forced) {
                ++short_edges;
                continue;
            }
            for (size_t i = 0; i < lengths.size(); ++i) {
                // Into a sharp wedge the size jumps by design: the apex
                // segment keeps the apex's size, the next follows the width.
                if ((em.wedge_apex[0] && i < 2) || (em.wedge_apex[1] && i + 2 >= lengths.size())) continue;
                // Out of a cusp the first segment reaches past the size by design.
                if ((em.cusp_reach[0] && i == 0) || (em.cusp_reach[1] && i + 1 == lengths.size())) continue;
                ++segments;
                const double r = lengths[i] / targets[i];
                const bool ok = r >= 1 / std::sqrt(2.0) * 0.97 && r <= std::sqrt(2.0) * 1.03;
                in_band += ok;
                if (!ok) UNSCOPED_INFO("edge " << e << " segment " << i << " of " << lengths.size() << ": length " << lengths[i] << ", target " << targets[i]);
            }
        }
        INFO(file.filename().string() << ": " << in_band << " of " << segments << " segments in band");
        CHECK(in_band >= segments * 0.97);

        // Faces: shared nodes, pcurves landing on the nodes, valid initial meshes.
        size_t faces_ok = 0, triangles = 0;
        for (int f = 0; f < k.count(CAPMESH_FACE); ++f) {
            INFO(file.filename().string() << " face " << f);
            const FaceBoundary b = unfold_face_boundary(
                k, f, edges, nodes, [&](const double uv[2]) { return face_point_size(k, sizes, gradation, f, uv); });
            std::set<int> used;
            for (const auto& loop : b.loops)
                for (const auto& n : loop) {
                    used.insert(n.node);
                    capmesh_surface_eval s{};
                    model->k().eval_face(model->model(), f, n.uv, 0, &s);
                    const auto& p = nodes.p[static_cast<size_t>(n.node)];
                    double tol = 0;
                    model->k().tolerance(model->model(), {CAPMESH_FACE, f}, &tol);
                    tol = std::max(tol, k.info().tolerance);  // vertices and edges may be looser than faces
                    const double gap = std::sqrt(std::pow(s.p[0] - p[0], 2) + std::pow(s.p[1] - p[1], 2) + std::pow(s.p[2] - p[2], 2));
                    CHECK(gap <= 10 * tol + 1e-6 * diag);
                }
            // Every interior node of every edge of the face is on its boundary: the faces share them.
            for (int co : k.adjacent(CAPMESH_FACE, f, CAPMESH_COEDGE)) {
                const EdgeMesh& em = edges[static_cast<size_t>(k.coedge(co).edge)];
                for (size_t i = 1; i + 1 < em.nodes.size(); ++i) CHECK(used.count(em.nodes[i]) == 1);
            }
            const FaceMesh fm = initial_face_mesh(k, f, b, nodes, sizes, gradation);
            const auto problems = check_mesh(fm.uv);
            INFO((problems.empty() ? std::string("valid") : problems.front()));
            CHECK(problems.empty());
            faces_ok += problems.empty();
            triangles += static_cast<size_t>(fm.uv.triangle_count());
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        WARN(file.filename().string() << ": " << k.count(CAPMESH_FACE) << " faces, " << faces_ok << " valid initial meshes, "
                                      << triangles << " triangles, " << segments << " edge segments (" << in_band
                                      << " in band, " << short_edges << " short edges), " << seconds << " s");
    }
}

}  // namespace

TEST_CASE("edges, boundaries and initial meshes of every NURBS example, at h = diagonal / 50", "[mesher]") {
    check_initial_meshes(models_in(fs::path(CAPMESH_SOURCE_DIR) / "examples/models", false), test::load_nurbs);
}

TEST_CASE("edges, boundaries and initial meshes of every corpus file, at h = diagonal / 50", "[mesher][corpus]") {
    CAPMESH_SKIP_WITHOUT_CORPUS();
    host::HostServices services;
    host::PluginRegistry registry(services.table());
    registry.load_directory(CAPMESH_BUNDLED_PLUGIN_DIR);
    check_initial_meshes(models_in(capmesh::test::shared_geometry(), true),
                         [&](const fs::path& file) { return host::load_model(registry, file.string(), "", ""); });
}

#include "model_builder.h"
#include "model_io.h"

#include <nlohmann/json.hpp>

TEST_CASE("a periodic face without a seam edge is cut into one loop", "[smoke][mesher]") {
    using namespace capmesh::nurbs;
    // A tube periodic in u (uniform cubic, 8 poles wrapped by 3), between two circles.
    std::vector<Vec3> ring;
    for (int i = 0; i < 8; ++i) ring.push_back({{std::cos(i * M_PI / 4), std::sin(i * M_PI / 4), 0}});
    for (int i = 0; i < 3; ++i) ring.push_back(ring[static_cast<size_t>(i)]);
    std::vector<double> uk;
    for (int i = 0; i < 15; ++i) uk.push_back(i - 3.0);  // domain [0, 8]
    const KnotVector ku(3, uk, 11, true), kv(1, {0, 0, 1, 1}, 2, false);
    std::vector<Vec3> poles;
    for (const auto& p : ring) {
        poles.push_back(p);
        poles.push_back(p + Vec3{{0, 0, 1}});
    }
    const NurbsSurface tube(ku, kv, poles);
    auto lifted = [&](double z) {
        std::vector<Vec3> r = ring;
        for (auto& p : r) p[2] = z;
        return Curve3(ku, r);
    };
    ModelBuilder b;
    const int bottom = b.edge(lifted(0), "bottom"), top = b.edge(lifted(1), "top");
    auto line = [&](double v0, double v1) { return line_pcurve({{0, v0}}, {{8, v1}}, 0, 8); };
    b.face(tube, 1, {{{bottom, 1, line(0, 0)}}, {{top, -1, line(1, 1)}}}, "band");
    const std::string text = write_model(b.finish()).dump();

    const capmesh_kernel* kernel = capmesh::nurbs::nurbs_kernel();
    capmesh_model* m = nullptr;
    REQUIRE(kernel->load_memory(text.data(), text.size(), "band", nullptr, &m) == CAPMESH_OK);
    const KernelView k(*kernel, m);
    REQUIRE(k.face(0).periodic_u);
    CHECK(k.count(CAPMESH_EDGE) == 2);  // no seam edge

    SizeOptions options;
    options.h = 0.2;
    const SizeField sizes(options, 3);
    Gradation gradation(0, 0.2);
    NodeTable nodes;
    const auto edges = discretize_edges(k, sizes, gradation, nodes, measure_corners(k, sizes.h()));
    const size_t edge_nodes = nodes.p.size();
    const FaceBoundary fb =
        unfold_face_boundary(k, 0, edges, nodes, [&](const double uv[2]) { return face_point_size(k, sizes, gradation, 0, uv); });
    REQUIRE(fb.loops.size() == 1);
    // The cut's nodes are new face nodes, each on the boundary twice, one period apart in u.
    REQUIRE(nodes.p.size() > edge_nodes);
    for (size_t id = edge_nodes; id < nodes.p.size(); ++id) {
        std::vector<double> us;
        for (const auto& n : fb.loops[0])
            if (n.node == static_cast<int>(id)) us.push_back(n.uv[0]);
        REQUIRE(us.size() == 2);
        CHECK(std::abs(us[0] - us[1]) == Approx(8.0));
        CHECK(nodes.dim[id] == CAPMESH_FACE);
    }
    const FaceMesh fm = initial_face_mesh(k, 0, fb, nodes, sizes, gradation);
    const auto problems = check_mesh(fm.uv);
    INFO((problems.empty() ? "" : problems.front()));
    CHECK(problems.empty());
    CHECK(fm.uv.triangle_count() > 100);
    kernel->release_model(m);
}
