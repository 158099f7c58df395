#include "face_boundary.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace capmesh::mesher {

FaceBoundary unfold_face_boundary(const KernelView& k, int face, const std::vector<EdgeMesh>& edges) {
    const capmesh_kernel& K = k.kernel();
    FaceBoundary b;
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
                        capmesh_pcurve_eval pc{};
                        K.eval_pcurve(k.model(), a.coedge, t, 0, &pc);
                        filled.push_back({a.node, {pc.uv[0], pc.uv[1]}, a.coedge, t});
                    }
                }
            }
            nodes = std::move(filled);
        }
        if (nodes.size() < 3)
            throw BoundaryError("face " + std::to_string(face) + ": loop " + std::to_string(loop) + " has only " +
                                std::to_string(nodes.size()) + " boundary nodes");
        b.loops.push_back(std::move(nodes));
    }
    if (b.loops.empty()) throw BoundaryError("face " + std::to_string(face) + " has no loop");
    return b;
}

}  // namespace capmesh::mesher
