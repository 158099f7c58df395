#include "tri_mesh.h"

#include "check.h"

#include "predicates.h"
#include "vector_growth.h"

#include <algorithm>
#include <map>

namespace capmesh::mesher {

int TriMesh::add_vertex(double u, double v) {
    reserve_one_more(uv_);
    reserve_one_more(vt_);
    uv_.push_back({u, v});
    vt_.push_back(kNone);
    return static_cast<int>(uv_.size() - 1);
}

void TriMesh::pop_vertex() {
    CAPMESH_CHECK(!uv_.empty() && vt_.back() == kNone, "pop_vertex: the last vertex is in use");
    uv_.pop_back();
    vt_.pop_back();
}

bool TriMesh::positive(int a, int b, int c) const { return orient2d(uv(a), uv(b), uv(c)) > 0; }

int TriMesh::new_triangle(int a, int b, int c) {
    const int n = vertex_count();
    CAPMESH_CHECK(a >= 0 && b >= 0 && c >= 0 && a < n && b < n && c < n && a != b && b != c && a != c,
                  "a triangle of three distinct vertices of the mesh");
    int t;
    if (!free_.empty()) {
        t = free_.back();
        free_.pop_back();
        tris_[static_cast<size_t>(t)] = Tri{};
    } else {
        t = static_cast<int>(tris_.size());
        tris_.emplace_back();
    }
    Tri& x = tris_[static_cast<size_t>(t)];
    x.v = {a, b, c};
    x.alive = true;
    ++alive_;
    for (int w : x.v) vt_[static_cast<size_t>(w)] = t;
    return t;
}

int TriMesh::add_triangle(int a, int b, int c) { return new_triangle(a, b, c); }

void TriMesh::build_adjacency() {
    std::map<std::pair<int, int>, std::pair<int, int>> half;
    for (int t = 0; t < triangle_slots(); ++t) {
        if (!alive(t)) continue;
        for (int i = 0; i < 3; ++i) {
            Tri& x = tris_[static_cast<size_t>(t)];
            x.nb[static_cast<size_t>(i)] = kNone;
            half[{x.v[static_cast<size_t>((i + 1) % 3)], x.v[static_cast<size_t>((i + 2) % 3)]}] = {t, i};
        }
    }
    for (const auto& [edge, ti] : half) {
        auto it = half.find({edge.second, edge.first});
        if (it != half.end()) tris_[static_cast<size_t>(ti.first)].nb[static_cast<size_t>(ti.second)] = it->second.first;
    }
}

void TriMesh::kill(int t) {
    Tri& x = tris_[static_cast<size_t>(t)];
    if (!x.alive) return;
    for (int n : x.nb) {
        if (n == kNone) continue;
        for (int& back : tris_[static_cast<size_t>(n)].nb)
            if (back == t) back = kNone;
    }
    x.alive = false;
    --alive_;
    free_.push_back(t);
    // Re-seat the vertex map of its vertices on a live neighbor, if any.
    for (int w : x.v) {
        if (vt_[static_cast<size_t>(w)] != t) continue;
        vt_[static_cast<size_t>(w)] = kNone;
        for (int n : x.nb)
            if (n != kNone && alive(n))
                for (int u : tris_[static_cast<size_t>(n)].v)
                    if (u == w) vt_[static_cast<size_t>(w)] = n;
    }
}

void TriMesh::rebuild_vertex_map() {
    std::fill(vt_.begin(), vt_.end(), kNone);
    for (int t = 0; t < triangle_slots(); ++t)
        if (alive(t))
            for (int w : tris_[static_cast<size_t>(t)].v) vt_[static_cast<size_t>(w)] = t;
}

void TriMesh::set_constrained(int a, int b, bool on) {
    if (on) constrained_.insert(key(a, b));
    else constrained_.erase(key(a, b));
}

int TriMesh::edge_index(int t, int a, int b) const {
    const Tri& x = tris_[static_cast<size_t>(t)];
    for (int i = 0; i < 3; ++i)
        if (x.v[static_cast<size_t>((i + 1) % 3)] == a && x.v[static_cast<size_t>((i + 2) % 3)] == b) return i;
    return -1;
}

int TriMesh::find_edge(int a, int b, int* index) const {
    const int start = vt_[static_cast<size_t>(a)];
    if (start == kNone) return kNone;
    auto found = [&](int t) {
        const int i = edge_index(t, a, b);
        if (i >= 0 && index) *index = i;
        return i >= 0;
    };
    // Turn around a through the neighbour links, one way and then, from a
    // boundary, the other: no list is built (the ring's allocation was most
    // of this call). A link that leaves a, or a fan over 64 triangles, falls
    // back to the ring.
    constexpr int kMaxFan = 64, kUnsure = -2, kRound = -3;
    auto turn_around = [&](int turn) {
        int t = start;
        for (int steps = 0; steps < kMaxFan; ++steps) {
            const Tri& x = tris_[static_cast<size_t>(t)];
            int k = 0;
            while (k < 3 && x.v[static_cast<size_t>(k)] != a) ++k;
            if (k == 3) return kUnsure;
            if (found(t)) return t;
            const int n = x.nb[static_cast<size_t>((k + turn) % 3)];
            if (n == kNone || !alive(n)) return kNone;  // a boundary: the other way next
            if (n == start) return kRound;  // once round the whole fan
            t = n;
        }
        return kUnsure;
    };
    int t = turn_around(1);
    if (t == kNone) t = turn_around(2);
    if (t >= 0) return t;
    if (t != kUnsure) return kNone;
    for (int r : ring(a))
        if (found(r)) return r;
    return kNone;
}

std::vector<int> TriMesh::ring(int v) const {
    std::vector<int> out;
    const int start = vt_[static_cast<size_t>(v)];
    if (start == kNone) return out;
    out.reserve(8);
    out.push_back(start);
    // The triangles through v are a fan: it is walked both ways from
    // `start`, a step each way in turn, which is the order a breadth-first
    // search over neighbours gives, in time linear in the valence (searching
    // `out` for every neighbour was quadratic: the end vertex of a slender
    // strip, joined to 10^4 triangles of the boundary's triangulation, spent
    // 99 % of a 100 s run here).
    auto through_v = [&](int n) {
        if (n == kNone || !alive(n)) return false;
        const auto& nv = tris_[static_cast<size_t>(n)].v;
        return nv[0] == v || nv[1] == v || nv[2] == v;
    };
    int tip[2] = {kNone, kNone}, from[2] = {start, start};
    int sides = 0;
    for (int n : tris_[static_cast<size_t>(start)].nb)
        if (sides < 2 && through_v(n) && n != tip[0]) tip[sides++] = n;
    for (int s = 0; s < sides; ++s) out.push_back(tip[s]);
    bool open[2] = {sides > 0, sides > 1};
    while ((open[0] || open[1]) && out.size() <= tris_.size()) {
        for (int s = 0; s < 2; ++s) {
            if (!open[s]) continue;
            int next = kNone;
            for (int n : tris_[static_cast<size_t>(tip[s])].nb)
                if (n != from[s] && through_v(n)) next = n;
            // The walk ends at the boundary, or where it meets the other one.
            if (next == kNone || next == start || next == tip[1 - s]) {
                open[s] = false;
                continue;
            }
            out.push_back(next);
            from[s] = tip[s];
            tip[s] = next;
        }
    }
    return out;
}

int TriMesh::locate(const double p[2], int hint, int* where) const {
    int t = hint;
    if (t < 0 || t >= triangle_slots() || !alive(t)) {
        t = kNone;
        for (int s = 0; s < triangle_slots() && t == kNone; ++s)
            if (alive(s)) t = s;
        if (t == kNone) return kNone;
    }
    // Visibility walk; the rotating start edge avoids cycling on degenerate configurations.
    for (int steps = 0, turn = 0; steps < 4 * triangle_slots() + 16; ++steps, ++turn) {
        const Tri& x = tris_[static_cast<size_t>(t)];
        int next = kNone, zeros = 0, zero_edge = -1;
        for (int k = 0; k < 3; ++k) {
            const int i = (k + turn) % 3;
            const int o = orient2d(uv(x.v[static_cast<size_t>((i + 1) % 3)]), uv(x.v[static_cast<size_t>((i + 2) % 3)]), p);
            if (o < 0) {
                next = x.nb[static_cast<size_t>(i)];
                if (next == kNone) return kNone;  // outside, across the mesh boundary
                break;
            }
            if (o == 0) {
                ++zeros;
                zero_edge = i;
            }
        }
        if (next != kNone) {
            t = next;
            continue;
        }
        if (zeros == 0) *where = -1;
        else if (zeros == 1) *where = zero_edge;
        else {
            // On a vertex: the one shared by the two zero edges.
            for (int i = 0; i < 3; ++i)
                if (p[0] == uv(x.v[static_cast<size_t>(i)])[0] && p[1] == uv(x.v[static_cast<size_t>(i)])[1]) *where = 3 + i;
        }
        return t;
    }
    return kNone;
}

void TriMesh::relink(const std::vector<int>& tris, const std::vector<int>& outside) {
    std::map<std::pair<int, int>, std::pair<int, int>> half;
    for (int t : tris) {
        const Tri& x = tris_[static_cast<size_t>(t)];
        for (int i = 0; i < 3; ++i)
            half[{x.v[static_cast<size_t>((i + 1) % 3)], x.v[static_cast<size_t>((i + 2) % 3)]}] = {t, i};
    }
    for (int t : tris) {
        Tri& x = tris_[static_cast<size_t>(t)];
        for (int i = 0; i < 3; ++i) {
            const int a = x.v[static_cast<size_t>((i + 1) % 3)], b = x.v[static_cast<size_t>((i + 2) % 3)];
            x.nb[static_cast<size_t>(i)] = kNone;
            if (auto it = half.find({b, a}); it != half.end()) {
                x.nb[static_cast<size_t>(i)] = it->second.first;
                continue;
            }
            for (int n : outside) {
                if (n == kNone || !alive(n)) continue;
                const int j = edge_index(n, b, a);
                if (j >= 0) {
                    x.nb[static_cast<size_t>(i)] = n;
                    tris_[static_cast<size_t>(n)].nb[static_cast<size_t>(j)] = t;
                    break;
                }
            }
        }
    }
}

bool TriMesh::insert_in_face(int t, int p) {
    const Tri old = tris_[static_cast<size_t>(t)];
    const int a = old.v[0], b = old.v[1], c = old.v[2];
    if (!positive(p, b, c) || !positive(a, p, c) || !positive(a, b, p)) return false;
    tris_[static_cast<size_t>(t)].alive = false;
    --alive_;
    free_.push_back(t);
    const std::vector<int> made = {new_triangle(p, b, c), new_triangle(a, p, c), new_triangle(a, b, p)};
    relink(made, {old.nb[0], old.nb[1], old.nb[2]});
    return true;
}

bool TriMesh::insert_on_edge(int t, int i, int p) {
    const Tri x = tris_[static_cast<size_t>(t)];
    const int c = x.v[static_cast<size_t>(i)], a = x.v[static_cast<size_t>((i + 1) % 3)],
              b = x.v[static_cast<size_t>((i + 2) % 3)];
    const int u = x.nb[static_cast<size_t>(i)];
    int d = kNone;
    Tri y;
    if (u != kNone) {
        y = tris_[static_cast<size_t>(u)];
        const int j = edge_index(u, b, a);
        d = y.v[static_cast<size_t>(j)];
    }
    if (!positive(c, a, p) || !positive(c, p, b)) return false;
    if (d != kNone && (!positive(d, b, p) || !positive(d, p, a))) return false;
    std::vector<int> outside(x.nb.begin(), x.nb.end());
    tris_[static_cast<size_t>(t)].alive = false;
    --alive_;
    free_.push_back(t);
    std::vector<int> made = {new_triangle(c, a, p), new_triangle(c, p, b)};
    if (u != kNone) {
        outside.insert(outside.end(), y.nb.begin(), y.nb.end());
        tris_[static_cast<size_t>(u)].alive = false;
        --alive_;
        free_.push_back(u);
        made.push_back(new_triangle(d, b, p));
        made.push_back(new_triangle(d, p, a));
    }
    relink(made, outside);
    if (constrained(a, b)) {
        set_constrained(a, b, false);
        set_constrained(a, p);
        set_constrained(p, b);
    }
    return true;
}

bool TriMesh::swap(int t, int i) {
    const Tri x = tris_[static_cast<size_t>(t)];
    const int c = x.v[static_cast<size_t>(i)], a = x.v[static_cast<size_t>((i + 1) % 3)],
              b = x.v[static_cast<size_t>((i + 2) % 3)];
    const int u = x.nb[static_cast<size_t>(i)];
    if (u == kNone || constrained(a, b)) return false;
    const Tri y = tris_[static_cast<size_t>(u)];
    const int j = edge_index(u, b, a);
    if (j < 0) return false;
    const int d = y.v[static_cast<size_t>(j)];
    if (!positive(c, a, d) || !positive(c, d, b)) return false;
    std::vector<int> outside(x.nb.begin(), x.nb.end());
    outside.insert(outside.end(), y.nb.begin(), y.nb.end());
    for (int k : {t, u}) {
        tris_[static_cast<size_t>(k)].alive = false;
        --alive_;
        free_.push_back(k);
    }
    relink({new_triangle(c, a, d), new_triangle(c, d, b)}, outside);
    return true;
}

bool TriMesh::collapse(int t, int i) {
    const Tri x = tris_[static_cast<size_t>(t)];
    const int a = x.v[static_cast<size_t>((i + 1) % 3)], b = x.v[static_cast<size_t>((i + 2) % 3)];
    // b must be an interior vertex: no constrained edge and a closed ring.
    const std::vector<int> around_b = ring(b);
    std::vector<int> link_b, link_a;
    for (int s : around_b) {
        const Tri& y = tris_[static_cast<size_t>(s)];
        for (int k = 0; k < 3; ++k) {
            if (y.v[static_cast<size_t>(k)] != b) continue;
            // The two edges through b are those opposite the other two vertices.
            if (y.nb[static_cast<size_t>((k + 1) % 3)] == kNone || y.nb[static_cast<size_t>((k + 2) % 3)] == kNone)
                return false;  // b lies on the mesh boundary
            for (int w : y.v)
                if (w != b) {
                    if (constrained(w, b)) return false;
                    if (std::find(link_b.begin(), link_b.end(), w) == link_b.end()) link_b.push_back(w);
                }
        }
    }
    // Link condition: a and b share exactly the two vertices opposite the edge.
    const std::vector<int> around_a = ring(a);
    for (int s : around_a)
        for (int w : tris_[static_cast<size_t>(s)].v)
            if (w != a && std::find(link_a.begin(), link_a.end(), w) == link_a.end()) link_a.push_back(w);
    int shared = 0;
    for (int w : link_b)
        if (w != a && std::find(link_a.begin(), link_a.end(), w) != link_a.end()) ++shared;
    if (shared != 2) return false;
    // Every triangle that keeps b, with b moved onto a, must stay positive.
    std::vector<int> keep;
    for (int s : around_b) {
        const Tri& y = tris_[static_cast<size_t>(s)];
        if (y.v[0] == a || y.v[1] == a || y.v[2] == a) continue;  // the two that vanish
        std::array<int, 3> w = y.v;
        for (int& q : w)
            if (q == b) q = a;
        if (!positive(w[0], w[1], w[2])) return false;
        keep.push_back(s);
    }
    std::vector<int> outside;
    for (int s : around_b)
        for (int n : tris_[static_cast<size_t>(s)].nb) outside.push_back(n);
    std::vector<int> made;
    for (int s : around_b) {
        Tri y = tris_[static_cast<size_t>(s)];
        tris_[static_cast<size_t>(s)].alive = false;
        --alive_;
        free_.push_back(s);
        if (y.v[0] == a || y.v[1] == a || y.v[2] == a) continue;
        for (int& q : y.v)
            if (q == b) q = a;
        made.push_back(new_triangle(y.v[0], y.v[1], y.v[2]));
    }
    vt_[static_cast<size_t>(b)] = kNone;
    relink(made, outside);
    // The vertices of the vanished triangles need a live incident triangle.
    for (int w : link_b) {
        if (w == b) continue;
        const int cur = vt_[static_cast<size_t>(w)];
        if (cur != kNone && alive(cur)) continue;
        for (int s : made)
            for (int q : tris_[static_cast<size_t>(s)].v)
                if (q == w) vt_[static_cast<size_t>(w)] = s;
        for (int n : outside)
            if (n != kNone && alive(n))
                for (int q : tris_[static_cast<size_t>(n)].v)
                    if (q == w && (vt_[static_cast<size_t>(w)] == kNone || !alive(vt_[static_cast<size_t>(w)])))
                        vt_[static_cast<size_t>(w)] = n;
    }
    return true;
}

bool TriMesh::insert(int v, int hint) {
    int where = -1;
    const int t = locate(uv(v), hint, &where);
    if (t == kNone || where >= 3) return false;
    return where < 0 ? insert_in_face(t, v) : insert_on_edge(t, where, v);
}

namespace {

enum class Crossings { kFound, kBlocked, kNotLocal };

}  // namespace

// The edges crossed by the open segment a-b, found by walking from a
// through the triangles the segment passes (each crossing as (triangle,
// index of the edge), the edge opposite that vertex). kBlocked when a vertex
// lies on the segment or a constrained edge crosses it; kNotLocal when the
// walk leaves the mesh (a hole, the domain's border), for the caller to
// search every triangle instead.
static Crossings walk_crossings(const TriMesh& m, int a, int b, std::vector<std::pair<int, int>>& out) {
    out.clear();
    const double* pa = m.uv(a);
    const double* pb = m.uv(b);
    const double l = (pb[0] - pa[0]) * (pb[0] - pa[0]) + (pb[1] - pa[1]) * (pb[1] - pa[1]);
    auto on_segment = [&](int w) {
        const double* pw = m.uv(w);
        const double s = (pw[0] - pa[0]) * (pb[0] - pa[0]) + (pw[1] - pa[1]) * (pb[1] - pa[1]);
        return s > 0 && s < l;
    };
    // The triangle around a through whose opposite edge the segment leaves.
    int t = TriMesh::kNone, i = -1;
    for (int r : m.ring(a)) {
        const auto& x = m.tri(r);
        const int k = x.v[0] == a ? 0 : x.v[1] == a ? 1 : 2;
        const int p = x.v[static_cast<size_t>((k + 1) % 3)], q = x.v[static_cast<size_t>((k + 2) % 3)];
        if (p == b || q == b) {  // a - b is an edge already: nothing crosses it
            out.clear();
            return Crossings::kFound;
        }
        const int op = orient2d(pa, pb, m.uv(p)), oq = orient2d(pa, pb, m.uv(q));
        if ((op == 0 && on_segment(p)) || (oq == 0 && on_segment(q))) return Crossings::kBlocked;
        if (op * oq < 0 && orient2d(m.uv(p), m.uv(q), pa) * orient2d(m.uv(p), m.uv(q), pb) < 0) {
            t = r;
            i = k;
        }
    }
    if (t == TriMesh::kNone) return Crossings::kNotLocal;
    for (int steps = 0; steps <= m.triangle_slots(); ++steps) {
        const auto& x = m.tri(t);
        const int p = x.v[static_cast<size_t>((i + 1) % 3)], q = x.v[static_cast<size_t>((i + 2) % 3)];
        if (m.constrained(p, q)) return Crossings::kBlocked;
        out.push_back({t, i});
        const int n = x.nb[static_cast<size_t>(i)];
        if (n == TriMesh::kNone || !m.alive(n)) return Crossings::kNotLocal;
        const auto& y = m.tri(n);
        const int j = y.v[0] != p && y.v[0] != q ? 0 : y.v[1] != p && y.v[1] != q ? 1 : 2;
        const int r = y.v[static_cast<size_t>(j)];
        if (r == b) return Crossings::kFound;
        const int o = orient2d(pa, pb, m.uv(r));
        if (o == 0) return on_segment(r) ? Crossings::kBlocked : Crossings::kNotLocal;
        // Leave n through the edge whose ends lie on both sides of the segment.
        // r on p's side: out through r-q, the edge opposite p; else through p-r.
        const int drop = o == orient2d(pa, pb, m.uv(p)) ? p : q;
        t = n;
        i = y.v[0] == drop ? 0 : y.v[1] == drop ? 1 : 2;
    }
    return Crossings::kNotLocal;
}

bool TriMesh::recover_edge(int a, int b) {
    if (find_edge(a, b) != kNone || find_edge(b, a) != kNone) return true;
    const double* pa = uv(a);
    const double* pb = uv(b);
    // Edges crossed by the open segment a-b.
    auto crosses = [&](int p, int q) {
        const int o1 = orient2d(pa, pb, uv(p)), o2 = orient2d(pa, pb, uv(q));
        const int o3 = orient2d(uv(p), uv(q), pa), o4 = orient2d(uv(p), uv(q), pb);
        return o1 * o2 < 0 && o3 * o4 < 0;
    };
    std::vector<std::pair<int, int>> crossing;
    // Each round swaps every crossing edge whose quadrilateral is convex; in
    // a fan (the segment's end joined to a long row of nodes, as on a strip
    // face) as few as one a round, so the rounds are bounded by the first
    // round's crossings, not by a constant.
    size_t rounds = 64;
    for (size_t iteration = 0; iteration < rounds; ++iteration) {
        // Collect the crossing edges once per round: by walking along the
        // segment, or over every triangle where the walk cannot.
        const Crossings walked = walk_crossings(*this, a, b, crossing);
        if (walked == Crossings::kBlocked) return false;
        if (walked == Crossings::kNotLocal) {
            crossing.clear();
            bool blocked = false;
            for (int t = 0; t < triangle_slots(); ++t) {
                if (!alive(t)) continue;
                const Tri& x = tris_[static_cast<size_t>(t)];
                for (int i = 0; i < 3; ++i) {
                    const int p = x.v[static_cast<size_t>((i + 1) % 3)], q = x.v[static_cast<size_t>((i + 2) % 3)];
                    if (p > q && x.nb[static_cast<size_t>(i)] != kNone) continue;  // each interior edge once
                    if (p == a || p == b || q == a || q == b) continue;
                    if (crosses(p, q)) {
                        if (constrained(p, q)) return false;
                        crossing.push_back({t, i});
                    }
                }
                // A vertex exactly on the segment blocks it.
                for (int w : x.v) {
                    if (w == a || w == b) continue;
                    if (orient2d(pa, pb, uv(w)) == 0) {
                        const double* pw = uv(w);
                        const double s = (pw[0] - pa[0]) * (pb[0] - pa[0]) + (pw[1] - pa[1]) * (pb[1] - pa[1]);
                        const double l = (pb[0] - pa[0]) * (pb[0] - pa[0]) + (pb[1] - pa[1]) * (pb[1] - pa[1]);
                        if (s > 0 && s < l) blocked = true;
                    }
                }
            }
            if (blocked) return false;
        }
        if (crossing.empty()) break;
        if (iteration == 0) rounds += 2 * crossing.size();
        bool progress = false;
        for (auto [t, i] : crossing) {
            if (!alive(t)) continue;
            const Tri& x = tris_[static_cast<size_t>(t)];
            const int p = x.v[static_cast<size_t>((i + 1) % 3)], q = x.v[static_cast<size_t>((i + 2) % 3)];
            if (edge_index(t, p, q) != i || !crosses(p, q)) continue;
            progress |= swap(t, i);
        }
        if (!progress) return false;
    }
    return find_edge(a, b) != kNone || find_edge(b, a) != kNone;
}

}  // namespace capmesh::mesher
