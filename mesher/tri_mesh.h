// A triangle mesh in the parametric plane with adjacency, and the local
// operators of the paper's Figure 1: insert in a face, insert on an edge
// (split), swap, collapse, and edge recovery. Each operator either leaves the
// mesh valid (every triangle counter-clockwise by the exact orient2d, adjacency
// symmetric, constrained edges intact) or changes nothing and returns false.
//
// Triangle t has vertices v[0..2] counter-clockwise; its edge i runs from
// v[(i+1)%3] to v[(i+2)%3], opposite v[i], and nb[i] is the triangle across it
// (-1 on the boundary of the mesh).
#pragma once

#include "block_array.h"
#include "edge_key_set.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace capmesh::mesher {

class TriMesh {
public:
    static constexpr int kNone = -1;

    struct Tri {
        std::array<int, 3> v{};
        std::array<int, 3> nb{kNone, kNone, kNone};
        bool alive = true;
        bool marked = false;  // a user's flag (the front's "built"), cleared when the slot is reused
    };

    int add_vertex(double u, double v);
    // Removes the last vertex added, which no triangle may use.
    void pop_vertex();
    int vertex_count() const { return static_cast<int>(uv_.size()); }
    const double* uv(int v) const { return uv_[static_cast<std::size_t>(v)].data(); }
    void move_vertex(int v, double u, double w) { uv_[static_cast<std::size_t>(v)] = {u, w}; }

    // Construction: add counter-clockwise triangles, then link them.
    int add_triangle(int a, int b, int c);
    void build_adjacency();

    int triangle_slots() const { return static_cast<int>(tris_.size()); }
    int triangle_count() const { return alive_; }
    const Tri& tri(int t) const { return tris_[static_cast<std::size_t>(t)]; }
    bool alive(int t) const { return tris_[static_cast<std::size_t>(t)].alive; }
    // The per-triangle flag: set by the user, gone with the triangle.
    void mark(int t) { tris_[static_cast<std::size_t>(t)].marked = true; }
    bool marked(int t) const {
        const Tri& x = tris_[static_cast<std::size_t>(t)];
        return x.alive && x.marked;
    }
    void kill(int t);  // removes a triangle, leaving a hole boundary (neighbors get -1)
    // Re-seats every vertex on a live incident triangle (after bulk kills).
    void rebuild_vertex_map();

    // Constrained edges (the domain boundary): never swapped or collapsed.
    void set_constrained(int a, int b, bool on = true);
    bool constrained(int a, int b) const { return constrained_.contains(key(a, b)); }
    std::size_t constrained_count() const { return constrained_.size(); }
    // Unconstrains every edge (and frees the set's memory).
    void clear_constrained() { constrained_.clear(); }
    template <class F>
    void for_each_constrained(F&& f) const {
        constrained_.for_each([&](uint64_t k) { f(static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu)); });
    }

    // Index i with edge i of t running a -> b, or -1.
    int edge_index(int t, int a, int b) const;
    // A triangle holding the directed edge a -> b (and its index), or -1.
    int find_edge(int a, int b, int* index = nullptr) const;
    // Some live triangle incident to v, or -1 when v is unused.
    int vertex_triangle(int v) const { return vt_[static_cast<std::size_t>(v)]; }
    // The live triangles around v.
    std::vector<int> ring(int v) const;

    // Where p lies, walking from `hint`: the triangle, and in *where -1 for
    // strictly inside, 0..2 for on that edge, 3..5 for on vertex (where - 3).
    // Returns -1 if p is outside the mesh.
    int locate(const double p[2], int hint, int* where) const;

    // The operators. `v` is a vertex already added with add_vertex.
    bool insert_in_face(int t, int v);
    bool insert_on_edge(int t, int i, int v);
    bool swap(int t, int i);
    // Removes vertex v[(i+2)%3] of edge i of t, merging it into v[(i+1)%3].
    bool collapse(int t, int i);
    // Makes a - b an edge by swaps. False if a constrained edge or a vertex
    // lies across the segment.
    bool recover_edge(int a, int b);
    // Inserts v wherever it lies (face or edge); false on an existing vertex or outside.
    bool insert(int v, int hint = 0);

private:
    static uint64_t key(int a, int b) {
        const auto lo = static_cast<uint32_t>(a < b ? a : b), hi = static_cast<uint32_t>(a < b ? b : a);
        return (static_cast<uint64_t>(lo) << 32) | hi;
    }
    bool positive(int a, int b, int c) const;
    int new_triangle(int a, int b, int c);
    // Links the edges of `tris` with each other and with their former neighbors.
    void relink(const std::vector<int>& tris, const std::vector<int>& outside);

    std::vector<std::array<double, 2>> uv_;
    BlockArray<Tri> tris_;
    std::vector<int> vt_;  // vertex -> an incident live triangle
    std::vector<int> free_;
    EdgeKeySet constrained_;
    int alive_ = 0;
};

}  // namespace capmesh::mesher
