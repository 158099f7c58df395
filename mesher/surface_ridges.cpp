#include "surface_ridges.h"

#include "geom/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace capmesh::mesher {

bool surface_may_have_ridges(capmesh_geometry_type surface) {
    switch (surface) {
        case CAPMESH_GEOM_PLANE:
        case CAPMESH_GEOM_CYLINDER:
        case CAPMESH_GEOM_CONE:
        case CAPMESH_GEOM_SPHERE:
        case CAPMESH_GEOM_TORUS:
            return false;
        default:
            return true;
    }
}

std::vector<std::pair<size_t, size_t>> flag_runs(const std::vector<char>& flags, size_t from, size_t to) {
    std::vector<std::pair<size_t, size_t>> out;
    for (size_t i = from; i <= to && i < flags.size(); ++i) {
        if (!flags[i]) continue;
        size_t last = i;
        while (last + 1 <= to && last + 1 < flags.size() && flags[last + 1]) ++last;
        out.push_back({i, last});
        i = last;
    }
    return out;
}

namespace {

using SizeFn = std::function<double(const double uv[2])>;

struct Sample {
    bool ok = false;  // a position and a unit normal
    P3 p{}, n{}, du{}, dv{};
};

class Sampler {
public:
    Sampler(const KernelView& k, int face, RidgeSearchStats& stats) : k_(k), face_(face), stats_(stats) {}
    Sample at(const double uv[2]) const {
        ++stats_.evaluations;
        capmesh_surface_eval s{};
        Sample out;
        if (!CAPMESH_SUCCEEDED(k_.kernel().eval_face(k_.model(), face_, uv, 1, &s))) return out;
        out.p = {s.p[0], s.p[1], s.p[2]};
        out.du = {s.du[0], s.du[1], s.du[2]};
        out.dv = {s.dv[0], s.dv[1], s.dv[2]};
        const P3 n = cross(out.du, out.dv);
        const double scale = norm(out.du) + norm(out.dv), len = norm(n);
        // A singular point has no normal to compare.
        if (!(len > 1e-6 * scale * scale)) return out;
        out.n = {n[0] / len, n[1] / len, n[2] / len};
        out.ok = true;
        return out;
    }

private:
    const KernelView& k_;
    int face_;
    RidgeSearchStats& stats_;
};

struct Crest {
    double uv[2];
    P3 xyz, n;
    double size;
    int axis;     // 0: found on a u-line of the grid, 1: on a v-line
    double step;  // that grid line's parameter step
};

// The crest on the uv segment a -> b (along grid axis `axis`, whose step is
// `step`), whose end samples are sa and sb, when the surface turns there by
// kRidgeTurnDeg or more. With `concentrated`, most of the turn must also lie
// within kRidgeHalfWidth sizes of the crest: the segment is longer than that
// window, and a gentle bend sampled sparsely turns as much.
std::optional<Crest> crest_between(const Sampler& sampler, const double a[2], const double b[2], const Sample& sa,
                                   const Sample& sb, const SizeFn& size, int axis, double step, bool concentrated) {
    if (!sa.ok || !sb.ok) return std::nullopt;
    const double turn = angle_between(sa.n, sb.n);
    if (turn < kRidgeTurnDeg) return std::nullopt;
    const P3 d = sub(sa.n, sb.n);  // n . d: positive on a's flank, negative on b's
    const auto point = [&](double s) { return std::array<double, 2>{a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])}; };
    double lo = 0, hi = 1;
    P3 p_lo = sa.p, p_hi = sb.p;
    const double h0 = size(a);
    for (int i = 0; i < 48 && norm(sub(p_hi, p_lo)) > 1e-4 * h0; ++i) {
        const double mid = 0.5 * (lo + hi);
        const auto uv = point(mid);
        const Sample s = sampler.at(uv.data());
        if (!s.ok) return std::nullopt;
        if (dot(s.n, d) > 0) lo = mid, p_lo = s.p;
        else hi = mid, p_hi = s.p;
    }
    const double c = 0.5 * (lo + hi);
    const auto uv = point(c);
    const Sample sc = sampler.at(uv.data());
    if (!sc.ok) return std::nullopt;
    const double h = size(uv.data());
    if (!(h > 0)) return std::nullopt;
    const Crest out{{uv[0], uv[1]}, sc.p, sc.n, h, axis, step};
    if (!concentrated) return out;
    // The window of kRidgeHalfWidth sizes either side, in the segment's parameter.
    P3 along{};
    for (int j = 0; j < 3; ++j) along[static_cast<size_t>(j)] = sc.du[static_cast<size_t>(j)] * (b[0] - a[0]) + sc.dv[static_cast<size_t>(j)] * (b[1] - a[1]);
    const double speed = norm(along);
    if (!(speed > 0)) return std::nullopt;
    const double ds = kRidgeHalfWidth * h / speed;
    // A segment shorter than the window cannot tell a ridge from a bend.
    if (c - ds < 0 && c + ds > 1) return std::nullopt;
    const auto left = point(std::max(0.0, c - ds)), right = point(std::min(1.0, c + ds));
    const Sample sl = sampler.at(left.data()), sr = sampler.at(right.data());
    if (!sl.ok || !sr.ok || angle_between(sl.n, sr.n) < kRidgeConcentration * turn) return std::nullopt;
    return out;
}

