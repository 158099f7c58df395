// Adjacency between any two kinds of entity, composed from single steps of
// the B-rep hierarchy (region > shell > face > loop > coedge > edge > vertex),
// shared by the kernels so that all of them order results the same way (the
// kernel contract): one step keeps the kernel's order, longer downward chains
// keep first-occurrence order, longer upward chains are sorted by index.
#pragma once

#include <capmesh/common.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace capmesh::kernel_support {

inline int hierarchy_level(capmesh_kind k) {
    static const capmesh_kind levels[] = {CAPMESH_REGION, CAPMESH_SHELL, CAPMESH_FACE, CAPMESH_LOOP,
                                          CAPMESH_COEDGE, CAPMESH_EDGE,  CAPMESH_VERTEX};
    for (int i = 0; i < 7; ++i)
        if (levels[i] == k) return i;
    return -1;
}

inline capmesh_kind hierarchy_kind(int level) {
    static const capmesh_kind levels[] = {CAPMESH_REGION, CAPMESH_SHELL, CAPMESH_FACE, CAPMESH_LOOP,
                                          CAPMESH_COEDGE, CAPMESH_EDGE,  CAPMESH_VERTEX};
    return levels[level];
}

// `step(from_kind, index, to_kind)` returns the entities one level away;
// `count(kind)` the number of entities of a kind. `from` is valid, `to` is not MODEL.
template <class Step, class Count>
std::vector<int> compose_adjacency(capmesh_entity from, capmesh_kind to, const Step& step, const Count& count) {
    std::vector<int> current;
    if (from.kind == CAPMESH_MODEL) {
        current.resize(static_cast<size_t>(count(to)));
        for (size_t i = 0; i < current.size(); ++i) current[i] = static_cast<int>(i);
        return current;
    }
    current = {from.index};
    if (from.kind == to) return current;
    const int a = hierarchy_level(from.kind), b = hierarchy_level(to), dir = b > a ? 1 : -1;
    for (int l = a; l != b; l += dir) {
        std::vector<int> next;
        for (int x : current)
            for (int y : step(hierarchy_kind(l), x, hierarchy_kind(l + dir)))
                if (std::find(next.begin(), next.end(), y) == next.end()) next.push_back(y);
        current = std::move(next);
    }
    if (dir < 0 && std::abs(b - a) > 1) std::sort(current.begin(), current.end());
    return current;
}

}  // namespace capmesh::kernel_support
