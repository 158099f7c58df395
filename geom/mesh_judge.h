// What a surface mesh must be, for any mesher, judged from its geometry and
// the CAD model alone: every triangle facing the way its face does, no two
// triangles crossing, watertight where the model is closed, every face
// covered and bounded by its own edges, and no triangle under the small
// angle that the model does not force. The host's verdict on every run and
// the benchmark's evaluator of every tool's mesh both come from here.
#pragma once

#include "geom/kernel_view.h"
#include "geom/quality.h"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace capmesh::geom {

// A surface mesh as points and triangles, each triangle on one model face.
struct MeshSoup {
    std::vector<P3> points;
    std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise seen from outside
    std::vector<int32_t> face;                       // per triangle, the model face it lies on
    // Optional, per point: the face whose (u, v) `uv` gives (-1: none). Only
    // makes the inversion test cheaper; the verdict does not depend on it.
    std::vector<int32_t> uv_face;
    std::vector<std::array<double, 2>> uv;
};

struct JudgeOptions {
    double size = 0;      // the global target size h: spacing of edge samples, quadrature
    double min_size = 0;  // the run's minimum size: a face narrower than half of it forces slivers
    int threads = 1;      // the kernel's concurrency permitting
    std::vector<int> reported_missing;  // faces the mesher said it could not mesh
};

// Where a defect is worst: the face and a point.
struct Place {
    int face = -1;
    P3 point{};
};

// One class of defect: how many, and the worst one.
struct Defect {
    std::string name;   // "inverted", "crack", ... (see mesh_judge.cpp and README)
    std::string label;  // what is counted, in words: "inverted triangles"
    std::string one;    // the same for a count of one: "inverted triangle"
    size_t count = 0;
    Place worst;
    std::string what;   // the worst one's figure, e.g. "angle 2.31 deg"
};

struct FaceCoverage {
    std::optional<double> model_area;  // from the kernel; nothing when it cannot be integrated
    double mesh_area = 0, allowance = 0;
    size_t off_boundary = 0;  // boundary edges of the face's mesh not on the face's model edges
    size_t uncovered = 0;     // samples of the face's model edges no boundary edge of its mesh follows
};

struct Judgement {
    std::vector<char> inverted;  // per triangle
    size_t inverted_count = 0;
    size_t open_edges = 0;              // edges of one triangle
    size_t free_edges = 0;              // of which on a model edge used by one face (open by design)
    size_t open_at_missing_faces = 0;   // of which on an edge of a face missing from the mesh
    size_t cracks = 0;                  // of which neither
    size_t nonmanifold_edges = 0;       // edges of more than two triangles
    size_t nonmanifold_in_model = 0;    // of which on a model edge of more than two faces
    size_t orientation_conflicts = 0;   // edges two triangles run the same way
    size_t edges = 0;                   // distinct mesh edges
    size_t self_intersections = 0;      // pairs of crossing triangles, but:
    size_t self_intersections_in_model = 0;  // pairs where the model's own faces cross or touch
    size_t small_angle = 0;             // triangles with an angle under kSmallAngleDeg
    size_t small_forced_by_corners = 0; // of which every such angle sits in a model corner that sharp
    size_t small_forced_by_width = 0;   // of which the rest lie where the face is narrower than min_size / 2
    size_t off_boundary = 0, uncovered = 0, area_mismatches = 0, area_unchecked = 0;
    std::vector<int> missing_faces;     // reported by the mesher, or with no triangle
    double sharpest_corner_deg = 360;
    double min_size = 0;
    std::map<int, FaceCoverage> faces;
    std::vector<Defect> defects;        // the classes that make a mesh degraded, only those present
};

Judgement judge_mesh(const MeshSoup& mesh, const KernelView& k, const JudgeOptions& options);

}  // namespace capmesh::geom