// The crests along one grid line (samples at uv, in order): where the normal
// turns by kRidgeTurnDeg within 2 kRidgeHalfWidth sizes of arc, whether the
// line's samples are sparse there (one long grid edge: the turn must be
// concentrated) or dense (the parametrization slows down on a leading edge:
// several short ones). Each run of such edges gives one crest, the point
// halfway in normal between the run's ends, returned with the grid edge it
// lies on. A run at the line's end, whose far flank is unseen, gives none.
std::vector<std::pair<int, Crest>> line_crests(const Sampler& sampler, const std::vector<std::array<double, 2>>& uv,
                                               const std::vector<const Sample*>& s, const SizeFn& size, double h, int axis,
                                               double step) {
    const size_t n = uv.size();
    std::vector<std::pair<int, Crest>> out;
    std::vector<double> arc(n, 0);
    for (size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + norm(sub(s[i]->p, s[i - 1]->p));
    std::vector<char> hot(n, 0);  // hot[i]: the edge i -> i + 1
    const double window = 2 * kRidgeHalfWidth * h;
    for (size_t i = 0; i + 1 < n; ++i) {
        if (!s[i]->ok) continue;
        for (size_t j = i + 1; j < n && s[j]->ok; ++j) {
            const bool turns = angle_between(s[i]->n, s[j]->n) >= kRidgeTurnDeg;
            if (turns && (j == i + 1 || arc[j] - arc[i] <= window))
                for (size_t e = i; e < j; ++e) hot[e] = 1;
            if (arc[j] - arc[i] > window) break;
        }
    }
    for (const auto& [first, last] : flag_runs(hot, 0, n - 2)) {
        const size_t i0 = first, j0 = last + 1;
        if (i0 == 0 || j0 == n - 1) continue;
        const bool sparse = j0 == i0 + 1 && arc[j0] - arc[i0] > window;
        auto c = crest_between(sampler, uv[i0].data(), uv[j0].data(), *s[i0], *s[j0], size, axis, step, sparse);
        if (!c) continue;
        // The grid edge the crest lies on.
        size_t k = i0;
        while (k + 1 < j0 && (uv[k + 1][static_cast<size_t>(axis)] - c->uv[axis]) * (uv[j0][static_cast<size_t>(axis)] - uv[i0][static_cast<size_t>(axis)]) <= 0) ++k;
        out.push_back({static_cast<int>(k), *c});
    }
    return out;
}

// The 3D length of the iso-line of `axis` (0: along u) at the other
// parameter `at`, from 32 chords.
double iso_length(const Sampler& sampler, const capmesh_face_info& info, int axis, double at) {
    double length = 0;
    P3 prev{};
    bool have = false;
    for (int i = 0; i <= 32; ++i) {
        const double s = i / 32.0;
        const double uv[2] = {axis == 0 ? info.u_range[0] + s * (info.u_range[1] - info.u_range[0]) : at,
                              axis == 0 ? at : info.v_range[0] + s * (info.v_range[1] - info.v_range[0])};
        const Sample x = sampler.at(uv);
        if (have) length += norm(sub(x.p, prev));
        prev = x.p;
        have = true;
    }
    return length;
}

// The grid: about half a size apart in 3D along each parameter, nodes at
// cell centres of the box (a crease on a knot line at a simple fraction of
// the box then falls between nodes, not on them). At most kMaxGridNodes.
constexpr double kGridSpacing = 0.5;
constexpr long kMaxGridNodes = 1L << 19;
// A resampled point is sought on the crest within this many grid steps.
constexpr double kRelocation = 1.5;

}  // namespace

