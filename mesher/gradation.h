// Gradation of the size field: the size may grow by at most (ratio - 1) per
// unit length away from any point where a size was set, i.e.
// h(x) <= h_i + (ratio - 1) |x - x_i| for every source i. Sources are kept in
// a uniform grid so a query only visits the cells that can matter.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace capmesh::mesher {

class Gradation {
public:
    // ratio <= 1 disables gradation. `cell` is the grid spacing (about h).
    Gradation(double ratio, double cell);

    bool enabled() const { return slope_ > 0; }
    void add(const double p[3], double h);
    // h limited by every source.
    double apply(const double p[3], double h) const;

private:
    std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) const {
        return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
    }
    double slope_;
    double cell_;
    double smallest_ = 1e300;
    std::vector<std::array<double, 4>> sources_;  // x, y, z, h
    std::unordered_map<std::int64_t, std::vector<int>> grid_;
};

}  // namespace capmesh::mesher
