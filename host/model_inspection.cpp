#include "model_inspection.h"

#include "singularity_list.h"

#include "geom/corner_angles.h"
#include "geom/kernel_view.h"
#include "geom/quality.h"

#include <nlohmann/json.hpp>

#include <map>

namespace capmesh::host {

using nlohmann::json;

json inspect_model(const LoadedModel& loaded, const std::string& path) {
    const KernelView k(loaded.k(), loaded.model());
    json r;
    r["file"] = path;
    r["kernel"] = std::string(loaded.plugin().id());
    const auto info = k.info();
    r["length_unit_m"] = info.length_unit_m;
    r["file_unit"] = info.file_unit ? info.file_unit : "";
    r["tolerance"] = info.tolerance;
    r["bbox"] = std::vector<double>(info.bbox, info.bbox + 6);
    static const std::pair<capmesh_kind, const char*> kinds[] = {
        {CAPMESH_REGION, "regions"}, {CAPMESH_SHELL, "shells"},   {CAPMESH_FACE, "faces"},      {CAPMESH_LOOP, "loops"},
        {CAPMESH_COEDGE, "coedges"}, {CAPMESH_EDGE, "edges"},     {CAPMESH_VERTEX, "vertices"},
    };
    for (const auto& [kind, name] : kinds) r["counts"][name] = k.count(kind);

    // Edge uses: seams (twice by one face), free edges (once, not degenerate).
    json degenerate = json::array(), seams = json::array(), free_edges = json::array();
    const int nedges = k.count(CAPMESH_EDGE);
    for (int e = 0; e < nedges; ++e) {
        const auto ei = k.edge(e);
        if (ei.degenerate) {
            degenerate.push_back(e);
            continue;
        }
        const auto uses = k.adjacent(CAPMESH_EDGE, e, CAPMESH_COEDGE);
        bool seam = false;
        for (int32_t c : uses) seam = seam || k.coedge(c).seam_partner >= 0;
        if (seam) seams.push_back(e);
        if (uses.size() == 1) free_edges.push_back(e);
    }
    r["counts"]["degenerate_edges"] = degenerate.size();
    r["counts"]["seam_edges"] = seams.size();
    r["counts"]["free_edges"] = free_edges.size();
    r["degenerate_edges"] = degenerate;
    r["seam_edges"] = seams;
    r["free_edges"] = free_edges;

    json faces = json::array();
    const int nfaces = k.count(CAPMESH_FACE);
    std::map<std::string, int> surface_kinds;
    for (int f = 0; f < nfaces; ++f) {
        const auto fi = k.face(f);
        json face = {{"id", f},
                     {"surface", geometry_type_name(fi.surface)},
                     {"sense", fi.sense},
                     {"u_range", {fi.u_range[0], fi.u_range[1]}},
                     {"v_range", {fi.v_range[0], fi.v_range[1]}},
                     {"periodic_u", fi.periodic_u != 0},
                     {"periodic_v", fi.periodic_v != 0},
                     {"loops", k.adjacent(CAPMESH_FACE, f, CAPMESH_LOOP).size()}};
        if (fi.periodic_u) face["period_u"] = fi.period_u;
        if (fi.periodic_v) face["period_v"] = fi.period_v;
        if (auto name = k.name(CAPMESH_FACE, f); !name.empty()) face["name"] = name;
        ++surface_kinds[geometry_type_name(fi.surface)];
        faces.push_back(face);
    }
    r["faces"] = faces;
    r["surface_kinds"] = surface_kinds;

    // Corners sharper than the smallest angle the verdict accepts: no mesh
    // keeping the model's vertices has a larger minimum angle there.
    json sharp = json::array();
    for (const auto& c : geom::face_corners(k))
        if (c.angle_deg < geom::kSmallAngleDeg)
            sharp.push_back({{"face", c.face}, {"vertex", c.vertex}, {"edges", {c.edge_in, c.edge_out}}, {"angle_deg", c.angle_deg}});
    r["counts"]["sharp_corners"] = sharp.size();
    r["sharp_corners"] = sharp;

    r["singularities"] = singularities_json(k);
    return r;
}

}  // namespace capmesh::host