std::vector<RidgeChain> find_surface_ridges(const KernelView& k, int face, const SizeFn& size, RidgeSearchStats* stats) {
    RidgeSearchStats local;
    RidgeSearchStats& st = stats ? *stats : local;
    const capmesh_face_info info = k.face(face);
    if (!surface_may_have_ridges(info.surface)) return {};
    const Sampler sampler(k, face, st);
    const double u0 = info.u_range[0], du = info.u_range[1] - info.u_range[0];
    const double v0 = info.v_range[0], dv = info.v_range[1] - info.v_range[0];
    if (!(du > 0) || !(dv > 0)) return {};
    double length_u = 0, length_v = 0;
    std::vector<double> sizes;
    for (int i = 0; i < 3; ++i) {
        length_u = std::max(length_u, iso_length(sampler, info, 0, v0 + (i + 0.5) / 3 * dv));
        length_v = std::max(length_v, iso_length(sampler, info, 1, u0 + (i + 0.5) / 3 * du));
        for (int j = 0; j < 3; ++j) {
            const double uv[2] = {u0 + (i + 0.5) / 3 * du, v0 + (j + 0.5) / 3 * dv};
            sizes.push_back(size(uv));
        }
    }
    std::nth_element(sizes.begin(), sizes.begin() + 4, sizes.end());
    const double h = sizes[4];
    if (!(h > 0)) return {};
    double nu = std::clamp(std::ceil(length_u / (kGridSpacing * h)), 4.0, 4096.0);
    double nv = std::clamp(std::ceil(length_v / (kGridSpacing * h)), 4.0, 4096.0);
    if (nu * nv > kMaxGridNodes) {
        const double f = std::sqrt(kMaxGridNodes / (nu * nv));
        nu = std::max(4.0, std::floor(nu * f));
        nv = std::max(4.0, std::floor(nv * f));
    }
    const int NU = static_cast<int>(nu), NV = static_cast<int>(nv);
    const auto node_uv = [&](int i, int j) { return std::array<double, 2>{u0 + (i + 0.5) / NU * du, v0 + (j + 0.5) / NV * dv}; };
    std::vector<Sample> grid(static_cast<size_t>(NU) * static_cast<size_t>(NV));
    for (int j = 0; j < NV; ++j)
        for (int i = 0; i < NU; ++i) {
            const auto uv = node_uv(i, j);
            grid[static_cast<size_t>(i + NU * j)] = sampler.at(uv.data());
        }
    const auto sample = [&](int i, int j) -> const Sample& { return grid[static_cast<size_t>(i + NU * j)]; };

    // Crests on the grid's u-edges (i, j)-(i+1, j) and v-edges (i, j)-(i, j+1).
    std::vector<Crest> crests;
    std::vector<int> on_u(static_cast<size_t>(NU) * static_cast<size_t>(NV), -1), on_v(on_u.size(), -1);
    for (int axis = 0; axis < 2; ++axis) {
        const int lines = axis == 0 ? NV : NU, along = axis == 0 ? NU : NV;
        for (int l = 0; l < lines; ++l) {
            std::vector<std::array<double, 2>> uv;
            std::vector<const Sample*> line;
            for (int m = 0; m < along; ++m) {
                const int i = axis == 0 ? m : l, j = axis == 0 ? l : m;
                uv.push_back(node_uv(i, j));
                line.push_back(&sample(i, j));
            }
            for (auto& [edge, c] : line_crests(sampler, uv, line, size, h, axis, axis == 0 ? du / NU : dv / NV)) {
                const int i = axis == 0 ? edge : l, j = axis == 0 ? l : edge;
                (axis == 0 ? on_u : on_v)[static_cast<size_t>(i + NU * j)] = static_cast<int>(crests.size());
                crests.push_back(c);
            }
        }
    }
    if (crests.empty()) return {};

    // Marching squares: the crests on the edges of one cell are linked, the
    // nearest pairs first, when their normals agree (one ridge, not two).
    std::vector<std::array<int, 2>> links(crests.size(), {-1, -1});
    const auto link = [&](int x, int y) {
        auto& lx = links[static_cast<size_t>(x)];
        auto& ly = links[static_cast<size_t>(y)];
        const int sx = lx[0] < 0 ? 0 : lx[1] < 0 ? 1 : -1, sy = ly[0] < 0 ? 0 : ly[1] < 0 ? 1 : -1;
        if (sx < 0 || sy < 0 || lx[0] == y) return;
        lx[static_cast<size_t>(sx)] = y;
        ly[static_cast<size_t>(sy)] = x;
    };
    for (int j = 0; j + 1 < NV; ++j)
        for (int i = 0; i + 1 < NU; ++i) {
            std::vector<int> here;
            for (int c : {on_u[static_cast<size_t>(i + NU * j)], on_u[static_cast<size_t>(i + NU * (j + 1))],
                          on_v[static_cast<size_t>(i + NU * j)], on_v[static_cast<size_t>(i + 1 + NU * j)]})
                if (c >= 0) here.push_back(c);
            while (here.size() >= 2) {
                double best = INFINITY;
                size_t bx = 0, by = 0;
                for (size_t x = 0; x < here.size(); ++x)
                    for (size_t y = x + 1; y < here.size(); ++y) {
                        const double d = norm(sub(crests[static_cast<size_t>(here[x])].xyz, crests[static_cast<size_t>(here[y])].xyz));
                        if (d < best) best = d, bx = x, by = y;
                    }
                const Crest& cx = crests[static_cast<size_t>(here[bx])];
                const Crest& cy = crests[static_cast<size_t>(here[by])];
                if (angle_between(cx.n, cy.n) < 45) link(here[bx], here[by]);
                here.erase(here.begin() + static_cast<long>(by));
                here.erase(here.begin() + static_cast<long>(bx));
            }
        }

    // Chains: from each end, then what is left (closed ridges).
    std::vector<char> used(crests.size(), 0);
    std::vector<std::vector<int>> chains;
    const auto walk = [&](int start) {
        std::vector<int> chain{start};
        used[static_cast<size_t>(start)] = 1;
        int prev = -1, at = start;
        for (;;) {
            int next = -1;
            for (int n : links[static_cast<size_t>(at)])
                if (n >= 0 && n != prev && !used[static_cast<size_t>(n)]) next = n;
            if (next < 0) break;
            used[static_cast<size_t>(next)] = 1;
            chain.push_back(next);
            prev = at;
            at = next;
        }
        // A closed ridge comes back to its start.
        if (chain.size() > 2 && (links[static_cast<size_t>(at)][0] == start || links[static_cast<size_t>(at)][1] == start))
            chain.push_back(start);
        return chain;
    };
    for (size_t c = 0; c < crests.size(); ++c)
        if (!used[c] && (links[c][0] < 0) != (links[c][1] < 0)) chains.push_back(walk(static_cast<int>(c)));
    for (size_t c = 0; c < crests.size(); ++c)
        if (!used[c] && links[c][0] >= 0) chains.push_back(walk(static_cast<int>(c)));

    // Resampled at the local size, each new point put back on the crest
    // across the grid line its nearer crest was found on.
    std::vector<RidgeChain> out;
    for (const auto& chain : chains) {
        if (chain.size() < 2) continue;
        std::vector<double> at{0};  // length in local sizes from the chain's start
        for (size_t i = 1; i < chain.size(); ++i) {
            const Crest& p = crests[static_cast<size_t>(chain[i - 1])];
            const Crest& q = crests[static_cast<size_t>(chain[i])];
            const double d = norm(sub(q.xyz, p.xyz));
            at.push_back(at.back() + d / (0.5 * (p.size + q.size)));
        }
        if (at.back() < 1) continue;  // shorter than a size: no edge to keep
        const int segments = std::max(1, static_cast<int>(std::lround(at.back())));
        RidgeChain points;
        size_t seg = 1;
        for (int s = 0; s <= segments; ++s) {
            const double target = at.back() * s / segments;
            while (seg + 1 < at.size() && at[seg] < target) ++seg;
            const Crest& p = crests[static_cast<size_t>(chain[seg - 1])];
            const Crest& q = crests[static_cast<size_t>(chain[seg])];
            if (s == 0 || s == segments) {
                const Crest& e = s == 0 ? crests[static_cast<size_t>(chain.front())] : crests[static_cast<size_t>(chain.back())];
                points.push_back({{e.uv[0], e.uv[1]}, e.xyz});
                continue;
            }
            const double w = at[seg] > at[seg - 1] ? (target - at[seg - 1]) / (at[seg] - at[seg - 1]) : 0;
            double uv[2] = {p.uv[0] + w * (q.uv[0] - p.uv[0]), p.uv[1] + w * (q.uv[1] - p.uv[1])};
            const Crest& near = w < 0.5 ? p : q;
            double a[2] = {uv[0], uv[1]}, b[2] = {uv[0], uv[1]};
            a[near.axis] = std::max(near.axis == 0 ? info.u_range[0] : info.v_range[0], uv[near.axis] - kRelocation * near.step);
            b[near.axis] = std::min(near.axis == 0 ? info.u_range[1] : info.v_range[1], uv[near.axis] + kRelocation * near.step);
            if (auto c = crest_between(sampler, a, b, sampler.at(a), sampler.at(b), size, near.axis, near.step, false)) {
                points.push_back({{c->uv[0], c->uv[1]}, c->xyz});
                continue;
            }
            const Sample x = sampler.at(uv);
            points.push_back({{uv[0], uv[1]}, x.p});
        }
        out.push_back(std::move(points));
    }
    return out;
}

}  // namespace capmesh::mesher
