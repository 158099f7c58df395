#include "initial_mesh.h"
#include "surface_eval.h"

#include "constrained_triangulation.h"
#include "parametric_refinement.h"

#include <cmath>

namespace capmesh::mesher {

double face_point_size(const KernelView& k, const SizeField& sizes, const Gradation& gradation, int face,
                       const double uv[2]) {
    const capmesh_kernel& K = k.kernel();
    const capmesh_surface_eval s = eval_surface(k, face, uv, 1);
    capmesh_curvature kc{};
    const bool has_k = K.face_curvature && K.face_curvature(k.model(), face, uv, &kc) == CAPMESH_OK;
    const double h = sizes.tangent_size(face, -1, s.p, has_k ? &kc : nullptr, s.du, s.dv);
    return gradation.apply(s.p, h);
}

EdgeLength face_edge_length(const KernelView& k, int face, const SizeField& sizes, const Gradation& gradation) {
    return [&k, face, &sizes, &gradation](const double* a, const double* b) {
        const double mid[2] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
        const capmesh_surface_eval s = eval_surface(k, face, mid, 1);
        const double du = b[0] - a[0], dv = b[1] - a[1];
        double d3 = 0;
        for (int c = 0; c < 3; ++c) d3 += std::pow(s.du[c] * du + s.dv[c] * dv, 2);
        return std::sqrt(d3) / face_point_size(k, sizes, gradation, face, mid);
    };
}

void evaluate_new_vertices(const KernelView& k, FaceMesh& fm, int first) {
    fm.node.resize(static_cast<size_t>(fm.uv.vertex_count()), -1);
    fm.xyz.resize(static_cast<size_t>(fm.uv.vertex_count()), {0, 0, 0});
    for (int v = first; v < fm.uv.vertex_count(); ++v) {
        const capmesh_surface_eval s = eval_surface(k, fm.face, fm.uv.uv(v), 0);
        fm.xyz[static_cast<size_t>(v)] = {s.p[0], s.p[1], s.p[2]};
    }
}

FaceMesh initial_face_mesh(const KernelView& k, int face, const FaceBoundary& boundary, const NodeTable& nodes,
                           const SizeField& sizes, const Gradation& gradation, bool refine) {
    FaceMesh fm;
    fm.face = face;
    fm.sense = k.face(face).sense < 0 ? -1 : 1;
    std::vector<std::vector<int>> loops;
    for (const auto& loop : boundary.loops) {
        std::vector<int> ids;
        for (const BoundaryNode& b : loop) {
            ids.push_back(fm.uv.add_vertex(b.uv[0], b.uv[1]));
            fm.node.push_back(b.node);
            fm.xyz.push_back(nodes.p[static_cast<size_t>(b.node)]);
        }
        loops.push_back(std::move(ids));
    }
    fm.boundary_vertices = fm.uv.vertex_count();
    triangulate_domain(fm.uv, loops);
    // The bounding-box corners the triangulation added are not part of the face.
    while (static_cast<int>(fm.node.size()) < fm.uv.vertex_count()) {
        fm.node.push_back(-1);
        fm.xyz.push_back({0, 0, 0});
    }
    const int budget = 4 * fm.uv.vertex_count() + 200000;
    if (refine) refine_longest_shortest(fm.uv, face_edge_length(k, face, sizes, gradation), budget);
    evaluate_new_vertices(k, fm, fm.boundary_vertices + 4);
    return fm;
}

}  // namespace capmesh::mesher
