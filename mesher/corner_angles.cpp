#include "corner_angles.h"

#include "quality.h"

#include <cmath>

namespace capmesh::mesher {

namespace {

// The coedge's direction along its loop at one end, mapped to 3D, and the
// uv-oriented normal there (du x dv, so that "left in uv" is "left in 3D").
bool end_direction(const KernelView& k, int coedge, bool at_start, P3& direction, P3& normal) {
    const capmesh_kernel& K = k.kernel();
    const auto ci = k.coedge(coedge);
    const auto ei = k.edge(ci.edge);
    const bool low = (ci.sense > 0) == at_start;
    const double t = low ? ei.t_range[0] : ei.t_range[1];
    capmesh_pcurve_eval pc{};
    if (!CAPMESH_SUCCEEDED(K.eval_pcurve(k.model(), coedge, t, 1, &pc))) return false;
    capmesh_surface_eval s{};
    if (!CAPMESH_SUCCEEDED(K.eval_face(k.model(), ci.face, pc.uv, 1, &s))) return false;
    const double du = ci.sense * pc.d1[0], dv = ci.sense * pc.d1[1];
    direction = {s.du[0] * du + s.dv[0] * dv, s.du[1] * du + s.dv[1] * dv, s.du[2] * du + s.dv[2] * dv};
    normal = cross(P3{s.du[0], s.du[1], s.du[2]}, P3{s.dv[0], s.dv[1], s.dv[2]});
    const double scale = norm(P3{s.du[0], s.du[1], s.du[2]}) * norm(P3{s.dv[0], s.dv[1], s.dv[2]});
    return norm(direction) > 0 && norm(normal) > 1e-9 * scale;
}

}  // namespace

std::vector<FaceCorner> face_corners(const KernelView& k) {
    std::vector<FaceCorner> out;
    const double pi = std::acos(-1.0);
    for (int f = 0; f < k.count(CAPMESH_FACE); ++f)
        for (int l : k.adjacent(CAPMESH_FACE, f, CAPMESH_LOOP)) {
            const auto coedges = k.adjacent(CAPMESH_LOOP, l, CAPMESH_COEDGE);
            const size_t n = coedges.size();
            for (size_t i = 0; i < n; ++i) {
                const int in = coedges[i], next = coedges[(i + 1) % n];
                if (n < 2 || k.edge(k.coedge(in).edge).degenerate || k.edge(k.coedge(next).edge).degenerate) continue;
                P3 d_in, d_out, n_in, n_out;
                if (!end_direction(k, in, false, d_in, n_in) || !end_direction(k, next, true, d_out, n_out)) continue;
                const P3 nrm = n_out;
                const double turn = std::atan2(dot(nrm, cross(d_in, d_out)) / norm(nrm), dot(d_in, d_out));
                const auto ci = k.coedge(next);
                const auto ei = k.edge(ci.edge);
                FaceCorner c;
                c.face = f;
                c.vertex = ci.sense > 0 ? ei.start_vertex : ei.end_vertex;
                c.angle_deg = (pi - turn) * 180 / pi;
                out.push_back(c);
            }
        }
    return out;
}

}  // namespace capmesh::mesher
