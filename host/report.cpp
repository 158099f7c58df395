#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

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

// A face's width as kWideFaceSizes reads it, or null
// for a face with no boundary.
nlohmann::json width_json(const QualityStats& s) {
    return s.perimeter > 0 ? nlohmann::json(4 * s.area / s.perimeter) : nlohmann::json();
}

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

nlohmann::json point_json(const geom::P3& p) { return {p[0], p[1], p[2]}; }

std::string face_label(int face, const std::vector<std::string>& names) {
    const std::string name = face >= 0 && static_cast<size_t>(face) < names.size() ? names[static_cast<size_t>(face)] : "";
    return "face " + std::to_string(face) + (name.empty() ? "" : " (" + name + ")");
}

namespace {

// Kernel calls by kind (the mesher's, or the verdict's), and per triangle of the mesh.
nlohmann::json kernel_calls_json(const KernelCallCounts& c, size_t triangles) {
    nlohmann::json calls = {{"eval_face", c.eval_face},
                            {"eval_edge", c.eval_edge},
                            {"eval_vertex", c.eval_vertex},
                            {"eval_pcurve", c.eval_pcurve},
                            {"face_normal", c.face_normal},
                            {"project_face_seeded", c.project_face_seeded},
                            {"project_face_unseeded", c.project_face_unseeded},
                            {"project_edge", c.project_edge},
                            {"face_curvature", c.face_curvature},
                            {"edge_curvature", c.edge_curvature},
                            {"total", c.total()}};
    calls["per_triangle"] = triangles > 0 ? nlohmann::json(static_cast<double>(c.total()) / static_cast<double>(triangles))
                                          : nlohmann::json();
    return calls;
}

}  // namespace

nlohmann::json make_report(const RunInfo& run, const MeshQuality& q, const MeshData& mesh,
                           const nlohmann::json& singularities) {
    const geom::Judgement& j = q.judged;
    nlohmann::json overall = stats_json(q);
    overall["edges"] = q.edges;
    overall["band_share_global"] = q.band_share_global;
    overall["wide_faces"] = q.wide_faces;
    overall["gamma"]["mean_wide_faces"] = q.gamma_mean_wide >= 0 ? nlohmann::json(q.gamma_mean_wide) : nlohmann::json();
    overall["band_reference"] = q.band_from_size_field ? "size-field" : "global-size";
    overall["open_edges"] = j.open_edges;
    overall["free_edges"] = j.free_edges;
    overall["cracks"] = j.cracks;
    overall["missing_faces"] = j.missing_faces;
    overall["open_edges_at_missing_faces"] = j.open_at_missing_faces;
    overall["nonmanifold_edges"] = j.nonmanifold_edges;
    overall["nonmanifold_edges_in_model"] = j.nonmanifold_in_model;
    overall["orientation_conflicts"] = j.orientation_conflicts;
    overall["self_intersections"] = j.self_intersections;
    overall["self_intersections_in_model"] = j.self_intersections_in_model;
    overall["boundary_edges_off_model_edges"] = j.off_boundary;
    overall["model_edge_samples_uncovered"] = j.uncovered;
    overall["faces_area_mismatch"] = j.area_mismatches;
    overall["faces_area_unchecked"] = j.area_unchecked;
    overall["small_angle_deg"] = kSmallAngleDeg;
    overall["min_size"] = j.min_size;
    overall["small_angle_triangles"] = j.small_angle;
    overall["small_angle_forced_by_corners"] = j.small_forced_by_corners;
    overall["small_angle_forced_by_width"] = j.small_forced_by_width;
    overall["sharpest_model_corner_deg"] = j.sharpest_corner_deg;
    nlohmann::json defects = nlohmann::json::array();
    for (const auto& d : j.defects)
        defects.push_back({{"class", d.name},
                           {"count", d.count},
                           {"what", d.what},
                           {"worst", {{"face", d.worst.face},
                                      {"face_name", d.worst.face >= 0 && static_cast<size_t>(d.worst.face) < run.face_names.size()
                                                        ? run.face_names[static_cast<size_t>(d.worst.face)] : ""},
                                      {"point", point_json(d.worst.point)}}}});
    overall["defects"] = defects;
    // A face the mesher built more than once says why in its note.
    size_t rebuilt = 0;
    for (const auto& r : mesh.faces) rebuilt += CAPMESH_SUCCEEDED(r.status) && std::strncmp(r.message, "rebuilt: ", 9) == 0;
    overall["faces_rebuilt"] = rebuilt;
    nlohmann::json faces = nlohmann::json::array();
    std::map<int, const capmesh_face_result*> results;
    for (const auto& r : mesh.faces) results[r.face] = &r;
    std::map<int, bool> ids;
    for (const auto& [f, s] : q.faces) ids[f] = true;
    for (const auto& [f, r] : results) ids[f] = true;
    for (int f : j.missing_faces) ids[f] = true;
    for (const auto& [f, unused] : ids) {
        (void)unused;
        const auto it = q.faces.find(f);
        // A face with no triangle has no figures: none are made up for it.
        nlohmann::json e = it != q.faces.end() ? stats_json(it->second) : nlohmann::json{{"triangles", 0}};
        e["face"] = f;
        if (it != q.faces.end()) e["width"] = width_json(it->second);
        const auto r = results.find(f);
        if (r != results.end()) {
            e["seconds"] = r->second->seconds;
            e["ok"] = CAPMESH_SUCCEEDED(r->second->status);
            if (r->second->message[0]) e["message"] = r->second->message;
        }
        if (it == q.faces.end()) e["ok"] = false;
        if (const auto c = j.faces.find(f); c != j.faces.end()) {
            e["mesh_area"] = c->second.mesh_area;
            e["model_area"] = c->second.model_area ? nlohmann::json(*c->second.model_area) : nlohmann::json();
            e["boundary_edges_off_model_edges"] = c->second.off_boundary;
            e["model_edge_samples_uncovered"] = c->second.uncovered;
        }
        faces.push_back(std::move(e));
    }
    nlohmann::json report = {{"capmesh_report", 1},
                          {"model", run.model},
                          {"kernel", run.kernel},
                          {"mesher", run.mesher},
                          {"size", run.size},
                          {"sizes_ignored", run.sizes_ignored},
                          {"threads", run.threads},
                          {"seconds", run.seconds},
                          {"status", run.status},
                          {"message", run.message},
                          {"overall", overall},
                          {"faces", faces},
                          {"singularities", with_layers(singularities, mesh, run.size)}};
    if (run.kernel_calls) report["kernel_calls"] = kernel_calls_json(*run.kernel_calls, q.triangles);
    if (run.verdict_kernel_calls) report["verdict_kernel_calls"] = kernel_calls_json(*run.verdict_kernel_calls, q.triangles);
    return report;
}

