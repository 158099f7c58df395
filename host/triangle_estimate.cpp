#include "triangle_estimate.h"

#include <cmath>
#include <string>

namespace capmesh::host {

double estimate_triangles(const capmesh::KernelView& k, double h, const nlohmann::json& sizes) {
    constexpr int kSamples = 24;
    double total = 0;
    for (int f = 0; f < k.count(CAPMESH_FACE); ++f) {
        const auto info = k.face(f);
        const double du = (info.u_range[1] - info.u_range[0]) / kSamples, dv = (info.v_range[1] - info.v_range[0]) / kSamples;
        double area = 0;
        for (int i = 0; i < kSamples; ++i)
            for (int j = 0; j < kSamples; ++j) {
                const double uv[2] = {info.u_range[0] + (i + 0.5) * du, info.v_range[0] + (j + 0.5) * dv};
                capmesh_surface_eval s{};
                if (!CAPMESH_SUCCEEDED(k.kernel().eval_face(k.model(), f, uv, 1, &s))) continue;
                const double n[3] = {s.du[1] * s.dv[2] - s.du[2] * s.dv[1], s.du[2] * s.dv[0] - s.du[0] * s.dv[2],
                                     s.du[0] * s.dv[1] - s.du[1] * s.dv[0]};
                area += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * std::abs(du * dv);
            }
        double hf = h;
        const std::string key = std::to_string(f);
        if (sizes.contains("faces") && sizes["faces"].contains(key)) hf = sizes["faces"][key].get<double>();
        total += area / (std::sqrt(3.0) / 4 * hf * hf);
    }
    return total;
}

}  // namespace capmesh::host
