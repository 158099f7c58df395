#include "advancing_front.h"

#include "check.h"
#include "front_state.h"
#include "mesh_checker.h"
#include "singular_layer_builder.h"

#include <algorithm>

namespace capmesh::mesher {

using front_detail::Front;
using front_detail::FrontEdge;

namespace {

// Each ridge chain becomes constrained edges whose two sides are both front
// edges, so the front builds every triangle on one flank. A point inside the
// layers (frozen), outside the face, on a constrained edge or within half a
// size of a vertex already there is left out, and its chain goes on after
// it. The chains' vertices are pinned. Returns the edges kept.
//
// On a face with a collapsed side the layers do not close (layering off, or
// it failed there) no ridge is kept: a ridge runs into such a side (a
// blade's leading edge into its tip), its mesh edges end where detection
// stops, a size or two from the singular point and as sharp as anywhere,
// and the front's fan at the point then has to close round that free end;
// on the paper's blade without layers it folded 1-2 triangles there.
std::vector<std::pair<int, int>> insert_ridges(Front& f, const std::vector<RidgeChain>& ridges) {
    std::vector<std::pair<int, int>> kept;
    if (ridges.empty()) return kept;
    int hint = 0;
    while (hint < f.fm.uv.vertex_count() && f.fm.uv.vertex_triangle(hint) == TriMesh::kNone) ++hint;
    if (hint == f.fm.uv.vertex_count()) return kept;
    for (const RidgeChain& chain : ridges) {
        std::vector<int> ids;
        for (const RidgePoint& p : chain) {
            const double h = face_point_size(f.k, f.sizes, f.gradation, f.fm.face, p.uv);
            bool crowded = false;
            f.grid.near(p.xyz, 0.5 * h, [&](int v) { crowded = crowded || norm(sub(f.p(v), p.xyz)) < 0.5 * h; });
            const int v = crowded ? -1 : f.insert_point(p.uv, p.xyz, !ids.empty() && ids.back() >= 0 ? ids.back() : hint);
            ids.push_back(v);
        }
        for (size_t i = 1; i < ids.size(); ++i) {
            const int a = ids[i - 1], b = ids[i];
            if (a < 0 || b < 0 || !f.fm.uv.recover_edge(a, b)) continue;
            f.push(a, b, 0);
            f.push(b, a, 0);
            kept.push_back({a, b});
        }
    }
    for (const auto& [a, b] : kept) f.fm.pinned.insert(f.fm.pinned.end(), {a, b});
    std::sort(f.fm.pinned.begin(), f.fm.pinned.end());
    f.fm.pinned.erase(std::unique(f.fm.pinned.begin(), f.fm.pinned.end()), f.fm.pinned.end());
    return kept;
}

}  // namespace

FrontStats advance_front(const KernelView& k, FaceMesh& fm, const SizeField& sizes, const Gradation& gradation,
                         FrontOrder order, const LayerOptions& layers, const std::function<std::vector<RidgeChain>()>& find_ridges,
                         bool check_every_step, const FrontWatch& watch) {
    Front f(k, fm, sizes, gradation);
    f.order = order;
    std::vector<std::pair<int, int>> boundary_edges;  // directed, interior on the left, collapsed ones too
    // The initial front: the face boundary, interior on the left of each edge.
    for (int t = 0; t < fm.uv.triangle_slots(); ++t) {
        if (!fm.uv.alive(t)) continue;
        const auto& x = fm.uv.tri(t);
        for (int i = 0; i < 3; ++i) {
            const int a = x.v[static_cast<size_t>((i + 1) % 3)], b = x.v[static_cast<size_t>((i + 2) % 3)];
            if (!fm.uv.constrained(a, b) || x.nb[static_cast<size_t>(i)] != TriMesh::kNone) continue;
            f.boundary.insert({std::min(a, b), std::max(a, b)});
            boundary_edges.push_back({a, b});
            // A degenerate boundary edge (one 3D point) needs no triangle of its own.
            if (f.dist(a, b) <= 0) continue;
            f.push(a, b, 0);
        }
    }
    for (int v = 0; v < fm.uv.vertex_count(); ++v)
        if (fm.uv.vertex_triangle(v) != TriMesh::kNone) f.grid.add(v, f.p(v));
    if (layers.enabled) f.stats.singular = build_singular_layers(f, boundary_edges, layers.max_layers);
    if (!f.stats.singular.empty()) f.reaim_bend = front_detail::kSingularFaceReaimBend;
    const bool unlayered_side = std::any_of(boundary_edges.begin(), boundary_edges.end(), [&](const std::pair<int, int>& e) {
        if (f.dist(e.first, e.second) > 0) return false;
        const P3 apex = f.p(e.first);
        return std::none_of(f.stats.singular.begin(), f.stats.singular.end(),
                            [&](const SingularLayers& s) { return s.layers > 0 && s.apex == apex; });
    });
    const auto ridge_edges = unlayered_side || !find_ridges ? std::vector<std::pair<int, int>>{} : insert_ridges(f, find_ridges());
    f.stats.ridge_edges = static_cast<int>(ridge_edges.size());
    auto check_now = [&](long step) {
        if (!check_every_step) return;
        const auto problems = check_mesh(fm.uv);
        CAPMESH_CHECK(problems.empty(), "the front's mesh is valid after step " + std::to_string(step) + ": " + problems.front());
    };
    check_now(0);
    // A guard against a front that never closes, not a budget: it grows with
    // the points the front places (a fixed cap from the boundary's vertex
    // count stopped fronts of 10^5 triangles half-way and left the rest to
    // the background mesh). Every step closes an edge or postpones one, at
    // most three times, and the points are kept apart by the size field.
    for (long iteration = 0; !f.queue.empty() && iteration < 20L * fm.uv.vertex_count() + 100000; ++iteration) {
        const FrontEdge fe = f.queue.top();
        f.queue.pop();
        if (!f.edges.count({fe.a, fe.b})) continue;  // already closed
        f.step(fe);
        check_now(iteration + 1);
        if (iteration % FrontWatch::kWatchSteps == 0) {
            if (watch.cancelled && watch.cancelled()) throw FrontCancelled();
            if (watch.triangles) watch.triangles(f.stats.triangles);
        }
    }
    for (int t = 0; t < fm.uv.triangle_slots(); ++t)
        if (fm.uv.alive(t) && !f.is_frozen(t)) ++f.stats.leftovers;
    // Only the face boundary and the ridges stay constrained; interior edges
    // are free for the optimizer. Rebuilt from the boundary rather than filtered: a list
    // of the interior edges, made when the front is at its largest, was the
    // face mesher's peak memory.
    fm.uv.clear_constrained();
    for (const auto& [a, b] : f.boundary) fm.uv.set_constrained(a, b);
    for (const auto& [a, b] : ridge_edges) fm.uv.set_constrained(a, b);
    return f.stats;
}

}  // namespace capmesh::mesher
