#include "report.h"

#include <cmath>
#include <cstdio>

namespace capmesh::host {

namespace {

nlohmann::json stats_json(const QualityStats& s) {
    return {{"triangles", s.triangles},
            {"gamma", {{"min", s.gamma_min}, {"mean", s.gamma_mean}, {"p1", s.gamma_p1}}},
            {"angle_deg", {{"min", s.min_angle_deg}, {"max", s.max_angle_deg}}},
            {"inverted", s.inverted},
            {"nodes", s.nodes},
            {"band_share", s.band_share}};
}

// The afront mesher does not build singularity layers yet (paper section
// 4.2): each singularity reports 0 until it does.
// Each singularity with the layers the mesher built there: the record of the
// same face nearest to it in 3D (within a twentieth of the size: a collapsed
// side and its point coincide), or 0.
nlohmann::json with_layers(nlohmann::json singularities, const MeshData& mesh, double size) {
    if (!singularities.is_array()) return singularities;  // (null: none given)
    for (auto& s : singularities) {
        int layers = 0;
        double best = 0.05 * size;
        const auto& p = s.value("point", nlohmann::json::array());
        for (const auto& r : mesh.layers) {
            if (r.face != s.value("face", -1) || p.size() != 3) continue;
            const double d = std::sqrt(std::pow(r.p[0] - p[0].get<double>(), 2) + std::pow(r.p[1] - p[1].get<double>(), 2) +
                                       std::pow(r.p[2] - p[2].get<double>(), 2));
            if (d <= best) best = d, layers = r.layers;
        }
        s["layers"] = layers;
    }
    return singularities;
}

}  // namespace

nlohmann::json make_report(const RunInfo& run, const MeshQuality& q, const MeshData& mesh,
                           const nlohmann::json& singularities) {
    nlohmann::json overall = stats_json(q);
    overall["edges"] = q.edges;
    overall["band_share_global"] = q.band_share_global;
    overall["band_reference"] = q.band_from_size_field ? "size-field" : "global-size";
    overall["open_edges"] = q.open_edges;
    overall["cracks"] = q.cracks;
    overall["missing_faces"] = q.missing_faces;
    overall["open_edges_at_missing_faces"] = q.open_at_missing_faces;
    overall["nonmanifold_edges"] = q.nonmanifold_edges;
    overall["orientation_conflicts"] = q.orientation_conflicts;
    overall["small_angle_deg"] = kSmallAngleDeg;
    overall["small_angle_triangles"] = q.small_angle_triangles;
    overall["small_angle_forced_by_corners"] = q.small_angle_forced;
    overall["sharpest_model_corner_deg"] = q.sharpest_corner_deg;
    nlohmann::json faces = nlohmann::json::array();
    std::map<int, const capmesh_face_result*> results;
    for (const auto& r : mesh.faces) results[r.face] = &r;
    std::map<int, bool> ids;
    for (const auto& [f, s] : q.faces) ids[f] = true;
    for (const auto& [f, r] : results) ids[f] = true;
    for (const auto& [f, unused] : ids) {
        (void)unused;
        const auto it = q.faces.find(f);
        nlohmann::json j = stats_json(it != q.faces.end() ? it->second : QualityStats{});
        if (it == q.faces.end()) j["triangles"] = 0;
        j["face"] = f;
        const auto r = results.find(f);
        if (r != results.end()) {
            j["seconds"] = r->second->seconds;
            j["ok"] = CAPMESH_SUCCEEDED(r->second->status);
            if (r->second->message[0]) j["message"] = r->second->message;
        }
        faces.push_back(std::move(j));
    }
    return {{"capmesh_report", 1},
            {"model", run.model},
            {"kernel", run.kernel},
            {"mesher", run.mesher},
            {"size", run.size},
            {"threads", run.threads},
            {"seconds", run.seconds},
            {"status", run.status},
            {"message", run.message},
            {"overall", overall},
            {"faces", faces},
            {"singularities", with_layers(singularities, mesh, run.size)}};
}

std::string summary_table(const RunInfo& run, const MeshQuality& q) {
    char buffer[1024];
    std::snprintf(buffer, sizeof buffer,
                  "  %-10s %-9s %-8s %-8s %-8s %-9s %-8s %-9s %s\n"
                  "  %-10zu %-9.3f %-8.4f %-8.4f %-8.2f %-9zu %-8.1f %-9zu %zu/%zu\n",
                  "triangles", "seconds", "gamma", "gmin", "min deg", "inverted", "band %", "cracks", "<10deg (forced)",
                  q.triangles, run.seconds, q.gamma_mean, q.gamma_min, q.min_angle_deg, q.inverted, 100 * q.band_share,
                  q.cracks, q.small_angle_triangles, q.small_angle_forced);
    return buffer;
}

}  // namespace capmesh::host
