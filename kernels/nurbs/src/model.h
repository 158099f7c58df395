// The B-rep of a NURBS model: shared topology (vertices, edges, coedges,
// loops, faces, shells, regions) over exact rational B-spline geometry.
#pragma once

#include "nurbs_curve.h"
#include "nurbs_surface.h"
#include "projection.h"

#include <optional>
#include <string>
#include <vector>

namespace capmesh::nurbs {

struct Vertex {
    Vec3 p;
    std::string name;
};

struct Edge {
    std::optional<Curve3> curve;  // none for a degenerate edge
    double t0 = 0, t1 = 1;        // parameter range, t0 < t1
    int v0 = -1, v1 = -1;         // start and end vertex (equal when closed or degenerate)
    bool degenerate = false;      // flagged in the file, or of zero 3D length
    std::string name;
    std::vector<int> coedges;     // derived: every use
};

struct Coedge {
    int edge = -1;
    int sense = 1;   // +1: the loop walks increasing t
    Curve2 pcurve;   // uv of the face at the edge parameter t
    int loop = -1, face = -1;
    int seam_partner = -1;  // derived
};

struct Loop {
    std::vector<int> coedges;  // in loop order
    int face = -1;
};

// What the kernel knows about where a face's parametrization degenerates.
struct Singularity {
    enum Kind { kDegenerateEdge = 0, kCollapsedSide = 1, kCollapsedPoint = 2 } kind;
    int face = -1, edge = -1, side = -1;  // side: 0 umin, 1 umax, 2 vmin, 3 vmax
    Vec2 uv, uv_end;
    Vec3 p;
};

struct Face {
    NurbsSurface surface;
    int sense = 1;            // +1: outward normal = du x dv
    std::vector<int> loops;   // outer first
    std::string name;
    int shell = -1;           // derived
    ParamBox box{};           // derived: parametric box of the trimmed face
    bool closed_u = false;    // derived: periodic knots, or first and last pole rows coincide
    bool closed_v = false;
    std::vector<Singularity> singularities;  // derived
};

struct Shell {
    std::vector<int> faces;
    int region = -1;
};

struct Region {
    std::vector<int> shells;
};

struct Model {
    std::string source;        // file name or "<memory>", for messages
    double tolerance = 1e-7;   // model units
    double length_unit_m = 0;  // 0 = not stated
    std::vector<Vertex> vertices;
    std::vector<Edge> edges;
    std::vector<Coedge> coedges;
    std::vector<Loop> loops;
    std::vector<Face> faces;
    std::vector<Shell> shells;
    std::vector<Region> regions;

    // 3D point of an edge at t (the vertex for a degenerate edge).
    Vec3 edge_point(int edge, double t) const;
};

// Fills the derived fields (edge uses, seam partners, face boxes, shells when
// absent, degenerate flags of zero-length edges, singularities) and checks
// the geometric consistency of the topology. Nothing when valid, else where
// (a JSON pointer into the model file) and what.
MaybeProblem finalize_model(Model& model);

}  // namespace capmesh::nurbs
