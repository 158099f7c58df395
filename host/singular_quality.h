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
    size_t places = 0;         // distinct singular points (add_near_quality)
    // The triangles with a corner at the point itself: how many, the sum of
    // their angles there (the total angle the surface spans round the point,
    // a cone's development angle, as the mesh spans it) and the smallest.
    // Round a thin tip the fan needs a triangle on each side of both rims,
    // so its angles at the point are at most the sum over four: a floor the
    // model sets, as a sharp corner does.
    size_t apex_triangles = 0;
    double apex_angle_sum_deg = 0, apex_min_angle_deg = 0;
    // The smallest angle and the mean gamma of the rest: the angles not at
    // the point, and the triangles without a corner there.
    double min_angle_away_deg = 0, gamma_mean_away = 0;
};

// `inverted` flags the mesh's triangles facing against the surface, in the
// mesh's order (geom::Judgement::inverted): measured once for the whole
// mesh, where every singular point's neighbourhood would repeat the
// projections.
// `near_flags`, when given (one per triangle), gets a 1 for each triangle counted.
NearSingularity measure_near(const MeshData& mesh, const std::vector<char>& inverted,
                             const std::array<double, 3>& point, double h, double radius,
                             std::vector<char>* near_flags = nullptr);

nlohmann::json near_json(const NearSingularity& n);

// Adds "place" and "near" (measure_near within 3 h) to every entry of a
// singularity list (singularity_list.h): entries within `same_point` of each
// other are one place, measured once. Returns the worst over the places, its
// triangle and inverted counts over the union of their neighbourhoods, or
// nothing measured when the list is empty.
NearSingularity add_near_quality(nlohmann::json& singularities, const MeshData& mesh, const std::vector<char>& inverted,
                                 double h, double same_point);

}  // namespace capmesh::host
