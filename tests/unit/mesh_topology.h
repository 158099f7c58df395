// Topology checks of a triangle list, for the unit tests.
#pragma once

#include <algorithm>
#include <array>
#include <map>
#include <utility>
#include <vector>

namespace capmesh::test {

// Edges used by more than two triangles: 0 on a manifold mesh.
inline int edges_used_more_than_twice(const std::vector<std::array<int, 3>>& triangles) {
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : triangles)
        for (size_t i = 0; i < 3; ++i) ++uses[{std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])}];
    int over = 0;
    for (const auto& [edge, n] : uses) over += n > 2;
    return over;
}

}  // namespace capmesh::test
