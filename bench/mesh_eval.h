// The benchmark's one evaluator: every tool's mesh is measured here, the same
// way, against the same CAD model; the tools' own reports are not used. It
// reads the mesh as written (a Gmsh MSH file), matches each MSH surface to
// the model face it lies on by projection (so no tool's face numbering is
// trusted), and judges it with geom/mesh_judge, as the host judges its own
// runs: a second look, through the file, at what the host said.
#pragma once

#include "msh_reader.h"

#include "geom/mesh_judge.h"

#include <capmesh/kernel.h>

#include <cstddef>
#include <vector>

namespace capmesh::bench {

struct MeshMeasures {
    size_t triangles = 0, nodes = 0;
    double gamma_mean = 0, gamma_min = 1;  // gamma = 2 inradius / circumradius, as in Gmsh
    double min_angle_deg = 180;
    double band_share = 0;      // distinct edges with length in [h/sqrt2, h sqrt2]
    size_t inverted = 0;        // against the surface normal, within a surface whose majority agrees
    size_t reversed_surfaces = 0;  // MSH surfaces whose triangles mostly face against the model's normal
    size_t unmatched_surfaces = 0; // MSH surfaces no model face lies under (not judged)
    size_t open_edges = 0;      // edges of one triangle
    size_t nonmanifold_edges = 0;
    std::vector<geom::Defect> defects;  // the judgement's (empty: a clean mesh); only with a model
};

// `model` may be null: then only the counts and shapes (no inversion, no defects).
// `min_size` 0 means h / 100, the host's default.
MeshMeasures measure_mesh(const SurfaceMesh& mesh, double h, const capmesh_kernel* kernel, const capmesh_model* model,
                          double min_size = 0, int threads = 1);

}  // namespace capmesh::bench