std::string kernel_calls_line(const KernelCallCounts& c, size_t triangles) {
    const double per = 1.0 / static_cast<double>(std::max<size_t>(triangles, 1));
    auto f = [&](uint64_t n) {
        char text[32];
        std::snprintf(text, sizeof text, "%.2f", static_cast<double>(n) * per);
        return std::string(text);
    };
    return "kernel calls per triangle " + f(c.total()) + ": eval_face order 0/1/2 " + f(c.eval_face[0]) + "/" +
           f(c.eval_face[1]) + "/" + f(c.eval_face[2]) + ", face_normal " + f(c.face_normal) + ", project_face " +
           f(c.project_face_seeded) + " seeded + " + f(c.project_face_unseeded) + " unseeded, eval_edge " +
           f(c.eval_edge[0] + c.eval_edge[1] + c.eval_edge[2]) + ", eval_pcurve " + f(c.eval_pcurve) + ", project_edge " +
           f(c.project_edge) + ", curvature " + f(c.face_curvature + c.edge_curvature);
}

std::vector<std::string> defect_lines(const RunInfo& run, const MeshQuality& q) {
    std::vector<std::string> lines;
    for (const auto& d : q.judged.defects) {
        char text[512];
        std::snprintf(text, sizeof text, "%zu %s, the worst at %s (%.6g, %.6g, %.6g)%s%s", d.count, (d.count == 1 ? d.one : d.label).c_str(),
                      face_label(d.worst.face, run.face_names).c_str(), d.worst.point[0], d.worst.point[1],
                      d.worst.point[2], d.what.empty() ? "" : ": ", d.what.c_str());
        lines.push_back(text);
    }
    return lines;
}

std::string summary_table(const RunInfo& run, const MeshQuality& q) {
    char buffer[1024];
    std::snprintf(buffer, sizeof buffer,
                  "  %-10s %-9s %-8s %-8s %-8s %-9s %-8s %-9s %s\n"
                  "  %-10zu %-9.3f %-8.4f %-8.4f %-8.2f %-9zu %-8.1f %-9zu %zu/%zu\n",
                  "triangles", "seconds", "gamma", "gmin", "min deg", "inverted", "band %", "cracks", "<10deg (forced)",
                  q.triangles, run.seconds, q.gamma_mean, q.gamma_min, q.min_angle_deg, q.inverted, 100 * q.band_share,
                  q.judged.cracks, q.judged.small_angle, q.judged.small_forced_by_corners + q.judged.small_forced_by_width);
    return buffer;
}

}  // namespace capmesh::host
