#include "mesh_quality.h"

#include "quality.h"

#include <algorithm>
#include <map>

namespace capmesh::host {

using mesher::P3;

MeshQuality measure(const MeshData& m, const capmesh_kernel& K, const capmesh_model* model) {
    MeshQuality q;
    q.triangles = m.triangles.size();
    q.nodes = m.nodes.size();
    std::map<std::pair<int64_t, int64_t>, int> uses;
    double sum = 0;
    for (const auto& t : m.triangles) {
        const P3 a{m.nodes[static_cast<size_t>(t.nodes[0])].p[0], m.nodes[static_cast<size_t>(t.nodes[0])].p[1], m.nodes[static_cast<size_t>(t.nodes[0])].p[2]};
        const P3 b{m.nodes[static_cast<size_t>(t.nodes[1])].p[0], m.nodes[static_cast<size_t>(t.nodes[1])].p[1], m.nodes[static_cast<size_t>(t.nodes[1])].p[2]};
        const P3 c{m.nodes[static_cast<size_t>(t.nodes[2])].p[0], m.nodes[static_cast<size_t>(t.nodes[2])].p[1], m.nodes[static_cast<size_t>(t.nodes[2])].p[2]};
        const double g = mesher::gamma_quality(a, b, c);
        sum += g;
        q.gamma_min = std::min(q.gamma_min, g);
        q.min_angle_deg = std::min(q.min_angle_deg, mesher::min_angle_deg(a, b, c));
        for (int e = 0; e < 3; ++e) {
            const int64_t x = t.nodes[e], y = t.nodes[(e + 1) % 3];
            ++uses[{std::min(x, y), std::max(x, y)}];
        }
        // Against the surface: project the centroid, seeded by a face node's uv.
        const double centre[3] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
        const double* seed = nullptr;
        for (int k = 0; k < 3; ++k) {
            const auto& n = m.nodes[static_cast<size_t>(t.nodes[k])];
            if (n.dim == CAPMESH_FACE && n.entity == t.face) seed = n.param;
        }
        capmesh_face_projection pr{};
        double normal[3];
        if (CAPMESH_SUCCEEDED(K.project_face(model, t.face, centre, seed, &pr)) &&
            CAPMESH_SUCCEEDED(K.face_normal(model, t.face, pr.uv, normal))) {
            const P3 n = mesher::cross(mesher::sub(b, a), mesher::sub(c, a));
            if (n[0] * normal[0] + n[1] * normal[1] + n[2] * normal[2] <= 0) ++q.inverted;
        }
    }
    if (q.triangles) q.gamma_mean = sum / static_cast<double>(q.triangles);
    else q.min_angle_deg = 0, q.gamma_min = 0;
    for (const auto& [edge, n] : uses) {
        q.open_edges += n == 1;
        q.nonmanifold_edges += n > 2;
    }
    return q;
}

}  // namespace capmesh::host
