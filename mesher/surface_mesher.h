// Meshing a whole model: edges once (shared), then every face, in parallel
// when the kernel allows concurrent queries. The result does not depend on
// the number of threads: faces are meshed independently and their new nodes
// are numbered in face order afterwards.
#pragma once

#include "advancing_front.h"
#include "edge_discretization.h"
#include "geom/kernel_view.h"
#include "size_field.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

struct MeshOptions {
    SizeOptions sizes;
    int threads = 1;
    int optimize_passes = 4;
    bool slide_edge_nodes = true;  // after the faces: edge nodes slide along their edges (edge_node_sliding.h)
    bool advancing_front = true;  // false: the refined initial mesh, optimized
    FrontOrder front_order = FrontOrder::layers;
    LayerOptions layers;             // the layers of §4.2 at collapsed sides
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
