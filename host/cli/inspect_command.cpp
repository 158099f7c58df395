#include "inspect_command.h"

#include "singularity_list.h"

#include "geom/kernel_view.h"

#include <nlohmann/json.hpp>

#include <iomanip>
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

    r["singularities"] = singularities_json(k);
    return r;
}

void print_inspection(const json& r, std::ostream& out) {
    out << r["file"].get<std::string>() << " (kernel " << r["kernel"].get<std::string>() << ")\n";
    const auto& c = r["counts"];
    out << "  " << c["regions"] << " regions, " << c["shells"] << " shells, " << c["faces"] << " faces, " << c["loops"]
        << " loops, " << c["coedges"] << " coedges, " << c["edges"] << " edges, " << c["vertices"] << " vertices\n";
    out << "  " << c["degenerate_edges"] << " degenerate edges, " << c["seam_edges"] << " seams, " << c["free_edges"]
        << " free edges\n";
    const auto& b = r["bbox"];
    out << std::setprecision(6) << "  bounding box (" << b[0] << ", " << b[1] << ", " << b[2] << ") - (" << b[3] << ", "
        << b[4] << ", " << b[5] << ")";
    if (!r["file_unit"].get<std::string>().empty()) out << ", file unit " << r["file_unit"].get<std::string>();
    out << "\n  surfaces:";
    for (const auto& [kind, n] : r["surface_kinds"].items()) out << " " << n << " " << kind;
    out << "\n";
    for (const auto& f : r["faces"]) {
        if (!f["periodic_u"].get<bool>() && !f["periodic_v"].get<bool>()) continue;
        out << "  face " << f["id"] << " (" << f["surface"].get<std::string>() << ") periodic in";
        if (f["periodic_u"].get<bool>()) out << " u (period " << f["period_u"] << ")";
        if (f["periodic_v"].get<bool>()) out << " v (period " << f["period_v"] << ")";
        out << "\n";
    }
    {
        const auto& list = r["singularities"];
        out << "  singularities: " << list.size();
        if (!list.empty()) out << " (" << (list[0]["source"] == "kernel" ? "reported by the kernel" : "detected numerically") << ")";
        out << "\n";
        for (const auto& s : r["singularities"]) {
            out << "    face " << s["face"] << ": " << s["kind"].get<std::string>();
            if (s.contains("side")) out << " " << s["side"].get<std::string>();
            if (s.contains("edge")) out << " (edge " << s["edge"] << ")";
            out << " at (" << s["point"][0] << ", " << s["point"][1] << ", " << s["point"][2] << ")\n";
        }
    }
}

}  // namespace capmesh::host
