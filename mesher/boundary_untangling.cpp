#include "boundary_untangling.h"

#include "face_boundary.h"
#include "predicates.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace capmesh::mesher {

namespace {

// Each round halves the crossing chords; a crossing left after this many is
// not a chord's (two curves that really cross, or touch, in the face's
// plane) and is left to the face's own triangulation to report.
constexpr int kUntangleRounds = 6;

struct Chord {
    const BoundaryNode* a;
    const BoundaryNode* b;
    size_t loop, index;  // index of `a` in its loop
    double u_min, u_max;
};

// Proper crossings only: the two chords' ends strictly on both sides of each
// other. Chords that share a node (in uv: a loop's neighbours, or the two
// copies of a seam node are not the same point) touch, and do not count.
bool cross(const Chord& p, const Chord& q) {
    const int a = orient2d(p.a->uv, p.b->uv, q.a->uv), b = orient2d(p.a->uv, p.b->uv, q.b->uv);
    if (a == 0 || b == 0 || a == b) return false;
    const int c = orient2d(q.a->uv, q.b->uv, p.a->uv), d = orient2d(q.a->uv, q.b->uv, p.b->uv);
    return c != 0 && d != 0 && c != d;
}

// The chords of a face's boundary that cross another one, as (edge, index
// of the segment's first node in the edge's mesh).
std::set<std::pair<int, size_t>> crossing_chords(const KernelView& k, const FaceBoundary& boundary,
                                                 const std::vector<EdgeMesh>& edges) {
    std::vector<Chord> chords;
    for (size_t l = 0; l < boundary.loops.size(); ++l) {
        const auto& loop = boundary.loops[l];
        for (size_t i = 0; i < loop.size(); ++i) {
            const BoundaryNode& a = loop[i];
            const BoundaryNode& b = loop[(i + 1) % loop.size()];
            chords.push_back({&a, &b, l, i, std::min(a.uv[0], b.uv[0]), std::max(a.uv[0], b.uv[0])});
        }
    }
    std::sort(chords.begin(), chords.end(), [](const Chord& x, const Chord& y) { return x.u_min < y.u_min; });
    std::set<std::pair<int, size_t>> out;
    auto split_of = [&](const Chord& c) {
        // A chord belongs to its first node's coedge; cut chords (no coedge)
        // and collapsed edges have no curve to split.
        if (c.a->coedge < 0) return;
        const auto ci = k.coedge(c.a->coedge);
        if (ci.edge < 0 || static_cast<size_t>(ci.edge) >= edges.size()) return;
        const EdgeMesh& em = edges[static_cast<size_t>(ci.edge)];
        if (em.degenerate || !em.error.empty()) return;
        const auto it = std::find(em.t.begin(), em.t.end(), c.a->t);
        if (it == em.t.end()) return;
        const size_t i = static_cast<size_t>(it - em.t.begin());
        if (ci.sense > 0 && i + 1 < em.t.size()) out.insert({ci.edge, i});
        else if (ci.sense < 0 && i > 0) out.insert({ci.edge, i - 1});
    };
    for (size_t i = 0; i < chords.size(); ++i)
        for (size_t j = i + 1; j < chords.size() && chords[j].u_min <= chords[i].u_max; ++j) {
            const Chord &p = chords[i], &q = chords[j];
            const double pv0 = std::min(p.a->uv[1], p.b->uv[1]), pv1 = std::max(p.a->uv[1], p.b->uv[1]);
            const double qv0 = std::min(q.a->uv[1], q.b->uv[1]), qv1 = std::max(q.a->uv[1], q.b->uv[1]);
            if (qv0 > pv1 || pv0 > qv1 || !cross(p, q)) continue;
            split_of(p);
            split_of(q);
        }
    return out;
}

// Splits segment i of edge e at its parameter middle.
void split_segment(const KernelView& k, int e, size_t i, EdgeMesh& m, NodeTable& nodes, Gradation& gradation,
                   double h_min) {
    const double t = 0.5 * (m.t[i] + m.t[i + 1]);
    const capmesh_curve_eval c = k.edge_point(e, t);
    const std::array<double, 3> p{c.p[0], c.p[1], c.p[2]};
    auto length = [&](int a) {
        const auto& q = nodes.p[static_cast<size_t>(a)];
        return std::sqrt(std::pow(q[0] - p[0], 2) + std::pow(q[1] - p[1], 2) + std::pow(q[2] - p[2], 2));
    };
    const double size = std::min(length(m.nodes[i]), length(m.nodes[i + 1]));
    const int node = nodes.add(p, CAPMESH_EDGE, e, t);
    const auto at = static_cast<std::ptrdiff_t>(i + 1);
    m.t.insert(m.t.begin() + at, t);
    m.nodes.insert(m.nodes.begin() + at, node);
    m.size.insert(m.size.begin() + at, size);
    m.target.insert(m.target.begin() + at, 0.5 * (m.target[i] + m.target[i + 1]));
    m.size[i] = std::min(m.size[i], size);
    m.size[i + 2] = std::min(m.size[i + 2], size);
    gradation.add(p.data(), std::max(size, h_min));
}

}  // namespace

