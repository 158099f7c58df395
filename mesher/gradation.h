// Gradation of the size field: the size may grow by at most (ratio - 1) per
// unit length away from any point where a size was set, i.e.
// h(x) <= h_i + (ratio - 1) |x - x_i| for every source i.
//
// A query is a weighted nearest-source search. Sources are kept in static
// k-d trees of doubling sizes (the logarithmic method): an add merges equal
// sizes, so it costs O(log^2 n) amortized, and a query descends each tree
// branch and bound, skipping a box whose smallest size plus the slope times
// its distance cannot lower h. A uniform grid, the earlier index, visited up
// to 49^3 cells a query once one source was much finer than the rest (a
// collapsed blade tip): most of a run's time.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace capmesh::mesher {

class Gradation {
public:
    // ratio <= 1 disables gradation. `cell` is kept for callers; sizes are
    // not bucketed by it any more.
    Gradation(double ratio, double cell);

    bool enabled() const { return slope_ > 0; }
    // Not safe concurrently with apply().
    void add(const double p[3], double h);
    // Puts every source into one tree: after the last add, a query then
    // descends one tree, not one per power of two. Not safe concurrently
    // with apply().
    void consolidate();
    // h limited by every source. Safe from several threads between adds.
    double apply(const double p[3], double h) const;
    std::size_t size() const;

private:
    using Source = std::array<double, 4>;  // x, y, z, h
    struct Node {
        double box[6];  // min xyz, max xyz
        double h_min;
        std::uint32_t begin, end;  // sources of this node
        std::int32_t left = -1, right = -1;
    };
    struct Tree {
        std::vector<Source> sources;  // reordered by the build
        std::vector<Node> nodes;      // nodes[0] is the root
        void build();
        void query(const double p[3], double slope, double& h) const;

    private:
        std::int32_t build(std::uint32_t begin, std::uint32_t end);
    };
    double slope_;
    double smallest_ = 1e300;
    std::vector<Source> pending_;  // the newest sources, scanned
    std::vector<Tree> trees_;      // trees_[i]: empty or 2^i * kPending sources
};

}  // namespace capmesh::mesher
