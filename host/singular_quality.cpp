#include "singular_quality.h"

#include "geom/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace capmesh::host {

using geom::P3;

NearSingularity measure_near(const MeshData& m, const std::vector<char>& inverted, const P3& point, double h,
                             double radius, std::vector<char>* near_flags) {
    NearSingularity out;
    auto at = [&](int64_t n) {
        const auto& p = m.nodes[static_cast<size_t>(n)].p;
        return P3{p[0], p[1], p[2]};
    };
    // The radius is in units of the target size at the point: the size at
    // the node nearest to it when the mesher reports sizes.
    if (m.node_size.size() == m.nodes.size() && !m.nodes.empty()) {
        double nearest = std::numeric_limits<double>::infinity();
        double local = h;
        for (size_t n = 0; n < m.nodes.size(); ++n) {
            const double d = geom::norm(geom::sub(at(static_cast<int64_t>(n)), point));
            if (d < nearest) nearest = d, local = m.node_size[n];
        }
        if (local > 0) radius *= local / h;
    }
    std::set<int64_t> nodes;
    double gamma_sum = 0, gamma_away_sum = 0;
    size_t away = 0;
    out.min_angle_deg = out.apex_min_angle_deg = out.min_angle_away_deg = 180;
    out.gamma_min = 1;
    // A node at the point: within a millionth of the size of it.
    const double at_point = 1e-6 * h;
    for (size_t ti = 0; ti < m.triangles.size(); ++ti) {
        const auto& t = m.triangles[ti];
        const P3 p[3] = {at(t.nodes[0]), at(t.nodes[1]), at(t.nodes[2])};
        if (std::none_of(p, p + 3, [&](const P3& q) { return geom::norm(geom::sub(q, point)) <= radius; })) continue;
        ++out.triangles;
        if (near_flags) (*near_flags)[ti] = 1;
        const double g = geom::gamma_quality(p[0], p[1], p[2]);
        gamma_sum += g;
        out.gamma_min = std::min(out.gamma_min, g);
        out.min_angle_deg = std::min(out.min_angle_deg, geom::min_angle_deg(p[0], p[1], p[2]));
        out.inverted += ti < inverted.size() && inverted[ti] != 0;
        int apex = -1;
        for (int c = 0; c < 3; ++c)
            if (geom::norm(geom::sub(p[c], point)) <= at_point) apex = c;
        for (int c = 0; c < 3; ++c) {
            const double a = geom::angle_at(p[c], p[(c + 1) % 3], p[(c + 2) % 3]);
            if (c == apex) {
                out.apex_angle_sum_deg += a;
                out.apex_min_angle_deg = std::min(out.apex_min_angle_deg, a);
            } else {
                out.min_angle_away_deg = std::min(out.min_angle_away_deg, a);
            }
        }
        if (apex >= 0) {
            ++out.apex_triangles;
        } else {
            gamma_away_sum += g;
            ++away;
        }
        nodes.insert(t.nodes, t.nodes + 3);
    }
    if (out.triangles == 0) {
        out.min_angle_deg = out.gamma_min = out.apex_min_angle_deg = out.min_angle_away_deg = 0;
        return out;
    }
    if (out.apex_triangles == 0) out.apex_min_angle_deg = 0;
    out.gamma_mean = gamma_sum / static_cast<double>(out.triangles);
    out.gamma_mean_away = away ? gamma_away_sum / static_cast<double>(away) : 0;
    // All pairs (a few hundred nodes around one point), each measured against
    // the target size there: the mean of the two nodes' sizes when the
    // mesher reports them (a refined tip), else h.
    const bool sized = m.node_size.size() == m.nodes.size();
    const std::vector<int64_t> list(nodes.begin(), nodes.end());
    double closest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < list.size(); ++i)
        for (size_t j = i + 1; j < list.size(); ++j) {
            const double d = geom::norm(geom::sub(at(list[i]), at(list[j])));
            const double local = sized ? 0.5 * (m.node_size[static_cast<size_t>(list[i])] + m.node_size[static_cast<size_t>(list[j])]) : h;
            closest = std::min(closest, d / local);
            out.close_pairs += d < 0.25 * local;
        }
    out.closest_nodes = std::isfinite(closest) ? closest : 0;
    return out;
}

nlohmann::json near_json(const NearSingularity& n) {
    return {{"triangles", n.triangles},       {"inverted", n.inverted},         {"min_angle_deg", n.min_angle_deg},
            {"gamma_mean", n.gamma_mean},     {"gamma_min", n.gamma_min},       {"closest_nodes_over_h", n.closest_nodes},
            {"close_pairs", n.close_pairs},   {"apex_triangles", n.apex_triangles},
            {"apex_angle_sum_deg", n.apex_angle_sum_deg}, {"apex_min_angle_deg", n.apex_min_angle_deg},
            {"min_angle_away_deg", n.min_angle_away_deg}, {"gamma_mean_away", n.gamma_mean_away}};
}

NearSingularity add_near_quality(nlohmann::json& singularities, const MeshData& mesh, const std::vector<char>& inverted,
                                 double h, double same_point) {
    NearSingularity worst;
    worst.min_angle_deg = 180;
    worst.gamma_mean = worst.gamma_min = 1;
    worst.closest_nodes = std::numeric_limits<double>::infinity();
    if (!singularities.is_array() || singularities.empty()) return {};
    // One place per point: a degenerate edge and the collapsed side it
    // bounds, or the tip two faces share, are measured once.
    std::vector<P3> places;
    std::vector<nlohmann::json> place_near;
    std::vector<char> near_flags(mesh.triangles.size(), 0);
    for (auto& s : singularities) {
        const auto& p = s.value("point", nlohmann::json::array());
        if (p.size() != 3) continue;
        const P3 point{p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
        size_t place = 0;
        while (place < places.size() && geom::norm(geom::sub(places[place], point)) > same_point) ++place;
        s["place"] = place;
        if (place < places.size()) {
            s["near"] = place_near[place];
            continue;
        }
        places.push_back(point);
        const NearSingularity n = measure_near(mesh, inverted, point, h, 3 * h, &near_flags);
        place_near.push_back(near_json(n));
        s["near"] = place_near.back();
        worst.close_pairs += n.close_pairs;
        if (n.triangles == 0) continue;
        worst.min_angle_deg = std::min(worst.min_angle_deg, n.min_angle_deg);
        worst.gamma_mean = std::min(worst.gamma_mean, n.gamma_mean);
        worst.gamma_min = std::min(worst.gamma_min, n.gamma_min);
        worst.closest_nodes = std::min(worst.closest_nodes, n.closest_nodes);
    }
    worst.places = places.size();
    for (size_t t = 0; t < near_flags.size(); ++t)
        if (near_flags[t]) {
            ++worst.triangles;
            worst.inverted += t < inverted.size() && inverted[t] != 0;
        }
    if (!std::isfinite(worst.closest_nodes)) worst.closest_nodes = 0;
    if (worst.triangles == 0) worst.min_angle_deg = worst.gamma_mean = worst.gamma_min = 0;
    return worst;
}

}  // namespace capmesh::host
