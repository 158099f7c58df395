// A uniform hash grid of 3D segments, for bounded-radius queries: which
// segments pass within r of a point. A query visits the cells its ball
// overlaps, or every segment once that is fewer, so no query costs more than
// a scan.
#pragma once

#include "geom/quality.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace capmesh::geom {

// The distance from p to segment [a, b], and where along it (0 at a, 1 at b).
inline double point_segment_distance(const P3& p, const P3& a, const P3& b, double* along = nullptr) {
    const P3 ab = sub(b, a);
    const double l2 = dot(ab, ab);
    double s = l2 > 0 ? dot(sub(p, a), ab) / l2 : 0;
    s = std::clamp(s, 0.0, 1.0);
    if (along) *along = s;
    return norm(sub(p, P3{a[0] + s * ab[0], a[1] + s * ab[1], a[2] + s * ab[2]}));
}

class SegmentGrid {
public:
    explicit SegmentGrid(double cell) : cell_(cell > 0 && std::isfinite(cell) ? cell : 1) {}

    // Adds segment [a, b] with the caller's `id`; returns its index.
    uint32_t add(const P3& a, const P3& b, uint32_t id) {
        const auto index = static_cast<uint32_t>(segments_.size());
        segments_.push_back({a, b, id});
        int64_t lo[3], hi[3];
        for (int d = 0; d < 3; ++d) {
            lo[d] = coordinate(std::min(a[static_cast<size_t>(d)], b[static_cast<size_t>(d)]));
            hi[d] = coordinate(std::max(a[static_cast<size_t>(d)], b[static_cast<size_t>(d)]));
        }
        for (int64_t x = lo[0]; x <= hi[0]; ++x)
            for (int64_t y = lo[1]; y <= hi[1]; ++y)
                for (int64_t z = lo[2]; z <= hi[2]; ++z) cells_[key(x, y, z)].push_back(index);
        return index;
    }

    struct Segment {
        P3 a, b;
        uint32_t id;
    };
    const std::vector<Segment>& segments() const { return segments_; }

    // Calls visit(segment index, distance, along) for every segment passing
    // within r of p (a segment spanning several cells may be visited more
    // than once).
    template <class Visit>
    void within(const P3& p, double r, Visit&& visit) const {
        int64_t lo[3], hi[3];
        double cells = 1;
        for (int d = 0; d < 3; ++d) {
            lo[d] = coordinate(p[static_cast<size_t>(d)] - r);
            hi[d] = coordinate(p[static_cast<size_t>(d)] + r);
            cells *= static_cast<double>(hi[d] - lo[d] + 1);
        }
        auto consider = [&](uint32_t i) {
            double along = 0;
            const double d = point_segment_distance(p, segments_[i].a, segments_[i].b, &along);
            if (d <= r) visit(i, d, along);
        };
        if (cells > static_cast<double>(segments_.size())) {
            for (uint32_t i = 0; i < segments_.size(); ++i) consider(i);
            return;
        }
        for (int64_t x = lo[0]; x <= hi[0]; ++x)
            for (int64_t y = lo[1]; y <= hi[1]; ++y)
                for (int64_t z = lo[2]; z <= hi[2]; ++z) {
                    const auto it = cells_.find(key(x, y, z));
                    if (it == cells_.end()) continue;
                    for (uint32_t i : it->second) consider(i);
                }
    }

private:
    int64_t coordinate(double x) const {
        const double c = std::floor(x / cell_);
        return static_cast<int64_t>(std::clamp(c, -1048575.0, 1048575.0));
    }
    static uint64_t key(int64_t x, int64_t y, int64_t z) {
        auto part = [](int64_t c) { return static_cast<uint64_t>(c + 1048576) & 0x1fffffu; };
        return part(x) << 42 | part(y) << 21 | part(z);
    }

    double cell_;
    std::vector<Segment> segments_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

}  // namespace capmesh::geom