UnfoldedFaces untangle_face_boundaries(const KernelView& k, std::vector<EdgeMesh>& edges, NodeTable& nodes,
                                       Gradation& gradation, double h_min) {
    UnfoldedFaces out;
    const int nf = k.count(CAPMESH_FACE);
    out.loops.resize(static_cast<size_t>(nf));
    out.error.resize(static_cast<size_t>(nf));
    std::vector<int> faces(static_cast<size_t>(nf));
    for (int f = 0; f < nf; ++f) faces[static_cast<size_t>(f)] = f;
    for (int round = 0; round < kUntangleRounds && !faces.empty(); ++round) {
        std::set<std::pair<int, size_t>> split;
        std::vector<int> crossed;
        for (int f : faces) {
            auto& loops = out.loops[static_cast<size_t>(f)];
            loops.reset();
            out.error[static_cast<size_t>(f)].clear();
            // A face on an edge the kernel failed on fails with that reason
            // when it is built.
            bool failed = false;
            for (int e : k.adjacent(CAPMESH_FACE, f, CAPMESH_EDGE))
                failed = failed || e < 0 || static_cast<size_t>(e) >= edges.size() || !edges[static_cast<size_t>(e)].error.empty();
            if (failed) continue;
            try {
                loops = unfold_face_loops(k, f, edges);
                // Closed without its cut's nodes (no size fits in the cut),
                // which lie on the cut's chord and cannot make it cross.
                const FaceBoundary b = close_face_boundary(k, f, *loops, nodes, [](const double*) { return 1e300; });
                const auto chords = crossing_chords(k, b, edges);
                if (chords.empty()) continue;
                crossed.push_back(f);
                split.insert(chords.begin(), chords.end());
            } catch (const std::exception& e) {
                loops.reset();
                out.error[static_cast<size_t>(f)] = e.what();  // the face's build reports it
            }
        }
        if (round + 1 == kUntangleRounds) {
            out.stats.still_crossed = static_cast<int>(crossed.size());
            break;
        }
        // From the last segment of each edge back, so that indices stay valid.
        std::set<int> changed;
        for (auto it = split.rbegin(); it != split.rend(); ++it) {
            try {
                split_segment(k, it->first, it->second, edges[static_cast<size_t>(it->first)], nodes, gradation, h_min);
                ++out.stats.split;
                changed.insert(it->first);
            } catch (const KernelFailure&) {
                // The curve cannot be evaluated there: the chord stays, and
                // the face reports the crossing.
            }
        }
        // Every face on a split edge is unfolded again, crossed or not: its
        // loops have changed.
        std::set<int> again;
        for (int e : changed)
            for (int co : k.adjacent(CAPMESH_EDGE, e, CAPMESH_COEDGE)) again.insert(k.coedge(co).face);
        faces.assign(again.begin(), again.end());
    }
    return out;
}

}  // namespace capmesh::mesher
