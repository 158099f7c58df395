#include "shared_chords.h"

#include "geom/quality.h"

#include <algorithm>
#include <map>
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
double min_angle(const SurfaceMesh& m, const Tri& t) { return min_angle_deg(at(m, t[0]), at(m, t[1]), at(m, t[2])); }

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

// The split leaves thin triangles in a strip narrower than the size; edge
// flips (by the smallest angle, never against a triangle's old normal, never
// onto an edge another face already has) and smoothing of the new nodes on
// the surface improve the face's triangles around them.
class LocalImprover {
public:
    LocalImprover(const KernelView& k, SurfaceMesh& m, int face, int first_new, const std::set<Edge>& boundary)
        : k_(k), m_(m), face_(face), first_new_(first_new), boundary_(boundary) {
        for (size_t t = 0; t < m.triangles.size(); ++t)
            if (m.triangle_face[t] == face) tris_.push_back(static_cast<int>(t));
        for (const auto& u : shared_node_edge_uses(m)) shared_edges_.insert(u.first);
    }

    void run() {
        for (int pass = 0; pass < 4; ++pass) {
            const int changes = flip_pass() + smooth_pass();
            if (changes == 0) break;
        }
    }

private:
    bool near_new(const Tri& t) const { return t[0] >= first_new_ || t[1] >= first_new_ || t[2] >= first_new_; }

    std::map<Edge, std::vector<int>> edge_table() const {
        std::map<Edge, std::vector<int>> table;
        for (int t : tris_) {
            const Tri& x = m_.triangles[static_cast<size_t>(t)];
            for (size_t i = 0; i < 3; ++i) table[key(x[i], x[(i + 1) % 3])].push_back(t);
        }
        return table;
    }

    int flip_pass() {
        const auto table = edge_table();
        std::set<int> touched;
        int flips = 0;
        for (const auto& [edge, uses] : table) {
            if (uses.size() != 2 || boundary_.count(edge) || touched.count(uses[0]) || touched.count(uses[1])) continue;
            Tri t1 = m_.triangles[static_cast<size_t>(uses[0])], t2 = m_.triangles[static_cast<size_t>(uses[1])];
            if (!near_new(t1) && !near_new(t2)) continue;
            const int p = edge.first, q = edge.second;
            if (!starts_with(t1, p, q)) std::swap(t1, t2);
            if (!starts_with(t1, p, q) || !starts_with(t2, q, p)) continue;
            const int r = t1[2], s = t2[2];
            const Edge diagonal = key(r, s);
            if (r == s || table.count(diagonal) || (is_shared_node(m_, r) && is_shared_node(m_, s) && shared_edges_.count(diagonal)))
                continue;
            const Tri u1 = {r, p, s}, u2 = {s, q, r};
            const P3 n1 = normal_of(m_, t1), n2 = normal_of(m_, t2);
            const P3 both = {n1[0] + n2[0], n1[1] + n2[1], n1[2] + n2[2]};
            const P3 v1 = normal_of(m_, u1), v2 = normal_of(m_, u2);
            if (!(dot(v1, n1) > 0 && dot(v1, n2) > 0 && dot(v2, n1) > 0 && dot(v2, n2) > 0 && dot(v1, both) > 0)) continue;
            if (std::min(min_angle(m_, u1), min_angle(m_, u2)) <= std::min(min_angle(m_, t1), min_angle(m_, t2)) + 1e-6)
                continue;
            m_.triangles[static_cast<size_t>(uses[0])] = u1;
            m_.triangles[static_cast<size_t>(uses[1])] = u2;
            touched.insert(uses[0]);
            touched.insert(uses[1]);
            ++flips;
        }
        return flips;
    }

    int smooth_pass() {
        // The new nodes and the face's interior nodes beside them.
        std::set<int> movable;
        for (int t : tris_) {
            const Tri& x = m_.triangles[static_cast<size_t>(t)];
            if (near_new(x))
                for (int n : x)
                    if (!is_shared_node(m_, n)) movable.insert(n);
        }
        int moves = 0;
        for (int v : movable) {
            std::vector<int> star;
            for (int t : tris_) {
                const Tri& x = m_.triangles[static_cast<size_t>(t)];
                if (x[0] == v || x[1] == v || x[2] == v) star.push_back(t);
            }
            if (star.size() < 3) continue;
            P3 centre = {0, 0, 0};
            double before = 180;
            std::vector<P3> old_normals;
            for (int t : star) {
                const Tri& x = m_.triangles[static_cast<size_t>(t)];
                for (int n : x)
                    if (n != v)
                        for (size_t i = 0; i < 3; ++i) centre[i] += at(m_, n)[i] / (2.0 * static_cast<double>(star.size()));
                before = std::min(before, min_angle(m_, x));
                old_normals.push_back(normal_of(m_, x));
            }
            capmesh_face_projection q{};
            if (k_.project_near(face_, centre.data(), &m_.node_uv[2 * static_cast<size_t>(v)], &q) != CAPMESH_OK) continue;
            const P3 old = at(m_, v);
            m_.nodes.p[static_cast<size_t>(v)] = {q.p[0], q.p[1], q.p[2]};
            double after = 180;
            bool agrees = true;
            for (size_t i = 0; i < star.size(); ++i) {
                const Tri& x = m_.triangles[static_cast<size_t>(star[i])];
                after = std::min(after, min_angle(m_, x));
                agrees = agrees && dot(normal_of(m_, x), old_normals[i]) > 0;
            }
            if (agrees && after > before + 1e-6) {
                m_.node_uv[2 * static_cast<size_t>(v)] = q.uv[0];
                m_.node_uv[2 * static_cast<size_t>(v) + 1] = q.uv[1];
                ++moves;
            } else {
                m_.nodes.p[static_cast<size_t>(v)] = old;
            }
        }
        return moves;
    }

    const KernelView& k_;
    SurfaceMesh& m_;
    int face_;
    int first_new_;
    const std::set<Edge>& boundary_;
    std::vector<int> tris_;
    std::set<Edge> shared_edges_;
};

}  // namespace

int split_shared_chords(const KernelView& k, SurfaceMesh& m) {
    std::set<Edge> boundary;
    for (const auto& s : m.segments) boundary.insert(key(s[0], s[1]));
    const int first_new = static_cast<int>(m.nodes.p.size());
    std::set<Edge> refused;
    std::set<int> split_faces;
    int splits = 0;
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
                    if (split(k, m, face, edge.first, edge.second, t1, t2)) {
                        ++splits;
                        split_faces.insert(face);
                    } else {
                        refused.insert(edge);
                    }
                }
            }
            i = j;
        }
        if (!waiting) break;
    }
    for (int face : split_faces) LocalImprover(k, m, face, first_new, boundary).run();
    return splits;
}

}  // namespace capmesh::mesher
