#include "gradation.h"

#include <algorithm>
#include <cmath>

namespace capmesh::mesher {

Gradation::Gradation(double ratio, double cell) : slope_(ratio > 1 ? ratio - 1 : 0), cell_(cell > 0 ? cell : 1) {}

void Gradation::add(const double p[3], double h) {
    if (!enabled()) return;
    const int index = static_cast<int>(sources_.size());
    sources_.push_back({p[0], p[1], p[2], h});
    smallest_ = std::min(smallest_, h);
    grid_[key(static_cast<std::int64_t>(std::floor(p[0] / cell_)), static_cast<std::int64_t>(std::floor(p[1] / cell_)),
              static_cast<std::int64_t>(std::floor(p[2] / cell_)))]
        .push_back(index);
}

double Gradation::apply(const double p[3], double h) const {
    if (!enabled() || sources_.empty() || h <= smallest_) return h;
    // Only sources closer than (h - smallest) / slope can lower h.
    const double reach = (h - smallest_) / slope_;
    const auto r = static_cast<std::int64_t>(std::ceil(reach / cell_));
    const auto ci = static_cast<std::int64_t>(std::floor(p[0] / cell_)), cj = static_cast<std::int64_t>(std::floor(p[1] / cell_)),
               ck = static_cast<std::int64_t>(std::floor(p[2] / cell_));
    if (r > 24) {  // too many cells: scan the sources instead
        for (const auto& s : sources_)
            h = std::min(h, s[3] + slope_ * std::sqrt((p[0] - s[0]) * (p[0] - s[0]) + (p[1] - s[1]) * (p[1] - s[1]) +
                                                      (p[2] - s[2]) * (p[2] - s[2])));
        return h;
    }
    for (std::int64_t i = ci - r; i <= ci + r; ++i)
        for (std::int64_t j = cj - r; j <= cj + r; ++j)
            for (std::int64_t k = ck - r; k <= ck + r; ++k) {
                auto it = grid_.find(key(i, j, k));
                if (it == grid_.end()) continue;
                for (int index : it->second) {
                    const auto& s = sources_[static_cast<size_t>(index)];
                    h = std::min(h, s[3] + slope_ * std::sqrt((p[0] - s[0]) * (p[0] - s[0]) +
                                                              (p[1] - s[1]) * (p[1] - s[1]) + (p[2] - s[2]) * (p[2] - s[2])));
                }
            }
    return h;
}

}  // namespace capmesh::mesher
