// The afront mesher's public surface: options, result and mesh_surface().
// A parametric advancing-front surface mesher using 3D information, with
// semi-structured layers at parametric singularities (mesher/README.md maps
// the paper to the code). Meshing a whole model: edges once (shared), then
// every face, in parallel when the kernel allows concurrent queries. The
// result does not depend on the number of threads: faces are meshed
// independently and their new nodes are numbered in face order afterwards.
// Everything else under mesher/ is private to the library.
#pragma once

#include "geom/kernel_view.h"

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

using Metric3 = std::array<double, 9>;  // symmetric 3x3, row-major

// The isotropic metric of size h.
Metric3 isotropic(double h);

struct MetricBox {
    double lo[3], hi[3];
    Metric3 metric;
};

struct SizeOptions {
    double h = 0;                  // global target size; 0: 1/50 of the bounding-box diagonal
    double h_min = 0;              // smallest size; 0: h / 100
    double h_max = 0;              // largest size; 0: h (or the largest override)
    std::map<int, double> face_h;  // per-face target sizes
    std::map<int, double> edge_h;  // per-edge target sizes
    double chordal_tolerance = 0;  // > 0: the distance from chord to surface stays below it
    double max_angle_deg = 0;      // > 0: the surface turns at most this much per element
    double gradation = 1.2;        // > 1: sizes grow by at most (ratio - 1) per unit length; <= 1: off
    std::optional<Metric3> metric; // a constant anisotropic 3D metric
    std::vector<MetricBox> boxes;  // metrics applying inside boxes
};

// The layers built at one collapsed side of the face (paper §4.2).
struct SingularLayers {
    std::array<double, 3> apex{};   // the singular point
    double uv[2] = {0, 0};          // the middle of the collapsed side
    int layers = 0;                 // complete layers built there
};

struct LayerOptions {
    bool enabled = true;  // at every collapsed side (paper §4.2); off: the front alone meshes up to the singular points
    int max_layers = 20;  // at most this many at each collapsed side
};

// Which front edge goes next: the paper advises layers from the boundary
// (all edges of layer n before layer n + 1, shortest first within a layer);
// the classic alternative takes the shortest 3D edge of the whole front.
enum class FrontOrder { layers, shortest };

// The mesh of the whole model's nodes: one table, shared by all faces.
struct NodeTable {
    std::vector<std::array<double, 3>> p;
    std::vector<capmesh_kind> dim;  // CAPMESH_VERTEX, CAPMESH_EDGE or CAPMESH_FACE
    std::vector<int> entity;
    std::vector<double> param;      // t on an edge

    int add(const std::array<double, 3>& x, capmesh_kind d, int e, double t) {
        p.push_back(x);
        dim.push_back(d);
        entity.push_back(e);
        param.push_back(t);
        return static_cast<int>(p.size() - 1);
    }
    void truncate(size_t n) {
        p.resize(n);
        dim.resize(n);
        entity.resize(n);
        param.resize(n);
    }
};

struct MeshOptions {
    SizeOptions sizes;
    int threads = 1;
    int optimize_passes = 4;
    bool slide_edge_nodes = true;  // after the faces: edge nodes slide along their edges (model_optimizer.h)
    bool advancing_front = true;  // false: the refined initial mesh, optimized
    FrontOrder front_order = FrontOrder::layers;
    LayerOptions layers;             // the layers of §4.2 at collapsed sides
    bool ridges = true;              // mesh edges along the crests of ridges inside faces (surface_ridges.h)
    std::vector<int> faces;  // empty: all
};

struct FaceResult {
    int face = -1;
    bool ok = false;
    std::string error;  // why the face failed
    std::string rebuilt;  // empty when the face was built once; else why it was built again, and which mesh it kept
    int triangles = 0;
    double seconds = 0;
    std::vector<SingularLayers> singular;  // layers built at each collapsed side
    int ridge_edges = 0;  // mesh edges kept along ridges inside the face
    int chord_splits = 0;  // interior edges it shared with another face, split after the faces
};

struct SurfaceMesh {
    NodeTable nodes;
    std::vector<double> node_uv;  // 2 per node: uv for face nodes, (t, 0) for edge nodes
    std::vector<double> node_size;  // the size field's value at each node
    std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from the outward normal
    std::vector<int> triangle_face;
    std::vector<std::array<int, 2>> segments;  // along increasing edge parameter
    std::vector<int> segment_edge;
    std::vector<FaceResult> faces;
    double h = 0;  // the global target size used
};

struct MeshCallbacks {
    std::function<bool()> cancelled;                          // polled between faces
    std::function<void(double, const char*)> progress;        // fraction, stage
};

SurfaceMesh mesh_surface(const KernelView& k, const MeshOptions& options, const MeshCallbacks& callbacks = {});

}  // namespace capmesh::mesher
