// Quality of a surface mesh as one common evaluator measures it, overall and
// per face: triangle count, angles, gamma (= 2 inradius / circumradius, as in
// Gmsh), triangles inverted against the surface normal, edge lengths against
// the target size, watertightness and consistent orientation.
#pragma once

#include "mesh_data.h"

#include <capmesh/kernel.h>

#include <array>
#include <map>
#include <vector>

namespace capmesh::host {

// The smallest angle a triangle may have, unless a model corner forces it.
constexpr double kSmallAngleDeg = 10;

struct QualityStats {
    size_t triangles = 0;
    double min_angle_deg = 180, max_angle_deg = 0;
    double gamma_mean = 0, gamma_min = 1, gamma_p1 = 1;  // p1: the 1st percentile
    size_t inverted = 0;  // normal against the surface's outward normal
    size_t nodes = 0;
    double band_share = 0;  // edges within [h/sqrt2, h sqrt2] of their target size
};

struct MeshQuality : QualityStats {
    size_t open_edges = 0;               // edges used by one triangle only
    size_t cracks = 0;                   // of which not on a free edge of the model (0: watertight where the model is closed)
    size_t open_at_missing_faces = 0;    // open edges beside a face the mesher could not mesh
    std::vector<int> missing_faces;      // faces the mesher reported as failed
    size_t nonmanifold_edges = 0;        // edges used by more than two triangles
    size_t orientation_conflicts = 0;    // edges two triangles run the same way
    size_t edges = 0;                    // distinct mesh edges
    double band_share_global = 0;        // the same against the global size h
    bool band_from_size_field = false;   // the mesher reported node target sizes
    size_t small_angle_triangles = 0;    // with an angle under kSmallAngleDeg
    size_t small_angle_forced = 0;       // of which the small angle sits in a model corner that sharp
    double sharpest_corner_deg = 360;    // the model's sharpest face corner
    std::map<int, QualityStats> faces;   // per face
    std::vector<char> inverted_flags;    // per triangle of the mesh, in its order: inverted (1) or not (0)
};

// `h` is the global target size (for band_share_global, and band_share when
// the mesh carries no node sizes). With `threads` > 1 and a kernel that
// allows concurrent queries, the per-triangle inversion checks run on that
// many threads; the result is the same.
MeshQuality measure(const MeshData& mesh, const capmesh_kernel& kernel, const capmesh_model* model, double h,
                    int threads = 1);

// Whether triangle t (corners a, b, c) faces against the surface normal at
// the surface point closest to its centroid.
bool triangle_inverted(const MeshData& mesh, const capmesh_kernel& kernel, const capmesh_model* model,
                       const capmesh_triangle& t, const std::array<double, 3>& a, const std::array<double, 3>& b,
                       const std::array<double, 3>& c);

}  // namespace capmesh::host
