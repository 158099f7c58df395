// Reading the triangles of a Gmsh MSH file (4.1 or 2.2, ASCII), whichever
// tool wrote it, for the benchmark's evaluator. Lines, points and volume
// elements are skipped; each triangle keeps the tag of the surface entity
// (4.1) or the elementary tag (2.2) it belongs to.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace capmesh::bench {

struct SurfaceMesh {
    std::vector<std::array<double, 3>> nodes;
    std::vector<std::array<uint32_t, 3>> triangles;  // indices into nodes
    std::vector<int> surface;                        // per triangle: the MSH surface tag
};

// Thrown with a one-line message naming the file and the place in it.
class MshError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

SurfaceMesh read_msh(const std::string& path);

}  // namespace capmesh::bench
