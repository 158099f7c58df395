#include "geom/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <cmath>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>
#include <unordered_map>

namespace capmesh::geom {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, uint32_t, CGAL::Box_intersection_d::ID_EXPLICIT>;

struct BitsHash {
    size_t operator()(const P3& p) const {
        uint64_t h = 1469598103934665603ull;
        for (double x : p) {
            uint64_t bits;
            std::memcpy(&bits, &x, sizeof bits);
            h = (h ^ bits) * 1099511628211ull;
        }
        return static_cast<size_t>(h);
    }
};

// Whether two triangles with corners (as canonical point indices) a and b
// cross, by the rules in the header.
bool crossing(const std::vector<Point>& p, const std::array<uint32_t, 3>& a, const std::array<uint32_t, 3>& b) {
    int shared = 0, ia = -1, ib = -1, ja = -1, jb = -1;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (a[static_cast<size_t>(i)] == b[static_cast<size_t>(j)]) {
                if (shared == 0) ia = i, ib = j;
                else ja = i, jb = j;
                ++shared;
            }
    auto P = [&](const std::array<uint32_t, 3>& t, int k) -> const Point& { return p[t[static_cast<size_t>((k + 3) % 3)]]; };
    if (shared == 3) return true;
    if (shared == 2) {
        // The corners off the shared edge: a fold when both lie on the same
        // side of it in a common plane.
        const int ra = 3 - ia - ja, rb = 3 - ib - jb;
        const Point &e0 = P(a, ia), &e1 = P(a, ja), &x = P(a, ra), &y = P(b, rb);
        return CGAL::coplanar(e0, e1, x, y) && CGAL::coplanar_orientation(e0, e1, x, y) == CGAL::POSITIVE;
    }
    const Kernel::Triangle_3 ta(P(a, 0), P(a, 1), P(a, 2)), tb(P(b, 0), P(b, 1), P(b, 2));
    if (shared == 1) {
        const Kernel::Segment_3 opposite_a(P(a, ia + 1), P(a, ia + 2)), opposite_b(P(b, ib + 1), P(b, ib + 2));
        return CGAL::do_intersect(ta, opposite_b) || CGAL::do_intersect(tb, opposite_a);
    }
    return CGAL::do_intersect(ta, tb);
}

// Where segment [p, q] passes through triangle (a, b, c), in doubles
// (Moller-Trumbore); false when it misses or lies in the triangle's plane.
bool segment_through(const P3& p, const P3& q, const P3& a, const P3& b, const P3& c, P3& x) {
    const P3 d = sub(q, p), e1 = sub(b, a), e2 = sub(c, a), h = cross(d, e2);
    const double det = dot(e1, h);
    if (std::fabs(det) <= 1e-14 * norm(d) * norm(e1) * norm(e2)) return false;
    const P3 s = sub(p, a);
    const double u = dot(s, h) / det, v = dot(d, cross(s, e1)) / det, t = dot(e2, cross(s, e1)) / det;
    if (u < 0 || v < 0 || u + v > 1 || t < 0 || t > 1) return false;
    x = {p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]};
    return true;
}

// A point where two crossing triangles meet, for the question whether the
// model crosses there: the mean of where the edges of each pass through the
// other, or (coplanar) the middle of their centroids. Computed in doubles: a
// construction from CGAL's inexact kernel can give NaN on nearly coplanar
// pairs, which its exact predicates then refuse.
P3 crossing_point(const std::vector<Point>& p, const std::array<uint32_t, 3>& a, const std::array<uint32_t, 3>& b) {
    auto at = [&](uint32_t i) { return P3{CGAL::to_double(p[i].x()), CGAL::to_double(p[i].y()), CGAL::to_double(p[i].z())}; };
    const P3 A[3] = {at(a[0]), at(a[1]), at(a[2])}, B[3] = {at(b[0]), at(b[1]), at(b[2])};
    P3 sum{};
    int n = 0;
    for (const auto& [S, T] : {std::pair{A, B}, std::pair{B, A}})
        for (int e = 0; e < 3; ++e) {
            P3 x;
            if (segment_through(S[e], S[(e + 1) % 3], T[0], T[1], T[2], x)) {
                for (int d = 0; d < 3; ++d) sum[static_cast<size_t>(d)] += x[static_cast<size_t>(d)];
                ++n;
            }
        }
    if (n == 0) {
        for (const P3* q : {&A[0], &A[1], &A[2], &B[0], &B[1], &B[2]})
            for (int d = 0; d < 3; ++d) sum[static_cast<size_t>(d)] += (*q)[static_cast<size_t>(d)];
        n = 6;
    }
    for (double& c : sum) c /= n;
    return sum;
}

}  // namespace

