// Quality of a surface mesh as the host measures it, overall and per face:
// triangle count, angles, gamma (= 2 inradius / circumradius, as in Gmsh),
// edge lengths against the target size, and the judgement of geom/mesh_judge:
// inverted triangles, cracks, crossings, coverage, unforced small angles.
#pragma once

#include "mesh_data.h"

#include "geom/kernel_view.h"
#include "geom/mesh_judge.h"

#include <map>
#include <vector>

namespace capmesh::host {

using geom::kSmallAngleDeg;

struct QualityStats {
    size_t triangles = 0;
    double min_angle_deg = 180, max_angle_deg = 0;
    double gamma_mean = 0, gamma_min = 1, gamma_p1 = 1;  // p1: the 1st percentile
    size_t inverted = 0;  // normal against the surface's outward normal
    size_t nodes = 0;
    double band_share = 0;  // edges within [h/sqrt2, h sqrt2] of their target size
    double area = 0;        // of the triangles
    double perimeter = 0;   // per face: its mesh's boundary edges (those of one triangle of the face)
};

// A face is wide when 4 area / perimeter of its mesh (the width of a disk,
// a square or a triangle's inscribed circle, twice a long strip's: never
// under the width of a convex face) is at least this many global sizes.
// The report gives the mean gamma of the wide faces' triangles apart: on a
// face a few triangles across the boundary's nodes set the shapes.
constexpr double kWideFaceSizes = 3;

struct MeshQuality : QualityStats {
    size_t edges = 0;                    // distinct mesh edges
    double band_share_global = 0;        // the same against the global size h
    bool band_from_size_field = false;   // the mesher reported node target sizes
    std::map<int, QualityStats> faces;   // per face that has triangles
    size_t wide_faces = 0;               // faces kWideFaceSizes sizes wide or more (a closed face without boundary is)
    double gamma_mean_wide = -1;         // over their triangles; -1 when there is none
    geom::Judgement judged;              // defects, and what the model forces
};

// `h` is the global target size (for band_share_global, and band_share when
// the mesh carries no node sizes), `min_size` the run's minimum size. With
// `threads` > 1 and a kernel that allows concurrent queries, the geometric
// checks run on that many threads; the result is the same.
MeshQuality measure(const MeshData& mesh, const capmesh::KernelView& view, double h, double min_size, int threads = 1);

}  // namespace capmesh::host
