#include "afront/afront.h"

#include "advancing_front.h"
#include "boundary_untangling.h"
#include "check.h"
#include "face_boundary.h"
#include "feature_size.h"
#include "initial_mesh.h"
#include "mesh_checker.h"
#include "model_optimizer.h"
#include "optimize_3d.h"
#include "geom/quality.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <thread>

namespace capmesh::mesher {

namespace {

// How a finished face mesh stands: its triangles against the surface by the
// host's test (at the closest point of their 3D middles), then its worst
// gamma. The front's and the optimizer's own check, which also compares the
// normals at the corners, disowns triangles the verdict accepts on a strip
// bent through a right angle within a triangle (a fillet or a blade skin a
// few triangles across): a face is built again only for what the verdict
// would call inverted.
struct FaceScore {
    int against = 0;
    double worst = 1;  // gamma
};

// `optimized` is what the optimizer found of the closest-point check on the
// mesh as it left it.
FaceScore score(const KernelView& k, const FaceMesh& m, const OptimizeStats& optimized) {
    auto fails_at_closest = [&](int t, const std::array<int, 3>& v) {
        if (optimized.closest_checked)
            return std::binary_search(optimized.against_at_closest.begin(), optimized.against_at_closest.end(), t);
        return !agrees_at_closest_point(k, m, v[0], v[1], v[2]);
    };
    auto same_node = [&](int u, int w) {
        return m.node[static_cast<size_t>(u)] >= 0 && m.node[static_cast<size_t>(u)] == m.node[static_cast<size_t>(w)];
    };
    FaceScore s;
    for (int t = 0; t < m.uv.triangle_slots(); ++t) {
        if (!m.uv.alive(t)) continue;
        const auto& x = m.uv.tri(t);
        if (same_node(x.v[0], x.v[1]) || same_node(x.v[1], x.v[2]) || same_node(x.v[0], x.v[2])) continue;
        s.worst = std::min(s.worst, gamma_quality(m.xyz[static_cast<size_t>(x.v[0])], m.xyz[static_cast<size_t>(x.v[1])],
                                                  m.xyz[static_cast<size_t>(x.v[2])]));
        s.against += fails_at_closest(t, x.v);
    }
    return s;
}

struct FaceOutput {
    FaceResult result;
    std::vector<std::array<double, 3>> new_points;  // interior nodes, face-local numbering
    std::vector<std::array<double, 2>> new_uv;
    std::vector<double> new_size;
    std::vector<std::array<int, 3>> triangles;      // >= 0: shared node id; < 0: -(1 + local index)
};

FaceOutput mesh_face(const KernelView& k, int face, const std::vector<EdgeMesh>& edges, const UnfoldedFaces& unfolded,
                     const NodeTable& shared,
                     const SizeField& sizes, const Gradation& gradation, int passes, bool front, FrontOrder order,
                     const LayerOptions& layers, bool find_ridges, const FrontWatch& watch) {
    FaceOutput out;
    out.result.face = face;
    const auto start = std::chrono::steady_clock::now();
    try {
        // Cut nodes go into a face-local copy of the table, then become interior nodes.
        for (int e : k.adjacent(CAPMESH_FACE, face, CAPMESH_EDGE))
            if (e >= 0 && static_cast<size_t>(e) < edges.size() && !edges[static_cast<size_t>(e)].error.empty())
                throw std::runtime_error("edge " + std::to_string(e) + ": " + edges[static_cast<size_t>(e)].error);
        if (face < 0 || static_cast<size_t>(face) >= unfolded.loops.size())
            throw std::runtime_error("face " + std::to_string(face) + " does not exist");
        const auto& loops = unfolded.loops[static_cast<size_t>(face)];
        if (!loops) throw std::runtime_error(unfolded.error[static_cast<size_t>(face)]);
        NodeTable local = shared;
        const size_t shared_count = local.p.size();
        const FaceBoundary boundary = close_face_boundary(
            k, face, *loops, local, [&](const double uv[2]) { return face_point_size(k, sizes, gradation, face, uv); });
        // The face's policy is made from what is known before building
        // (paper §3.2 and §4.2): the front, in layers from the boundary (or
        // the order asked for), inside the triangulation of the boundary, with
        // the semi-structured layers at every collapsed side the detection
        // finds; then the optimizer. One build. The exception: a finished
        // front mesh with triangles against the surface (folded where the
        // front's own check, at the triangles' 3D middles, could not see it)
        // is built again from the refined parametric mesh, and the face keeps
        // the one with fewer such triangles, then the better worst element.
        // The face's result says so (`rebuilt`) and why.
        std::vector<SingularLayers> singular;
        int ridge_edges = 0;
        std::function<std::vector<RidgeChain>()> ridges;
        if (find_ridges)
            ridges = [&] { return find_surface_ridges(k, face, [&](const double uv[2]) { return face_point_size(k, sizes, gradation, face, uv); }); };
        struct Built {
            FaceMesh m;
            OptimizeStats optimized;
            FaceScore strict_score(const KernelView& kv) const { return score(kv, m, optimized); }
        };
        auto build = [&](bool use_front, FrontOrder how) {
            Built b{initial_face_mesh(k, face, boundary, local, sizes, gradation, !use_front), {}};
            if (use_front) {
                const FrontStats stats = advance_front(k, b.m, sizes, gradation, how, layers, ridges, false, watch);
                singular = stats.singular;
                ridge_edges = stats.ridge_edges;
            }
            b.optimized = optimize_face_mesh(k, b.m, passes);
            return b;
        };
        Built best = build(front, order);
        if (front) {
            const FaceScore a = best.strict_score(k);
            if (a.against > 0) {
                Built alt = build(false, order);
                const FaceScore b = alt.strict_score(k);
                const bool refined_better = b.against < a.against || (b.against == a.against && b.worst > a.worst);
                out.result.rebuilt = "the front's mesh had " + std::to_string(a.against) +
                                     " triangle(s) against the surface; the refined parametric mesh has " +
                                     std::to_string(b.against) + "; kept the " + (refined_better ? "refined mesh" : "front's");
                if (refined_better) {
                    best = std::move(alt);
                    for (auto& s : singular) s.layers = 0;  // the refined mesh has none
                    ridge_edges = 0;
                }
            }
        }
        FaceMesh& fm = best.m;
        out.result.singular = singular;
        out.result.ridge_edges = ridge_edges;
        const auto problems = check_mesh(fm.uv);
        CAPMESH_CHECK(problems.empty(), "the face's parametric mesh is valid: " + problems.front());
        // Interior vertices and cut nodes become face nodes, numbered locally;
        // the two uv copies of a cut node share one.
        std::vector<int> local_of(static_cast<size_t>(fm.uv.vertex_count()), 0);
        std::vector<int> by_cut_node(local.p.size() - shared_count, 0);
        for (int v = 0; v < fm.uv.vertex_count(); ++v) {
            const int node = fm.node[static_cast<size_t>(v)];
            if (fm.uv.vertex_triangle(v) == TriMesh::kNone) continue;  // collapsed away, or a box corner
            if (node >= 0 && static_cast<size_t>(node) < shared_count) {
                local_of[static_cast<size_t>(v)] = node;
                continue;
            }
            if (node >= 0) {
                int& first = by_cut_node[static_cast<size_t>(node) - shared_count];
                if (first != 0) {
                    local_of[static_cast<size_t>(v)] = first;
                    continue;
                }
                first = -1 - static_cast<int>(out.new_points.size());
            }
            local_of[static_cast<size_t>(v)] = -1 - static_cast<int>(out.new_points.size());
            out.new_points.push_back(node >= 0 ? local.p[static_cast<size_t>(node)] : fm.xyz[static_cast<size_t>(v)]);
            out.new_uv.push_back({fm.uv.uv(v)[0], fm.uv.uv(v)[1]});
            out.new_size.push_back(face_point_size(k, sizes, gradation, face, fm.uv.uv(v)));
        }
        const int sense = k.face(face).sense;
        for (int t = 0; t < fm.uv.triangle_slots(); ++t) {
            if (!fm.uv.alive(t)) continue;
            const auto& x = fm.uv.tri(t);
            std::array<int, 3> tri = {local_of[static_cast<size_t>(x.v[0])], local_of[static_cast<size_t>(x.v[1])],
                                      local_of[static_cast<size_t>(x.v[2])]};
            if (sense < 0) std::swap(tri[1], tri[2]);  // counter-clockwise seen from the outward normal
            // A triangle on a degenerate edge has two uv copies of the pole
            // node: it has no area in 3D and is not part of the surface mesh.
            if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
            out.triangles.push_back(tri);
        }
        out.result.ok = true;
        out.result.triangles = static_cast<int>(out.triangles.size());
    } catch (const std::exception& e) {
        out.result.error = e.what();
        out.triangles.clear();
        out.new_points.clear();
    }
    out.result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace

SurfaceMesh mesh_surface(const KernelView& k, const MeshOptions& o, const MeshCallbacks& cb) {
    const auto info = k.info();
    const double diag = std::sqrt(std::pow(info.bbox[3] - info.bbox[0], 2) + std::pow(info.bbox[4] - info.bbox[1], 2) +
                                  std::pow(info.bbox[5] - info.bbox[2], 2));
    const SizeField sizes(o.sizes, diag);
    Gradation gradation(o.sizes.gradation, sizes.h());
    SurfaceMesh out;
    out.h = sizes.h();
    if (cb.progress) cb.progress(0.0, "meshing edges");
    const auto corners = measure_corners(k, sizes.h());  // one measure, for the feature sizes and the edges
    add_feature_sizes(k, sizes, gradation, corners);
    gradation.consolidate();  // the edges' sampling only queries it
    auto edges = discretize_edges(k, sizes, gradation, out.nodes, corners, o.threads);
    const UnfoldedFaces unfolded = untangle_face_boundaries(k, edges, out.nodes, gradation, sizes.h_min());
    gradation.consolidate();  // the faces only query it
    for (size_t e = 0; e < edges.size(); ++e)
        for (size_t i = 0; i + 1 < edges[e].nodes.size(); ++i) {
            if (edges[e].degenerate || !edges[e].error.empty()) break;
            out.segments.push_back({edges[e].nodes[i], edges[e].nodes[i + 1]});
            out.segment_edge.push_back(static_cast<int>(e));
        }

    std::vector<int> faces = o.faces;
    if (faces.empty())
        for (int f = 0; f < k.count(CAPMESH_FACE); ++f) faces.push_back(f);
    std::vector<FaceOutput> results(faces.size());
    // The threads take the faces largest first, so that no large face is
    // left to one thread at the end (the longest processing time rule). A
    // face's size is guessed from its boundary: the square of its edges'
    // node count. The results go back in face order below.
    std::vector<size_t> by_size(faces.size());
    std::vector<double> guess(faces.size(), 0);
    {
        for (size_t i = 0; i < faces.size(); ++i) {
            double boundary = 0;
            for (int e : k.adjacent(CAPMESH_FACE, faces[i], CAPMESH_EDGE))
                if (e >= 0 && static_cast<size_t>(e) < edges.size()) boundary += static_cast<double>(edges[static_cast<size_t>(e)].nodes.size());
            guess[i] = boundary * boundary;
        }
        for (size_t i = 0; i < by_size.size(); ++i) by_size[i] = i;
        std::stable_sort(by_size.begin(), by_size.end(), [&](size_t a, size_t b) { return guess[a] > guess[b]; });
    }
    // Progress: each face weighs its guessed size; a face being built counts
    // for the share of its triangles the front has built, against a disk's
    // count for its boundary (about n^2 / (sqrt(3) pi) for n boundary nodes),
    // held under 99 % until the face is done.
    std::atomic<size_t> next{0};
    std::mutex progress_mutex;
    double total_weight = 0, reached = 0;  // reached: the finished faces' weight plus the running faces' shares
    for (double g : guess) total_weight += std::max(g, 1.0);
    std::vector<double> running(faces.size(), 0);
    auto report = [&] { cb.progress(0.05 + 0.95 * std::min(1.0, reached / total_weight), "meshing faces"); };  // under progress_mutex
    auto worker = [&] {
        for (size_t n = next++; n < faces.size(); n = next++) {
            const size_t i = by_size[n];
            if (cb.cancelled && cb.cancelled()) return;
            const double weight = std::max(guess[i], 1.0);
            FrontWatch watch;
            watch.cancelled = cb.cancelled;
            if (cb.progress)
                watch.triangles = [&, i, weight](int built) {
                    const double expected = std::max(1.0, guess[i] / (std::sqrt(3.0) * M_PI));
                    std::lock_guard<std::mutex> lock(progress_mutex);
                    const double share = weight * std::min(0.99, built / expected);
                    reached += share - running[i];
                    running[i] = share;
                    report();
                };
            results[i] = mesh_face(k, faces[i], edges, unfolded, out.nodes, sizes, gradation, o.optimize_passes, o.advancing_front,
                                   o.front_order, o.layers, o.ridges, watch);
            if (cb.progress) {
                std::lock_guard<std::mutex> lock(progress_mutex);
                reached += weight - running[i];
                running[i] = 0;
                report();
            }
        }
    };
    const bool parallel = o.threads > 1 && k.kernel().thread_safety == CAPMESH_THREAD_CONCURRENT_QUERIES;
    if (parallel) {
        std::vector<std::thread> pool;
        for (int t = 0; t < std::min<int>(o.threads, static_cast<int>(faces.size())); ++t) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
    } else {
        worker();
    }
    if (cb.cancelled && cb.cancelled()) return out;  // the caller says so; what is half-built is dropped
    // Merge in face order, so the numbering does not depend on the threads.
    out.node_uv.assign(out.nodes.p.size() * 2, 0.0);
    for (size_t n = 0; n < out.nodes.p.size(); ++n) out.node_uv[2 * n] = out.nodes.param[n];
    // Edge nodes carry their edge's size; a vertex the smallest of its edges'.
    out.node_size.assign(out.nodes.p.size(), 0.0);
    for (const EdgeMesh& e : edges)
        for (size_t i = 0; i < e.nodes.size(); ++i) {
            double& s = out.node_size[static_cast<size_t>(e.nodes[i])];
            s = s > 0 ? std::min(s, e.target[i]) : e.target[i];
        }
    for (double& s : out.node_size)
        if (!(s > 0)) s = sizes.h();
    for (size_t i = 0; i < faces.size(); ++i) {
        FaceOutput& r = results[i];
        r.result.face = faces[i];
        const int base = static_cast<int>(out.nodes.p.size());
        for (size_t j = 0; j < r.new_points.size(); ++j) {
            out.nodes.add(r.new_points[j], CAPMESH_FACE, faces[i], 0);
            out.node_uv.push_back(r.new_uv[j][0]);
            out.node_uv.push_back(r.new_uv[j][1]);
            out.node_size.push_back(r.new_size[j]);
        }
        for (auto tri : r.triangles) {
            for (int& v : tri)
                if (v < 0) v = base + (-1 - v);
            out.triangles.push_back(tri);
            out.triangle_face.push_back(faces[i]);
        }
        out.faces.push_back(r.result);
    }
    optimize_model(k, edges, out, {.slide_edges = o.slide_edge_nodes && o.optimize_passes > 0});
    if (cb.progress) cb.progress(1.0, "done");
    return out;
}

}  // namespace capmesh::mesher