SelfIntersections find_self_intersections(const std::vector<P3>& points,
                                          const std::vector<std::array<uint32_t, 3>>& triangles,
                                          const std::function<bool(size_t, size_t, const P3&)>& models_own, int threads) {
    SelfIntersections out;
    // One index per place.
    std::unordered_map<P3, uint32_t, BitsHash> index;
    index.reserve(points.size());
    std::vector<uint32_t> canonical(points.size());
    std::vector<Point> place;
    place.reserve(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const auto [it, added] = index.try_emplace(points[i], static_cast<uint32_t>(place.size()));
        if (added) place.emplace_back(points[i][0], points[i][1], points[i][2]);
        canonical[i] = it->second;
    }
    std::unordered_map<P3, uint32_t, BitsHash>().swap(index);
    std::vector<std::array<uint32_t, 3>> tris(triangles.size());
    std::vector<Box> boxes;
    boxes.reserve(triangles.size());
    for (size_t t = 0; t < triangles.size(); ++t) {
        auto& c = tris[t];
        for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] = canonical[triangles[t][static_cast<size_t>(k)]];
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2] || CGAL::collinear(place[c[0]], place[c[1]], place[c[2]])) {
            ++out.degenerate;
            continue;
        }
        const CGAL::Bbox_3 box = place[c[0]].bbox() + place[c[1]].bbox() + place[c[2]].bbox();
        boxes.emplace_back(box, static_cast<uint32_t>(t));
    }
    auto centroid = [&](size_t t) {
        P3 c{};
        for (uint32_t v : tris[t])
            for (int d = 0; d < 3; ++d) c[static_cast<size_t>(d)] += CGAL::to_double(place[v][d]) / 3;
        return c;
    };
    // Candidates are the pairs whose boxes meet: mostly neighbours sharing a
    // corner. A large cutoff (boxes scanned directly below it) is faster on
    // surface meshes than the default: 0.21 s for 250 000 triangles, not 0.55.
    std::vector<std::array<uint32_t, 2>> candidates;
    CGAL::box_self_intersection_d(
        boxes.begin(), boxes.end(),
        [&](const Box& x, const Box& y) { candidates.push_back({std::min(x.info(), y.info()), std::max(x.info(), y.info())}); },
        std::ptrdiff_t(2000));
    std::vector<Box>().swap(boxes);
    // The exact tests, in parallel; the pairs found, in order.
    const size_t workers = std::clamp<size_t>(static_cast<size_t>(threads), 1, candidates.size() / 10000 + 1);
    std::vector<std::vector<std::array<uint32_t, 2>>> found(workers);
    std::atomic<size_t> next{0};
    constexpr size_t kChunk = 4096;
    auto work = [&](size_t w) {
        for (size_t begin = next.fetch_add(kChunk); begin < candidates.size(); begin = next.fetch_add(kChunk))
            for (size_t i = begin; i < std::min(candidates.size(), begin + kChunk); ++i)
                if (crossing(place, tris[candidates[i][0]], tris[candidates[i][1]])) found[w].push_back(candidates[i]);
    };
    std::vector<std::thread> pool;
    for (size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
    for (auto& t : pool) t.join();
    std::vector<std::array<uint32_t, 2>>().swap(candidates);
    std::vector<std::array<uint32_t, 2>> pairs;
    for (const auto& f : found) pairs.insert(pairs.end(), f.begin(), f.end());
    std::sort(pairs.begin(), pairs.end());
    for (const auto& pair : pairs) {
        if (models_own && models_own(pair[0], pair[1], crossing_point(place, tris[pair[0]], tris[pair[1]]))) {
            ++out.in_model;
            continue;
        }
        const P3 m = centroid(pair[0]), n = centroid(pair[1]);
        const P3 mid{(m[0] + n[0]) / 2, (m[1] + n[1]) / 2, (m[2] + n[2]) / 2};
        if (out.pairs == 0 || mid < out.place) out.first = {pair[0], pair[1]}, out.place = mid;
        ++out.pairs;
    }
    return out;
}

}  // namespace capmesh::geom
