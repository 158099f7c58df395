#include "mesh_eval.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>
#include <vector>

namespace capmesh::bench {
namespace {

using P3 = std::array<double, 3>;

P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P3 cross(const P3& a, const P3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const P3& a) { return std::sqrt(dot(a, a)); }

// 16 A^2 / (a b c (a + b + c)) = 2 r / R.
double gamma_of(const P3& a, const P3& b, const P3& c) {
    const double la = norm(sub(b, c)), lb = norm(sub(c, a)), lc = norm(sub(a, b));
    const double area2 = norm(cross(sub(b, a), sub(c, a)));  // 2A
    const double d = la * lb * lc * (la + lb + lc);
    return d > 0 ? 4 * area2 * area2 / d : 0;
}

double angle_deg(const P3& at, const P3& p, const P3& q) {
    const P3 u = sub(p, at), v = sub(q, at);
    return std::atan2(norm(cross(u, v)), dot(u, v)) * 180 / M_PI;
}

bool inside_box(const double box[6], const P3& p, double pad) {
    for (int i = 0; i < 3; ++i)
        if (p[i] < box[i] - pad || p[i] > box[i + 3] + pad) return false;
    return true;
}

// The model face an MSH surface lies on: the face closest to a few of its
// triangles' centroids (faces whose box is far are not tried).
int match_face(const capmesh_kernel& K, const capmesh_model* model, const std::vector<P3>& samples,
               const std::vector<std::array<double, 6>>& boxes, double pad) {
    int best = -1;
    double best_sum = INFINITY;
    for (int f = 0; f < static_cast<int>(boxes.size()); ++f) {
        double sum = 0;
        for (const P3& p : samples) {
            if (!inside_box(boxes[static_cast<size_t>(f)].data(), p, pad)) {
                sum = INFINITY;
                break;
            }
            capmesh_face_projection pr{};
            if (!CAPMESH_SUCCEEDED(K.project_face(model, f, p.data(), nullptr, &pr))) {
                sum = INFINITY;
                break;
            }
            sum += pr.distance;
        }
        if (sum < best_sum) best_sum = sum, best = f;
    }
    return best;
}

}  // namespace

MeshMeasures measure_mesh(const SurfaceMesh& m, double h, const capmesh_kernel* K, const capmesh_model* model) {
    MeshMeasures r;
    r.triangles = m.triangles.size();
    r.nodes = m.nodes.size();
    const double lo = h / std::sqrt(2.0), hi = h * std::sqrt(2.0);
    std::unordered_map<uint64_t, int> uses;
    uses.reserve(m.triangles.size() * 2);
    double gamma_sum = 0;
    for (const auto& t : m.triangles) {
        const P3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
        const double g = gamma_of(a, b, c);
        gamma_sum += g;
        r.gamma_min = std::min(r.gamma_min, g);
        r.min_angle_deg = std::min({r.min_angle_deg, angle_deg(a, b, c), angle_deg(b, c, a), angle_deg(c, a, b)});
        for (int e = 0; e < 3; ++e) {
            const uint64_t x = t[static_cast<size_t>(e)], y = t[static_cast<size_t>((e + 1) % 3)];
            ++uses[std::min(x, y) << 32 | std::max(x, y)];
        }
    }
    if (r.triangles) r.gamma_mean = gamma_sum / static_cast<double>(r.triangles);
    else r.gamma_min = 0, r.min_angle_deg = 0;
    size_t in_band = 0;
    for (const auto& [key, n] : uses) {
        const double l = norm(sub(m.nodes[key >> 32], m.nodes[key & 0xffffffffu]));
        in_band += l >= lo && l <= hi;
        r.open_edges += n == 1;
        r.nonmanifold_edges += n > 2;
    }
    if (!uses.empty()) r.band_share = static_cast<double>(in_band) / static_cast<double>(uses.size());
    if (!K || !model) return r;

    // Inversion: each triangle's normal against the model's oriented normal
    // at the point of its face closest to the centroid.
    int32_t faces = 0;
    K->count(model, CAPMESH_FACE, &faces);
    std::vector<std::array<double, 6>> boxes(static_cast<size_t>(std::max(0, faces)));
    for (int f = 0; f < faces; ++f) K->bounding_box(model, capmesh_entity{CAPMESH_FACE, f}, boxes[static_cast<size_t>(f)].data());
    std::map<int, std::vector<size_t>> by_surface;
    for (size_t i = 0; i < m.triangles.size(); ++i) by_surface[m.surface[i]].push_back(i);
    auto centroid = [&](size_t i) {
        const auto& t = m.triangles[i];
        P3 c{};
        for (int k = 0; k < 3; ++k)
            for (int d = 0; d < 3; ++d) c[static_cast<size_t>(d)] += m.nodes[t[static_cast<size_t>(k)]][static_cast<size_t>(d)] / 3;
        return c;
    };
    for (const auto& [tag, list] : by_surface) {
        std::vector<P3> samples;
        const size_t n_samples = std::min<size_t>(5, list.size());
        for (size_t s = 0; s < n_samples; ++s) samples.push_back(centroid(list[s * list.size() / n_samples]));
        const int face = match_face(*K, model, samples, boxes, h);
        if (face < 0) {
            ++r.unmatched_surfaces;
            continue;
        }
        size_t against = 0;
        for (size_t i : list) {
            const auto& t = m.triangles[i];
            const P3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
            const P3 centre = centroid(i);
            const P3 n = cross(sub(b, a), sub(c, a));
            // Against the normal at the projection of the centroid from
            // `seed` (null: the kernel's search for the true closest point).
            auto disagrees = [&](const double* seed) {
                capmesh_face_projection pr{};
                double normal[3];
                if (!CAPMESH_SUCCEEDED(K->project_face(model, face, centre.data(), seed, &pr)) ||
                    !CAPMESH_SUCCEEDED(K->face_normal(model, face, pr.uv, normal)))
                    return false;
                return dot(n, P3{normal[0], normal[1], normal[2]}) <= 0;
            };
            if (!disagrees(nullptr)) continue;
            // Near a thin part's sharp edge (the blade's trailing edge), the
            // centroid of a good triangle can be closest to the other sheet.
            // It is inverted only if the surface disagrees with it on its own
            // sheet too: from each node's foot point, the centroid's nearby
            // foot point. The host judges its own meshes the same way, from
            // the nodes' uv.
            bool own_sheet_agrees = false;
            for (const P3* node : {&a, &b, &c}) {
                capmesh_face_projection foot{};
                if (CAPMESH_SUCCEEDED(K->project_face(model, face, node->data(), nullptr, &foot)) && !disagrees(foot.uv)) {
                    own_sheet_agrees = true;
                    break;
                }
            }
            against += !own_sheet_agrees;
        }
        // A surface meshed the other way round as a whole is an orientation
        // choice, not a fold: its inverted triangles are the ones facing out.
        if (2 * against > list.size()) {
            ++r.reversed_surfaces;
            r.inverted += list.size() - against;
        } else {
            r.inverted += against;
        }
    }
    return r;
}

}  // namespace capmesh::bench
