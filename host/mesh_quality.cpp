#include "mesh_quality.h"

#include "geom/corner_angles.h"
#include "geom/kernel_view.h"
#include "geom/quality.h"

#include <algorithm>
#include <atomic>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <thread>

namespace capmesh::host {

using geom::P3;

namespace {

P3 point(const MeshData& m, int64_t n) {
    const auto& p = m.nodes[static_cast<size_t>(n)].p;
    return {p[0], p[1], p[2]};
}

// The angle at corner c of a triangle.
double angle_at(const P3& o, const P3& x, const P3& y) {
    const P3 u = geom::sub(x, o), v = geom::sub(y, o);
    const double nu = geom::norm(u), nv = geom::norm(v);
    if (!(nu > 0 && nv > 0)) return 0;
    return std::acos(std::clamp(geom::dot(u, v) / (nu * nv), -1.0, 1.0)) * 180 / M_PI;
}


// Mean (from the exact sum) and 1st percentile of one range of gammas.
void finish(QualityStats& s, double sum, float* begin, float* end) {
    const auto n = static_cast<size_t>(end - begin);
    if (n == 0) {
        s.min_angle_deg = s.gamma_min = s.gamma_p1 = 0;
        return;
    }
    s.gamma_mean = sum / static_cast<double>(n);
    float* k = begin + n / 100;
    std::nth_element(begin, k, end);
    s.gamma_p1 = *k;
}

}  // namespace

bool triangle_inverted(const MeshData& m, const capmesh_kernel& K, const capmesh_model* model, const capmesh_triangle& t,
                       const P3& a, const P3& b, const P3& c) {
    // Project the centroid, seeded by a face node's uv, and compare normals.
    const double centre[3] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    const double* seed = nullptr;
    for (int k = 0; k < 3; ++k) {
        const auto& n = m.nodes[static_cast<size_t>(t.nodes[k])];
        if (n.dim == CAPMESH_FACE && n.entity == t.face) seed = n.param;
    }
    const P3 n = geom::cross(geom::sub(b, a), geom::sub(c, a));
    // Against the normal at the projection from `from` (null: the kernel's
    // own search for the closest point); not inverted when there is none.
    auto against = [&](const double* from, bool& known) {
        capmesh_face_projection pr{};
        double normal[3];
        known = CAPMESH_SUCCEEDED(K.project_face(model, t.face, centre, from, &pr)) &&
                CAPMESH_SUCCEEDED(K.face_normal(model, t.face, pr.uv, normal));
        return known && n[0] * normal[0] + n[1] * normal[1] + n[2] * normal[2] <= 0;
    };
    bool known = false;
    if (!against(seed, known)) return false;
    // The seeded descent can land on the other sheet of a part thinner than
    // the triangle (near a blade's tip, the centroid of a triangle on one
    // side is about as close to the other): a triangle is inverted only
    // against its closest point, which the unseeded search finds. The
    // benchmark's evaluator asks that one for every triangle.
    bool closest_known = false;
    const bool inverted_at_closest = against(nullptr, closest_known);
    return closest_known ? inverted_at_closest : true;
}

namespace {

// Per triangle: inverted against the surface? The projections are most of
// the measure's time, and independent. Handed out in chunks as threads free
// up, since the cost per triangle varies (one without a face node needs the
// kernel's global search); the calling thread works too, its evaluators
// already built.
std::vector<char> inversion_flags(const MeshData& m, const capmesh_kernel& K, const capmesh_model* model, int threads) {
    std::vector<char> inverted(m.triangles.size(), 0);
    const size_t n = m.triangles.size();
    constexpr size_t kChunk = 256;
    std::atomic<size_t> next{0};
    auto run = [&] {
        for (size_t begin = next.fetch_add(kChunk); begin < n; begin = next.fetch_add(kChunk))
            for (size_t i = begin; i < std::min(n, begin + kChunk); ++i) {
                const auto& t = m.triangles[i];
                inverted[i] = triangle_inverted(m, K, model, t, point(m, t.nodes[0]), point(m, t.nodes[1]), point(m, t.nodes[2]));
            }
    };
    const size_t workers = K.thread_safety == CAPMESH_THREAD_CONCURRENT_QUERIES
                               ? std::min<size_t>(static_cast<size_t>(std::max(threads, 1)), n / 1000 + 1)
                               : 1;
    std::vector<std::thread> pool;
    for (size_t w = 1; w < workers; ++w) pool.emplace_back(run);
    run();
    for (auto& t : pool) t.join();
    return inverted;
}

}  // namespace

MeshQuality measure(const MeshData& m, const capmesh_kernel& K, const capmesh_model* model, double h, int threads) {
    MeshQuality q;
    q.inverted_flags = inversion_flags(m, K, model, threads);
    const std::vector<char>& inverted = q.inverted_flags;
    q.triangles = m.triangles.size();
    q.nodes = m.nodes.size();
    // Sharp corners of the model, by (face, vertex): the best angle a mesh
    // can keep there. Where two faces meet at a vertex between the same two
    // edges (the skins of a wing at its tip), one of them must split its
    // corner, or both would join the same two nodes and pinch the mesh: half
    // the corner is then the best.
    const auto corners = geom::face_corners(capmesh::KernelView(K, model));
    std::map<std::array<int, 3>, int> faces_at;  // (vertex, edges) -> faces
    auto corner_key = [](const geom::FaceCorner& c) {
        return std::array<int, 3>{c.vertex, std::min(c.edge_in, c.edge_out), std::max(c.edge_in, c.edge_out)};
    };
    for (const auto& c : corners) ++faces_at[corner_key(c)];
    std::map<std::pair<int, int>, double> corner;
    for (const auto& c : corners) {
        auto& a = corner.try_emplace({c.face, c.vertex}, 360).first->second;
        a = std::min(a, faces_at[corner_key(c)] > 1 ? c.angle_deg / 2 : c.angle_deg);
        q.sharpest_corner_deg = std::min(q.sharpest_corner_deg, c.angle_deg);
    }
    // Edge uses as a flat vector of 12-byte records, sorted afterwards (a
    // map of edges cost about 100 bytes per triangle, 16-byte records 48):
    // the host's peak memory on a mesh of 10^6 triangles is here.
#pragma pack(push, 4)
    struct HalfEdge {
        uint64_t key;     // smaller node << 32 | larger node
        int32_t face_and_direction;  // face * 2 + 1 when the triangle runs smaller -> larger
    };
#pragma pack(pop)
    static_assert(sizeof(HalfEdge) == 12);
    std::vector<HalfEdge> half_edges;
    half_edges.reserve(3 * m.triangles.size());
    // Nodes per face: a face's own interior nodes are counted once each by a
    // flag; the few other (face, node) pairs (boundary nodes, or a node of
    // another face) go through a sorted list.
    std::vector<char> counted(m.nodes.size(), 0);
    std::vector<std::pair<int32_t, uint32_t>> face_node_pairs;
    // Gammas as floats, grouped by face (counting sort), for the percentiles:
    // 4 bytes a triangle instead of a copy per face and one for all.
    std::map<int, size_t> face_start;
    for (const auto& t : m.triangles) ++face_start[t.face];
    {
        size_t offset = 0;
        for (auto& [f, start] : face_start) {
            const size_t count = start;
            start = offset;
            offset += count;
        }
    }
    std::map<int, size_t> face_fill = face_start;
    std::map<int, double> face_sum;
    std::vector<float> gammas(m.triangles.size());
    double sum_all = 0;
    for (size_t ti = 0; ti < m.triangles.size(); ++ti) {
        const auto& t = m.triangles[ti];
        const P3 p[3] = {point(m, t.nodes[0]), point(m, t.nodes[1]), point(m, t.nodes[2])};
        const double g = geom::gamma_quality(p[0], p[1], p[2]);
        QualityStats& f = q.faces[t.face];
        ++f.triangles;
        const bool inv = inverted[ti] != 0;
        bool small = false, forced = true;
        for (int c = 0; c < 3; ++c) {
            const double a = angle_at(p[c], p[(c + 1) % 3], p[(c + 2) % 3]);
            for (QualityStats* s : {static_cast<QualityStats*>(&q), &f}) {
                s->min_angle_deg = std::min(s->min_angle_deg, a);
                s->max_angle_deg = std::max(s->max_angle_deg, a);
            }
            if (a < kSmallAngleDeg) {
                small = true;
                // Forced: the angle sits at a model vertex whose corner on
                // this face is itself that sharp (with 20 % slack for chords).
                const auto& n = m.nodes[static_cast<size_t>(t.nodes[c])];
                const auto it = n.dim == CAPMESH_VERTEX ? corner.find({t.face, n.entity}) : corner.end();
                forced = forced && it != corner.end() && it->second < 1.2 * kSmallAngleDeg;
            }
        }
        q.small_angle_triangles += small;
        q.small_angle_forced += small && forced;
        for (QualityStats* s : {static_cast<QualityStats*>(&q), &f}) {
            s->gamma_min = std::min(s->gamma_min, g);
            s->inverted += inv;
        }
        gammas[face_fill[t.face]++] = static_cast<float>(g);
        face_sum[t.face] += g;
        sum_all += g;
        for (int e = 0; e < 3; ++e) {
            const auto x = static_cast<uint64_t>(t.nodes[e]), y = static_cast<uint64_t>(t.nodes[(e + 1) % 3]);
            half_edges.push_back({std::min(x, y) << 32 | std::max(x, y), t.face * 2 + (x < y ? 1 : 0)});
            const auto& n = m.nodes[static_cast<size_t>(x)];
            if (n.dim == CAPMESH_FACE && n.entity == t.face) {
                if (!counted[static_cast<size_t>(x)]) ++q.faces[t.face].nodes;
                counted[static_cast<size_t>(x)] = 1;
            } else {
                face_node_pairs.push_back({t.face, static_cast<uint32_t>(x)});
            }
        }
    }
    std::vector<char>().swap(counted);
    std::sort(half_edges.begin(), half_edges.end(), [](const HalfEdge& a, const HalfEdge& b) { return a.key < b.key; });
    std::sort(face_node_pairs.begin(), face_node_pairs.end());
    face_node_pairs.erase(std::unique(face_node_pairs.begin(), face_node_pairs.end()), face_node_pairs.end());
    for (const auto& [face, start] : face_start)
        finish(q.faces[face], face_sum[face], gammas.data() + start, gammas.data() + face_fill[face]);
    finish(q, sum_all, gammas.data(), gammas.data() + gammas.size());
    // Segments of the model's free edges (one face, not degenerate): the
    // mesh is open there by design.
    const capmesh::KernelView view(K, model);
    std::set<std::pair<int64_t, int64_t>> free_segments, missing_face_segments;
    std::set<int> missing;
    for (const auto& r : m.faces)
        if (!CAPMESH_SUCCEEDED(r.status)) missing.insert(r.face);
    q.missing_faces.assign(missing.begin(), missing.end());
    for (const auto& s : m.segments) {
        const std::pair<int64_t, int64_t> key{std::min(s.nodes[0], s.nodes[1]), std::max(s.nodes[0], s.nodes[1])};
        if (view.adjacent(CAPMESH_EDGE, s.edge, CAPMESH_COEDGE).size() == 1) free_segments.insert(key);
        if (!missing.empty())
            for (int f : view.adjacent(CAPMESH_EDGE, s.edge, CAPMESH_FACE))
                if (missing.count(f)) missing_face_segments.insert(key);
    }
    q.band_from_size_field = m.node_size.size() == m.nodes.size() && !m.nodes.empty();
    size_t in_band = 0, in_band_global = 0;
    std::map<int, std::pair<size_t, size_t>> face_band;  // in band, edges
    const double lo = 1 / std::sqrt(2.0), hi = std::sqrt(2.0);
    size_t edge_count = 0;
    for (size_t i = 0; i < half_edges.size();) {
        size_t j = i;
        struct {
            int forward = 0, backward = 0;
            int face = -1, second_face = -1;  // faces using it (for per-face band shares)
        } u;
        for (; j < half_edges.size() && half_edges[j].key == half_edges[i].key; ++j) {
            const int face = half_edges[j].face_and_direction >> 1;
            ((half_edges[j].face_and_direction & 1) ? u.forward : u.backward)++;
            if (u.face < 0) u.face = face;
            else if (u.face != face) u.second_face = face;
        }
        const std::pair<int64_t, int64_t> edge{static_cast<int64_t>(half_edges[i].key >> 32),
                                               static_cast<int64_t>(half_edges[i].key & 0xffffffffu)};
        i = j;
        ++edge_count;
        const int n = u.forward + u.backward;
        q.open_edges += n == 1;
        const bool beside_missing_face = n == 1 && missing_face_segments.count(edge);
        q.open_at_missing_faces += beside_missing_face;
        q.cracks += n == 1 && !free_segments.count(edge) && !beside_missing_face;
        q.nonmanifold_edges += n > 2;
        q.orientation_conflicts += n == 2 && (u.forward == 2 || u.backward == 2);
        const double length = geom::norm(geom::sub(point(m, edge.first), point(m, edge.second)));
        const double target = q.band_from_size_field
                                  ? 0.5 * (m.node_size[static_cast<size_t>(edge.first)] + m.node_size[static_cast<size_t>(edge.second)])
                                  : h;
        const bool ok = length >= lo * target && length <= hi * target;
        in_band += ok;
        for (int f : {u.face, u.second_face})
            if (f >= 0) {
                face_band[f].first += ok;
                ++face_band[f].second;
            }
        in_band_global += length >= lo * h && length <= hi * h;
    }
    q.edges = edge_count;
    for (const auto& [f, node] : face_node_pairs) ++q.faces[f].nodes;  // after the faces' own nodes
    for (auto& [f, s] : q.faces) {
        const auto& b = face_band[f];
        s.band_share = b.second ? static_cast<double>(b.first) / static_cast<double>(b.second) : 0;
    }
    if (q.edges) {
        q.band_share = static_cast<double>(in_band) / static_cast<double>(q.edges);
        q.band_share_global = static_cast<double>(in_band_global) / static_cast<double>(q.edges);
    }
    return q;
}

}  // namespace capmesh::host
