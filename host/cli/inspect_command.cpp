#include "inspect_command.h"

#include "geom/kernel_view.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <map>

namespace capmesh::host {

using nlohmann::json;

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
