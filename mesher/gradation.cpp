#include "gradation.h"

#include <algorithm>
#include <cmath>

namespace capmesh::mesher {
namespace {

constexpr size_t kPending = 32;  // sources scanned before they go into a tree
constexpr std::uint32_t kLeaf = 8;

double bound(double h_i, double slope, const double p[3], const double s[3]) {
    return h_i + slope * std::sqrt((p[0] - s[0]) * (p[0] - s[0]) + (p[1] - s[1]) * (p[1] - s[1]) +
                                   (p[2] - s[2]) * (p[2] - s[2]));
}

}  // namespace

Gradation::Gradation(double ratio, double /*cell*/) : slope_(ratio > 1 ? ratio - 1 : 0) {}

size_t Gradation::size() const {
    size_t n = pending_.size();
    for (const auto& t : trees_) n += t.sources.size();
    return n;
}

void Gradation::add(const double p[3], double h) {
    if (!enabled()) return;
    pending_.push_back({p[0], p[1], p[2], h});
    smallest_ = std::min(smallest_, h);
    if (pending_.size() < kPending) return;
    // Carry the full buffer up like a binary counter.
    std::vector<Source> carry;
    carry.swap(pending_);
    for (size_t level = 0;; ++level) {
        if (level == trees_.size()) trees_.emplace_back();
        Tree& t = trees_[level];
        if (t.sources.empty()) {
            t.sources = std::move(carry);
            t.build();
            return;
        }
        carry.insert(carry.end(), t.sources.begin(), t.sources.end());
        t = Tree{};
    }
}

void Gradation::consolidate() {
    if (trees_.size() <= 1 && pending_.empty()) return;
    std::vector<Source> all;
    all.reserve(size());
    all.insert(all.end(), pending_.begin(), pending_.end());
    for (const auto& t : trees_) all.insert(all.end(), t.sources.begin(), t.sources.end());
    pending_.clear();
    trees_.clear();
    if (all.empty()) return;
    // The one tree sits at the level its size would reach, so that later
    // adds still carry up like a binary counter.
    size_t level = 0;
    while ((kPending << level) < all.size()) ++level;
    trees_.resize(level + 1);
    trees_[level].sources = std::move(all);
    trees_[level].build();
}

double Gradation::apply(const double p[3], double h) const {
    if (!enabled() || h <= smallest_) return h;
    for (const auto& s : pending_) h = std::min(h, bound(s[3], slope_, p, s.data()));
    for (const auto& t : trees_)
        if (!t.sources.empty()) t.query(p, slope_, h);
    return h;
}

void Gradation::Tree::build() {
    nodes.clear();
    nodes.reserve(2 * (sources.size() / kLeaf + 1));
    build(0, static_cast<std::uint32_t>(sources.size()));
}

std::int32_t Gradation::Tree::build(std::uint32_t begin, std::uint32_t end) {
    const auto id = static_cast<std::int32_t>(nodes.size());
    nodes.emplace_back();
    Node n{};
    n.begin = begin;
    n.end = end;
    n.h_min = 1e300;
    for (int c = 0; c < 3; ++c) {
        n.box[c] = 1e300;
        n.box[c + 3] = -1e300;
    }
    for (std::uint32_t i = begin; i < end; ++i) {
        const Source& s = sources[i];
        n.h_min = std::min(n.h_min, s[3]);
        for (int c = 0; c < 3; ++c) {
            n.box[c] = std::min(n.box[c], s[static_cast<size_t>(c)]);
            n.box[c + 3] = std::max(n.box[c + 3], s[static_cast<size_t>(c)]);
        }
    }
    if (end - begin > kLeaf) {
        int axis = 0;
        for (int c = 1; c < 3; ++c)
            if (n.box[c + 3] - n.box[c] > n.box[axis + 3] - n.box[axis]) axis = c;
        const std::uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(sources.begin() + begin, sources.begin() + mid, sources.begin() + end,
                         [axis](const Source& a, const Source& b) { return a[static_cast<size_t>(axis)] < b[static_cast<size_t>(axis)]; });
        n.left = build(begin, mid);
        n.right = build(mid, end);
    }
    nodes[static_cast<size_t>(id)] = n;
    return id;
}

void Gradation::Tree::query(const double p[3], double slope, double& h) const {
    // Lower bound of every source under a node: its smallest size plus the
    // slope times the distance from p to its box.
    auto lower = [&](const Node& n) {
        double d2 = 0;
        for (int c = 0; c < 3; ++c) {
            const double d = std::max({n.box[c] - p[c], 0.0, p[c] - n.box[c + 3]});
            d2 += d * d;
        }
        return n.h_min + slope * std::sqrt(d2);
    };
    std::int32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes[static_cast<size_t>(stack[--top])];
        if (lower(n) >= h) continue;
        if (n.left < 0) {
            for (std::uint32_t i = n.begin; i < n.end; ++i)
                h = std::min(h, bound(sources[i][3], slope, p, sources[i].data()));
            continue;
        }
        // Nearer child last, so it is searched first and tightens h.
        const Node& a = nodes[static_cast<size_t>(n.left)];
        const Node& b = nodes[static_cast<size_t>(n.right)];
        const bool left_first = lower(a) <= lower(b);
        stack[top++] = left_first ? n.right : n.left;
        stack[top++] = left_first ? n.left : n.right;
    }
}

}  // namespace capmesh::mesher
