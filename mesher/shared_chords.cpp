#include "shared_chords.h"

#include "geom/quality.h"

#include <algorithm>
#include <set>
#include <utility>

namespace capmesh::mesher {

namespace {

using Edge = std::pair<int, int>;
using Tri = std::array<int, 3>;

Edge key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Rotates t so that its first two corners are a, b (in that order); false
// when the triangle does not run a -> b.
bool starts_with(Tri& t, int a, int b) {
    for (int r = 0; r < 3; ++r) {
        if (t[0] == a && t[1] == b) return true;
        std::rotate(t.begin(), t.begin() + 1, t.end());
    }
    return false;
}

const P3& at(const SurfaceMesh& m, int n) { return m.nodes.p[static_cast<size_t>(n)]; }
P3 normal_of(const SurfaceMesh& m, const Tri& t) {
    return cross(sub(at(m, t[1]), at(m, t[0])), sub(at(m, t[2]), at(m, t[0])));
}

bool is_shared_node(const SurfaceMesh& m, int n) { return m.nodes.dim[static_cast<size_t>(n)] != CAPMESH_FACE; }

// Every use of an edge between two shared (vertex or edge) nodes: only those
// can be shared by faces, as each face's interior nodes are its own.
std::vector<std::pair<Edge, int>> shared_node_edge_uses(const SurfaceMesh& m) {
    std::vector<std::pair<Edge, int>> uses;
    for (size_t t = 0; t < m.triangles.size(); ++t)
        for (int i = 0; i < 3; ++i) {
            const int a = m.triangles[t][static_cast<size_t>(i)], b = m.triangles[t][static_cast<size_t>((i + 1) % 3)];
            if (is_shared_node(m, a) && is_shared_node(m, b)) uses.push_back({key(a, b), static_cast<int>(t)});
        }
    std::sort(uses.begin(), uses.end());
    return uses;
}

// Splits chord a -> b of the face's two triangles t1 (a, b, x) and t2 (b, a, y)
// at a surface point of the face between the chord's middle and the middle of
// its star (a, x, b, y), whichever leaves the best worst triangle. Refuses
// (false) when every candidate turns a new triangle against its parent.
bool split(const KernelView& k, SurfaceMesh& m, int face, int a, int b, int t1, int t2) {
    Tri first = m.triangles[static_cast<size_t>(t1)], second = m.triangles[static_cast<size_t>(t2)];
    if (!starts_with(first, a, b)) std::swap(first, second), std::swap(t1, t2);
    if (!starts_with(first, a, b) || !starts_with(second, b, a)) return false;
    const int x = first[2], y = second[2];
    const double* seed = nullptr;
    for (int n : {x, y})
        if (!seed && !is_shared_node(m, n) && m.nodes.entity[static_cast<size_t>(n)] == face)
            seed = &m.node_uv[2 * static_cast<size_t>(n)];
    const P3 &pa = at(m, a), &pb = at(m, b), &px = at(m, x), &py = at(m, y);
    const P3 n1 = normal_of(m, first), n2 = normal_of(m, second);
    double best = 0;
    capmesh_face_projection chosen{};
    for (double w : {0.0, 0.25, 0.5}) {
        P3 target;
        for (size_t i = 0; i < 3; ++i) target[i] = (1 - w) * (pa[i] + pb[i]) / 2 + w * (px[i] + py[i]) / 2;
        capmesh_face_projection q{};
        if (k.kernel().project_face(k.model(), face, target.data(), seed, &q) != CAPMESH_OK) continue;
        const P3 c = {q.p[0], q.p[1], q.p[2]};
        // (a, c, x), (c, b, x) under n1 and (b, c, y), (c, a, y) under n2.
        const std::array<std::array<const P3*, 3>, 4> parts = {{{&pa, &c, &px}, {&c, &pb, &px}, {&pb, &c, &py}, {&c, &pa, &py}}};
        double worst = 1;
        for (size_t t = 0; t < 4; ++t) {
            const auto& v = parts[t];
            const P3 n = cross(sub(*v[1], *v[0]), sub(*v[2], *v[0]));
            if (!(dot(n, t < 2 ? n1 : n2) > 0)) worst = -1;
            worst = std::min(worst, gamma_quality(*v[0], *v[1], *v[2]));
        }
        if (worst > best) {
            best = worst;
            chosen = q;
        }
    }
    if (!(best > 0)) return false;
    const int node = m.nodes.add({chosen.p[0], chosen.p[1], chosen.p[2]}, CAPMESH_FACE, face, 0);
    m.node_uv.push_back(chosen.uv[0]);
    m.node_uv.push_back(chosen.uv[1]);
    m.node_size.push_back((m.node_size[static_cast<size_t>(a)] + m.node_size[static_cast<size_t>(b)]) / 2);
    m.triangles[static_cast<size_t>(t1)] = {a, node, x};
    m.triangles[static_cast<size_t>(t2)] = {b, node, y};
    m.triangles.push_back({node, b, x});
    m.triangles.push_back({node, a, y});
    m.triangle_face.push_back(face);
    m.triangle_face.push_back(face);
    for (auto& r : m.faces)
        if (r.face == face) r.triangles += 2;
    return true;
}

}  // namespace

std::vector<int> split_shared_chords(const KernelView& k, SurfaceMesh& m) {
    std::set<Edge> boundary;
    for (const auto& s : m.segments) boundary.insert(key(s[0], s[1]));
    const int first_new = static_cast<int>(m.nodes.p.size());
    std::set<Edge> refused;
    // A split rewrites two triangles; chords sharing a triangle with one
    // already split wait for the next round, whose table sees the new ones.
    for (int round = 0; round < 64; ++round) {
        const auto uses = shared_node_edge_uses(m);
        std::vector<char> touched(m.triangles.size(), 0);
        bool waiting = false;
        for (size_t i = 0; i < uses.size();) {
            size_t j = i;
            while (j < uses.size() && uses[j].first == uses[i].first) ++j;
            const Edge edge = uses[i].first;
            if (j - i > 2 && !refused.count(edge)) {
                // (face, triangle) of every use, by face: a face holding the
                // edge inside has two triangles on it.
                std::vector<std::pair<int, int>> of;
                for (size_t u = i; u < j; ++u) of.push_back({m.triangle_face[static_cast<size_t>(uses[u].second)], uses[u].second});
                std::sort(of.begin(), of.end());
                bool kept = boundary.count(edge) > 0;  // on a model edge: no face keeps it inside
                for (size_t u = 0; u + 1 < of.size(); ++u) {
                    const int face = of[u].first;
                    if (of[u + 1].first != face || (u + 2 < of.size() && of[u + 2].first == face)) continue;
                    const int t1 = of[u].second, t2 = of[u + 1].second;
                    ++u;
                    if (!kept) {
                        kept = true;  // the first such face keeps its chord
                        continue;
                    }
                    if (touched[static_cast<size_t>(t1)] || touched[static_cast<size_t>(t2)]) {
                        waiting = true;
                        continue;
                    }
                    touched[static_cast<size_t>(t1)] = touched[static_cast<size_t>(t2)] = 1;
                    if (!split(k, m, face, edge.first, edge.second, t1, t2)) refused.insert(edge);
                }
            }
            i = j;
        }
        if (!waiting) break;
    }
    std::vector<int> added(m.nodes.p.size() - static_cast<size_t>(first_new));
    for (size_t i = 0; i < added.size(); ++i) added[i] = first_new + static_cast<int>(i);
    return added;
}

}  // namespace capmesh::mesher
