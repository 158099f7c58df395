#include "singularity_list.h"

#include "geom/singularity_detection.h"

namespace capmesh::host {

nlohmann::json singularities_json(const capmesh::KernelView& k) {
    const bool reported = k.singularities() != nullptr;
    nlohmann::json list = nlohmann::json::array();
    for (int f = 0; f < k.count(CAPMESH_FACE); ++f)
        for (const auto& s : reported ? k.face_singularities(f) : geom::detect_singularities(k, f)) {
            nlohmann::json item = {{"face", f},
                                   {"kind", capmesh::singularity_kind_name(s.kind)},
                                   {"uv", {s.uv[0], s.uv[1]}},
                                   {"uv_end", {s.uv_end[0], s.uv_end[1]}},
                                   {"point", {s.p[0], s.p[1], s.p[2]}},
                                   {"source", reported ? "kernel" : "detected"}};
            if (s.edge >= 0) item["edge"] = s.edge;
            if (s.side >= 0) item["side"] = capmesh::side_name(s.side);
            list.push_back(item);
        }
    return list;
}

}  // namespace capmesh::host
