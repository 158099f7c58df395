// The mesh around one singular point: the triangles with a node within a
// radius of it (3 h: in units of the local target size when the mesher
// reports sizes, so a refined tip is judged at its own scale).
#pragma once

#include "mesh_data.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace capmesh::host {

struct NearSingularity {
    size_t triangles = 0;
    size_t inverted = 0;
    double min_angle_deg = 0;
    double gamma_mean = 0, gamma_min = 0;
    double closest_nodes = 0;  // the smallest distance between two of their nodes, in units of the local size
    size_t close_pairs = 0;    // pairs of their nodes closer than a quarter of the local size
};

// `inverted` flags the mesh's triangles facing against the surface, in the
// mesh's order (MeshQuality::inverted_flags): measured once for the whole
// mesh, where every singular point's neighbourhood would repeat the
// projections.
NearSingularity measure_near(const MeshData& mesh, const std::vector<char>& inverted,
                             const std::array<double, 3>& point, double h, double radius);

nlohmann::json near_json(const NearSingularity& n);

// Adds "near" (measure_near within 3 h) to every entry of a singularity list
// (singularity_list.h) and returns the worst over all of them, or nothing
// measured when the list is empty.
NearSingularity add_near_quality(nlohmann::json& singularities, const MeshData& mesh, const std::vector<char>& inverted,
                                 double h);

}  // namespace capmesh::host
