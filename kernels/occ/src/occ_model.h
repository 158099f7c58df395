// An OpenCASCADE shape seen through capmesh's topology: stable indices from
// indexed maps, loops in order, coedges with their sense and pcurve (two per
// seam), degenerate edges, and per-thread evaluators (OCC adaptors cache
// state and must not be shared between threads).
#pragma once

#include "occ_surface.h"

#include <capmesh/kernel.h>

#include <BRepAdaptor_Curve.hxx>
#include <Geom2dAdaptor_Curve.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace capmesh::occ {

struct FaceRec {
    TopoDS_Face face;          // as in the shape (its orientation gives the sense)
    std::vector<int> loops;    // outer first
    int sense = 1;
    double u0 = 0, u1 = 0, v0 = 0, v1 = 0;  // BRepTools::UVBounds
    bool periodic_u = false, periodic_v = false;
    double period_u = 0, period_v = 0;
    capmesh_geometry_type type = CAPMESH_GEOM_OTHER;
    double tolerance = 0;
    int shell = -1;
};

struct EdgeRec {
    TopoDS_Edge edge;  // FORWARD
    int v0 = -1, v1 = -1;
    double t0 = 0, t1 = 0;
    bool degenerate = false;
    capmesh_geometry_type type = CAPMESH_GEOM_OTHER;
    double tolerance = 0;
    std::vector<int> coedges;
};

struct CoedgeRec {
    int edge = -1, loop = -1, face = -1;
    int sense = 1;
    int seam_partner = -1;
    TopoDS_Edge oriented;  // the edge with its orientation in the face: selects the pcurve side
    // The file's pcurve strays from the edge at equal parameter by more than
    // the tolerances (not SameParameter, or fitted through a few points by
    // the translator): its uv comes from projecting the edge's point, seeded
    // by the pcurve's.
    bool reproject = false;
};

struct LoopRec {
    std::vector<int> coedges;
    int face = -1;
};

class OccModel;

// The evaluators one thread uses on one model, built lazily.
struct ThreadCache {
    explicit ThreadCache(const OccModel& m);
    FaceSurface& surface(int face);
    BRepAdaptor_Curve& curve(int edge);
    Geom2dAdaptor_Curve& pcurve(int coedge);
    ShapeAnalysis_Surface& analysis(int face);
    // Points of the face's surface on a regular grid over its parameter box,
    // as x, y, z, u, v: the start of a global closest-point search.
    const std::vector<std::array<double, 5>>& samples(int face);

private:
    const OccModel& model_;
    std::vector<std::unique_ptr<FaceSurface>> surfaces_;
    std::vector<std::unique_ptr<BRepAdaptor_Curve>> curves_;
    std::vector<std::unique_ptr<Geom2dAdaptor_Curve>> pcurves_;
    std::vector<std::unique_ptr<ShapeAnalysis_Surface>> analyses_;
    std::vector<std::vector<std::array<double, 5>>> samples_;
};

class OccModel {
public:
    // `native_bsplines`: B-spline faces are evaluated by capmesh's NURBS code
    // where it agrees with OCC's (occ_surface.h).
    OccModel(const TopoDS_Shape& shape, std::string file_unit, double length_unit_m, bool native_bsplines = true);

    std::vector<FaceRec> faces;
    std::vector<EdgeRec> edges;
    std::vector<CoedgeRec> coedges;
    std::vector<LoopRec> loops;
    std::vector<std::vector<int>> shell_faces, region_shells, vertex_edges;
    std::vector<int> shell_region;
    TopTools_IndexedMapOfShape vertex_map, edge_map, face_map, shell_map, solid_map;
    std::string file_unit;
    double length_unit_m = 0;
    double bbox[6] = {0, 0, 0, 0, 0, 0};
    double tolerance = 0;
    bool native_bsplines = true;

    // This thread's evaluators for this model.
    ThreadCache& cache() const;

private:
    uint64_t serial_;  // unique per model, keys the thread-local lookup
    mutable std::mutex mutex_;
    mutable std::vector<std::unique_ptr<ThreadCache>> caches_;
};

}  // namespace capmesh::occ
