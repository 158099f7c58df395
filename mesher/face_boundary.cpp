#include "face_boundary.h"
#include "surface_eval.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace capmesh::mesher {

namespace {

// How far a loop fails to close in uv: the end of its last coedge minus its first node.
std::array<double, 2> closing_gap(const KernelView& k, const std::vector<int>& coedges, const std::vector<EdgeMesh>& edges,
                                  const BoundaryNode& first) {
    const auto ci = k.coedge(coedges.back());
    const EdgeMesh& em = edges[static_cast<size_t>(ci.edge)];
    const capmesh_pcurve_eval pc = k.pcurve_point(coedges.back(), ci.sense > 0 ? em.t.back() : em.t.front());
    return {pc.uv[0] - first.uv[0], pc.uv[1] - first.uv[1]};
}

// Joins two loops that are open by +period and -period in direction `dir`
// with a cut from loop a's first node to the nearest node of loop b.
std::vector<BoundaryNode> cut_and_join(const KernelView& k, int face, std::vector<BoundaryNode> a,
                                       std::vector<BoundaryNode> b, int dir, double gap_a, NodeTable& nodes,
                                       const UvSize& size) {
    const double period = std::abs(gap_a);
    const BoundaryNode A = a.front();
    // B: the node of b nearest to A in the periodic direction (modulo the period).
    size_t best = 0;
    double best_d = 1e300;
    for (size_t i = 0; i < b.size(); ++i) {
        double d = b[i].uv[dir] - A.uv[dir];
        d -= period * std::round(d / period);
        if (std::abs(d) < best_d) {
            best_d = std::abs(d);
            best = i;
        }
    }
    std::rotate(b.begin(), b.begin() + static_cast<long>(best), b.end());
    // A' closes loop a; shift b so that it starts next to A'.
    BoundaryNode A2 = A;
    A2.uv[dir] += gap_a;
    const double shift = period * std::round((A2.uv[dir] - b.front().uv[dir]) / period);
    for (auto& n : b) n.uv[dir] += shift;
    BoundaryNode B2 = b.front();
    B2.uv[dir] -= gap_a;  // b runs the other way round: it closes one period back
    // The cut A' -> b.front(): nodes on the straight uv segment, spaced by the size.
    auto segment_nodes = [&](const BoundaryNode& from, const BoundaryNode& to) {
        double length = 0;
        const int probes = 16;
        std::array<double, 3> prev{};
        for (int i = 0; i <= probes; ++i) {
            const double f = double(i) / probes;
            const double uv[2] = {from.uv[0] + f * (to.uv[0] - from.uv[0]), from.uv[1] + f * (to.uv[1] - from.uv[1])};
            const capmesh_surface_eval s = eval_surface(k, face, uv, 0);
            if (i > 0) length += std::sqrt(std::pow(s.p[0] - prev[0], 2) + std::pow(s.p[1] - prev[1], 2) + std::pow(s.p[2] - prev[2], 2));
            prev = {s.p[0], s.p[1], s.p[2]};
        }
        const double mid[2] = {0.5 * (from.uv[0] + to.uv[0]), 0.5 * (from.uv[1] + to.uv[1])};
        return std::max(1, static_cast<int>(std::lround(length / size(mid))));
    };
    const int pieces = segment_nodes(A2, b.front());
    std::vector<BoundaryNode> cut;  // interior nodes, from A' to b.front()
    for (int q = 1; q < pieces; ++q) {
        const double f = double(q) / pieces;
        BoundaryNode n{-1, {A2.uv[0] + f * (b.front().uv[0] - A2.uv[0]), A2.uv[1] + f * (b.front().uv[1] - A2.uv[1])}, -1, 0};
        const capmesh_surface_eval s = eval_surface(k, face, n.uv, 0);
        n.node = nodes.add({s.p[0], s.p[1], s.p[2]}, CAPMESH_FACE, face, 0);
        cut.push_back(n);
    }
    std::vector<BoundaryNode> joined = a;
    joined.push_back(A2);
    joined.insert(joined.end(), cut.begin(), cut.end());
    joined.insert(joined.end(), b.begin(), b.end());
    joined.push_back(B2);
    // Back along the cut, one period over: the same nodes, the other copy.
    for (auto it = cut.rbegin(); it != cut.rend(); ++it) {
        BoundaryNode n = *it;
        n.uv[dir] -= gap_a;
        joined.push_back(n);
    }
    return joined;
}

}  // namespace

