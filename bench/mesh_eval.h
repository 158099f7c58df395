// The benchmark's one evaluator: every tool's mesh is measured here, the same
// way, against the same CAD model; the tools' own reports are not used.
#pragma once

#include "msh_reader.h"

#include <capmesh/kernel.h>

#include <cstddef>

namespace capmesh::bench {

struct MeshMeasures {
    size_t triangles = 0, nodes = 0;
    double gamma_mean = 0, gamma_min = 1;  // gamma = 2 inradius / circumradius, as in Gmsh
    double min_angle_deg = 180;
    double band_share = 0;      // distinct edges with length in [h/sqrt2, h sqrt2]
    size_t inverted = 0;        // against the surface normal, within a surface whose majority agrees
    size_t reversed_surfaces = 0;  // MSH surfaces whose triangles mostly face against the model's normal
    size_t unmatched_surfaces = 0; // MSH surfaces no model face lies under (not checked for inversion)
    size_t open_edges = 0;      // edges of one triangle
    size_t nonmanifold_edges = 0;
};

// `model` may be null: then no inversion check (inverted stays 0).
MeshMeasures measure_mesh(const SurfaceMesh& mesh, double h, const capmesh_kernel* kernel, const capmesh_model* model);

}  // namespace capmesh::bench
