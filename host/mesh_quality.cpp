#include "mesh_quality.h"

#include "geom/quality.h"

#include <algorithm>
#include <cmath>

namespace capmesh::host {

using geom::P3;

namespace {

P3 point(const MeshData& m, int64_t n) {
    const auto& p = m.nodes[static_cast<size_t>(n)].p;
    return {p[0], p[1], p[2]};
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

geom::MeshSoup soup_of(const MeshData& m) {
    geom::MeshSoup s;
    s.points.reserve(m.nodes.size());
    s.uv_face.reserve(m.nodes.size());
    s.uv.reserve(m.nodes.size());
    for (const auto& n : m.nodes) {
        s.points.push_back({n.p[0], n.p[1], n.p[2]});
        s.uv_face.push_back(n.dim == CAPMESH_FACE ? n.entity : -1);
        s.uv.push_back({n.param[0], n.param[1]});
    }
    s.triangles.reserve(m.triangles.size());
    s.face.reserve(m.triangles.size());
    for (const auto& t : m.triangles) {
        s.triangles.push_back({static_cast<uint32_t>(t.nodes[0]), static_cast<uint32_t>(t.nodes[1]), static_cast<uint32_t>(t.nodes[2])});
        s.face.push_back(t.face);
    }
    return s;
}

}  // namespace

MeshQuality measure(const MeshData& m, const capmesh::KernelView& view, double h, double min_size, int threads) {
    MeshQuality q;
    geom::JudgeOptions options;
    options.size = h;
    options.min_size = min_size;
    options.threads = threads;
    for (const auto& r : m.faces)
        if (!CAPMESH_SUCCEEDED(r.status)) options.reported_missing.push_back(r.face);
    q.judged = geom::judge_mesh(soup_of(m), view, options);
    const std::vector<char>& inverted = q.judged.inverted;
    q.triangles = m.triangles.size();
    q.nodes = m.nodes.size();
    q.inverted = q.judged.inverted_count;
    q.edges = q.judged.edges;
    // Gammas as floats, grouped by face (counting sort), for the percentiles.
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
    std::vector<char> counted(m.nodes.size(), 0);
    std::vector<std::pair<int32_t, uint32_t>> face_node_pairs;
    double sum_all = 0;
    for (size_t ti = 0; ti < m.triangles.size(); ++ti) {
        const auto& t = m.triangles[ti];
        const P3 p[3] = {point(m, t.nodes[0]), point(m, t.nodes[1]), point(m, t.nodes[2])};
        const double g = geom::gamma_quality(p[0], p[1], p[2]);
        QualityStats& f = q.faces[t.face];
        ++f.triangles;
        f.area += 0.5 * geom::norm(geom::cross(geom::sub(p[1], p[0]), geom::sub(p[2], p[0])));
        for (int c = 0; c < 3; ++c) {
            const P3 u = geom::sub(p[(c + 1) % 3], p[c]), v = geom::sub(p[(c + 2) % 3], p[c]);
            const double a = std::atan2(geom::norm(geom::cross(u, v)), geom::dot(u, v)) * 180 / M_PI;
            for (QualityStats* s : {static_cast<QualityStats*>(&q), &f}) {
                s->min_angle_deg = std::min(s->min_angle_deg, a);
                s->max_angle_deg = std::max(s->max_angle_deg, a);
            }
            // Nodes per face: a face's own interior nodes by a flag, the few
            // other (face, node) pairs through a sorted list.
            const auto x = static_cast<uint32_t>(t.nodes[c]);
            const auto& n = m.nodes[x];
            if (n.dim == CAPMESH_FACE && n.entity == t.face) {
                if (!counted[x]) ++f.nodes;
                counted[x] = 1;
            } else {
                face_node_pairs.push_back({t.face, x});
            }
        }
        f.gamma_min = std::min(f.gamma_min, g);
        q.gamma_min = std::min(q.gamma_min, g);
        f.inverted += inverted[ti] != 0;
        gammas[face_fill[t.face]++] = static_cast<float>(g);
        face_sum[t.face] += g;
        sum_all += g;
    }
    std::sort(face_node_pairs.begin(), face_node_pairs.end());
    face_node_pairs.erase(std::unique(face_node_pairs.begin(), face_node_pairs.end()), face_node_pairs.end());
    for (const auto& [f, node] : face_node_pairs) ++q.faces[f].nodes;
    for (const auto& [face, start] : face_start)
        finish(q.faces[face], face_sum[face], gammas.data() + start, gammas.data() + face_fill[face]);
    finish(q, sum_all, gammas.data(), gammas.data() + gammas.size());
    // Edge lengths against the target: the mesher's node sizes, or h.
    q.band_from_size_field = m.node_size.size() == m.nodes.size() && !m.nodes.empty();
    std::vector<uint64_t> keys;
    keys.reserve(3 * m.triangles.size());
    for (const auto& t : m.triangles)
        for (int e = 0; e < 3; ++e) {
            const auto x = static_cast<uint64_t>(t.nodes[e]), y = static_cast<uint64_t>(t.nodes[(e + 1) % 3]);
            keys.push_back(std::min(x, y) << 32 | std::max(x, y));
        }
    std::vector<std::pair<uint64_t, int>> edge_face(keys.size());
    for (size_t i = 0; i < keys.size(); ++i) edge_face[i] = {keys[i], m.triangles[i / 3].face};
    std::vector<uint64_t>().swap(keys);
    std::sort(edge_face.begin(), edge_face.end());
    const double lo = 1 / std::sqrt(2.0), hi = std::sqrt(2.0);
    size_t in_band = 0, in_band_global = 0, edge_count = 0;
    std::map<int, std::pair<size_t, size_t>> face_band;  // in band, edges
    for (size_t i = 0; i < edge_face.size();) {
        size_t j = i;
        const uint64_t key = edge_face[i].first;
        const auto a = static_cast<int64_t>(key >> 32), b = static_cast<int64_t>(key & 0xffffffffu);
        const double length = geom::norm(geom::sub(point(m, a), point(m, b)));
        const double target = q.band_from_size_field
                                  ? 0.5 * (m.node_size[static_cast<size_t>(a)] + m.node_size[static_cast<size_t>(b)])
                                  : h;
        const bool ok = length >= lo * target && length <= hi * target;
        for (; j < edge_face.size() && edge_face[j].first == key;) {
            const int face = edge_face[j].second;
            size_t uses = 0;
            for (; j < edge_face.size() && edge_face[j].first == key && edge_face[j].second == face; ++j) ++uses;
            face_band[face].first += ok;
            ++face_band[face].second;
            if (uses == 1) q.faces[face].perimeter += length;
        }
        in_band += ok;
        in_band_global += length >= lo * h && length <= hi * h;
        ++edge_count;
        i = j;
    }
    double wide_sum = 0;
    size_t wide_triangles = 0;
    for (auto& [f, s] : q.faces) {
        const auto& b = face_band[f];
        s.band_share = b.second ? static_cast<double>(b.first) / static_cast<double>(b.second) : 0;
        if (s.perimeter > 0 && 4 * s.area < kWideFaceSizes * h * s.perimeter) continue;
        ++q.wide_faces;
        wide_sum += face_sum[f];
        wide_triangles += s.triangles;
    }
    if (wide_triangles) q.gamma_mean_wide = wide_sum / static_cast<double>(wide_triangles);
    if (edge_count) {
        q.band_share = static_cast<double>(in_band) / static_cast<double>(edge_count);
        q.band_share_global = static_cast<double>(in_band_global) / static_cast<double>(edge_count);
    }
    return q;
}

}  // namespace capmesh::host