FaceLoops unfold_face_loops(const KernelView& k, int face, const std::vector<EdgeMesh>& edges) {
    const capmesh_kernel& K = k.kernel();
    FaceLoops b;
    auto& gaps = b.gaps;
    for (int loop : k.adjacent(CAPMESH_FACE, face, CAPMESH_LOOP)) {
        const auto coedges = k.adjacent(CAPMESH_LOOP, loop, CAPMESH_COEDGE);
        std::vector<BoundaryNode> nodes;
        std::vector<size_t> degenerate_at;  // positions in `nodes` where a degenerate coedge starts
        for (int co : coedges) {
            const auto ci = k.coedge(co);
            const EdgeMesh& em = edges[static_cast<size_t>(ci.edge)];
            std::vector<size_t> order(em.t.size());
            for (size_t i = 0; i < order.size(); ++i) order[i] = ci.sense > 0 ? i : order.size() - 1 - i;
            if (em.degenerate) degenerate_at.push_back(nodes.size());
            for (size_t j = 0; j + 1 < order.size(); ++j) {  // the last node starts the next coedge
                const size_t i = order[j];
                capmesh_pcurve_eval pc{};
                if (!CAPMESH_SUCCEEDED(K.eval_pcurve(k.model(), co, em.t[i], 0, &pc)))
                    throw BoundaryError("face " + std::to_string(face) + ": the pcurve of coedge " +
                                        std::to_string(co) + " cannot be evaluated: " + K.last_error());
                nodes.push_back({em.nodes[i], {pc.uv[0], pc.uv[1]}, co, em.t[i]});
            }
        }
        // Degenerate edges: subdivide their uv segment like the rest of the loop.
        if (!degenerate_at.empty() && nodes.size() > 1) {
            double total = 0;
            for (size_t i = 0; i < nodes.size(); ++i) {
                const auto& a = nodes[i];
                const auto& c = nodes[(i + 1) % nodes.size()];
                total += std::hypot(c.uv[0] - a.uv[0], c.uv[1] - a.uv[1]);
            }
            const double spacing = total / static_cast<double>(nodes.size());
            std::vector<BoundaryNode> filled;
            size_t next_deg = 0;
            for (size_t i = 0; i < nodes.size(); ++i) {
                filled.push_back(nodes[i]);
                if (next_deg < degenerate_at.size() && degenerate_at[next_deg] == i) {
                    ++next_deg;
                    const BoundaryNode& a = nodes[i];
                    const BoundaryNode& c = nodes[(i + 1) % nodes.size()];
                    const double length = std::hypot(c.uv[0] - a.uv[0], c.uv[1] - a.uv[1]);
                    const int pieces = std::max(2, static_cast<int>(std::lround(length / std::max(spacing, 1e-300))));
                    const auto ci = k.coedge(a.coedge);
                    const EdgeMesh& em = edges[static_cast<size_t>(ci.edge)];
                    for (int q = 1; q < pieces; ++q) {
                        const double f = double(q) / pieces;
                        const double t = ci.sense > 0 ? em.t.front() + f * (em.t.back() - em.t.front())
                                                      : em.t.back() - f * (em.t.back() - em.t.front());
                        const capmesh_pcurve_eval pc = k.pcurve_point(a.coedge, t);
                        filled.push_back({a.node, {pc.uv[0], pc.uv[1]}, a.coedge, t});
                    }
                }
            }
            nodes = std::move(filled);
        }
        gaps.push_back(nodes.empty() ? std::array<double, 2>{0, 0} : closing_gap(k, coedges, edges, nodes.front()));
        b.loops.push_back(std::move(nodes));
    }
    return b;
}

FaceBoundary close_face_boundary(const KernelView& k, int face, const FaceLoops& unfolded, NodeTable& node_table,
                                 const UvSize& size) {
    FaceBoundary b{unfolded.loops};
    const auto& gaps = unfolded.gaps;
    // Loops that close only up to a period: cut the face.
    const auto fi = k.face(face);
    std::vector<size_t> open;
    int dir = -1;
    // A loop is open when it misses closing by a period; a gap of the order
    // of the tolerance (common in IGES) is not an opening.
    for (size_t l = 0; l < gaps.size(); ++l) {
        for (int d = 0; d < 2; ++d) {
            const bool periodic = d == 0 ? fi.periodic_u : fi.periodic_v;
            const double period = d == 0 ? fi.period_u : fi.period_v;
            if (periodic && period > 0 && std::abs(std::abs(gaps[l][static_cast<size_t>(d)]) - period) <= 1e-3 * period) {
                open.push_back(l);
                dir = d;
                break;
            }
        }
    }
    if (!open.empty()) {
        if (open.size() != 2 || dir < 0 ||
            gaps[open[0]][static_cast<size_t>(dir)] * gaps[open[1]][static_cast<size_t>(dir)] >= 0)
            throw BoundaryError("face " + std::to_string(face) + " is closed without a seam edge and " +
                                std::to_string(open.size()) +
                                " of its loops close only up to a period: only a band between two loops can be cut");
        auto joined = cut_and_join(k, face, b.loops[open[0]], b.loops[open[1]], dir,
                                   gaps[open[0]][static_cast<size_t>(dir)], node_table, size);
        b.loops.erase(b.loops.begin() + static_cast<long>(open[1]));
        b.loops[open[0]] = std::move(joined);
    }
    for (size_t l = 0; l < b.loops.size(); ++l)
        if (b.loops[l].size() < 3)
            throw BoundaryError("face " + std::to_string(face) + ": loop " + std::to_string(l) + " has only " +
                                std::to_string(b.loops[l].size()) + " boundary nodes");
    if (b.loops.empty()) throw BoundaryError("face " + std::to_string(face) + " has no loop");
    return b;
}

FaceBoundary unfold_face_boundary(const KernelView& k, int face, const std::vector<EdgeMesh>& edges, NodeTable& nodes,
                                  const UvSize& size) {
    return close_face_boundary(k, face, unfold_face_loops(k, face, edges), nodes, size);
}

}  // namespace capmesh::mesher
