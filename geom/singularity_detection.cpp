#include "geom/singularity_detection.h"

#include "geom/quality.h"

#include <algorithm>
#include <cmath>

namespace capmesh::geom {

namespace {

struct Sample {
    P3 p, du, dv;
    bool ok = false;
};

Sample eval(const KernelView& k, int face, double u, double v) {
    capmesh_surface_eval s{};
    const double uv[2] = {u, v};
    Sample out;
    out.ok = CAPMESH_SUCCEEDED(k.kernel().eval_face(k.model(), face, uv, 1, &s));
    out.p = {s.p[0], s.p[1], s.p[2]};
    out.du = {s.du[0], s.du[1], s.du[2]};
    out.dv = {s.dv[0], s.dv[1], s.dv[2]};
    return out;
}

// The relative size below which a length or a normal counts as vanished.
constexpr double kVanish = 1e-7;
constexpr int kGrid = 24;

}  // namespace

std::vector<capmesh_singularity> detect_singularities(const KernelView& k, int face) {
    std::vector<capmesh_singularity> out;
    const auto info = k.face(face);
    const double u0 = info.u_range[0], u1 = info.u_range[1], v0 = info.v_range[0], v1 = info.v_range[1];
    // The face's 3D scale and its typical |du||dv| (median over a grid).
    P3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    std::vector<double> areas;
    std::vector<std::vector<Sample>> grid(kGrid + 1, std::vector<Sample>(kGrid + 1));
    for (int i = 0; i <= kGrid; ++i)
        for (int j = 0; j <= kGrid; ++j) {
            Sample& s = grid[static_cast<size_t>(i)][static_cast<size_t>(j)];
            s = eval(k, face, u0 + (u1 - u0) * i / kGrid, v0 + (v1 - v0) * j / kGrid);
            if (!s.ok) continue;
            for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], s.p[c]), hi[c] = std::max(hi[c], s.p[c]);
            areas.push_back(norm(s.du) * norm(s.dv));
        }
    if (areas.empty()) return out;
    const double scale = norm(sub(hi, lo));
    std::nth_element(areas.begin(), areas.begin() + static_cast<std::ptrdiff_t>(areas.size() / 2), areas.end());
    const double typical = areas[areas.size() / 2];
    if (!(scale > 0) || !(typical > 0)) return out;

    // Degenerate edges of the face's loops.
    for (int l : k.adjacent(CAPMESH_FACE, face, CAPMESH_LOOP))
        for (int co : k.adjacent(CAPMESH_LOOP, l, CAPMESH_COEDGE)) {
            const auto ci = k.coedge(co);
            const auto ei = k.edge(ci.edge);
            if (!ei.degenerate) continue;
            capmesh_singularity s{};
            s.kind = CAPMESH_SING_DEGENERATE_EDGE;
            s.face = face;
            s.edge = ci.edge;
            s.side = CAPMESH_SIDE_NONE;
            const capmesh_pcurve_eval a = k.pcurve_point(co, ei.t_range[0]), b = k.pcurve_point(co, ei.t_range[1]);
            s.uv[0] = a.uv[0], s.uv[1] = a.uv[1], s.uv_end[0] = b.uv[0], s.uv_end[1] = b.uv[1];
            if (ei.start_vertex >= 0) {
                const auto p = k.vertex_point(ei.start_vertex);
                s.p[0] = p[0], s.p[1] = p[1], s.p[2] = p[2];
            }
            out.push_back(s);
        }

    // Collapsed sides: the side's samples all map to one 3D point.
    const int sides[4] = {CAPMESH_SIDE_UMIN, CAPMESH_SIDE_UMAX, CAPMESH_SIDE_VMIN, CAPMESH_SIDE_VMAX};
    for (int side : sides) {
        double extent = 0;
        P3 first{};
        bool any = false;
        for (int i = 0; i <= kGrid; ++i) {
            const Sample& s = side == CAPMESH_SIDE_UMIN   ? grid[0][static_cast<size_t>(i)]
                              : side == CAPMESH_SIDE_UMAX ? grid[kGrid][static_cast<size_t>(i)]
                              : side == CAPMESH_SIDE_VMIN ? grid[static_cast<size_t>(i)][0]
                                                          : grid[static_cast<size_t>(i)][kGrid];
            if (!s.ok) continue;
            if (!any) first = s.p, any = true;
            extent = std::max(extent, norm(sub(s.p, first)));
        }
        if (!any || extent > kVanish * scale) continue;
        capmesh_singularity s{};
        s.kind = CAPMESH_SING_COLLAPSED_SIDE;
        s.face = face;
        s.edge = -1;
        s.side = side;
        const bool u_side = side == CAPMESH_SIDE_UMIN || side == CAPMESH_SIDE_UMAX;
        const double fixed = side == CAPMESH_SIDE_UMIN ? u0 : side == CAPMESH_SIDE_UMAX ? u1 : side == CAPMESH_SIDE_VMIN ? v0 : v1;
        s.uv[0] = u_side ? fixed : u0, s.uv[1] = u_side ? v0 : fixed;
        s.uv_end[0] = u_side ? fixed : u1, s.uv_end[1] = u_side ? v1 : fixed;
        s.p[0] = first[0], s.p[1] = first[1], s.p[2] = first[2];
        out.push_back(s);
    }

    // Collapsed interior points: |du x dv| vanishes relative to the face's
    // typical |du||dv|. Grid minima away from the sides, then refined by a
    // shrinking pattern search.
    auto ratio = [&](double u, double v) {
        const Sample s = eval(k, face, u, v);
        return s.ok ? norm(cross(s.du, s.dv)) / typical : 1e300;
    };
    for (int i = 1; i < kGrid; ++i)
        for (int j = 1; j < kGrid; ++j) {
            const Sample& s = grid[static_cast<size_t>(i)][static_cast<size_t>(j)];
            if (!s.ok) continue;
            const double r = norm(cross(s.du, s.dv)) / typical;
            bool minimum = true;
            for (int a = -1; a <= 1 && minimum; ++a)
                for (int b = -1; b <= 1 && minimum; ++b) {
                    if (a == 0 && b == 0) continue;
                    const Sample& n = grid[static_cast<size_t>(i + a)][static_cast<size_t>(j + b)];
                    if (n.ok && norm(cross(n.du, n.dv)) / typical < r) minimum = false;
                }
            if (!minimum || r > 0.05) continue;
            double u = u0 + (u1 - u0) * i / kGrid, v = v0 + (v1 - v0) * j / kGrid, best = r;
            double hu = (u1 - u0) / kGrid, hv = (v1 - v0) / kGrid;
            for (int step = 0; step < 60 && best > kVanish; ++step) {
                bool moved = false;
                for (auto [a, b] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
                    const double cu = std::clamp(u + a * hu, u0, u1), cv = std::clamp(v + b * hv, v0, v1);
                    const double q = ratio(cu, cv);
                    if (q < best) best = q, u = cu, v = cv, moved = true;
                }
                if (!moved) hu *= 0.5, hv *= 0.5;
            }
            if (best > kVanish) continue;
            const double margin = 1e-6 * std::max(u1 - u0, v1 - v0);
            if (u - u0 < margin || u1 - u < margin || v - v0 < margin || v1 - v < margin) continue;  // a side's
            capmesh_singularity c{};
            c.kind = CAPMESH_SING_COLLAPSED_POINT;
            c.face = face;
            c.edge = -1;
            c.side = CAPMESH_SIDE_NONE;
            c.uv[0] = c.uv_end[0] = u;
            c.uv[1] = c.uv_end[1] = v;
            const Sample at = eval(k, face, u, v);
            c.p[0] = at.p[0], c.p[1] = at.p[1], c.p[2] = at.p[2];
            out.push_back(c);
        }
    return out;
}

}  // namespace capmesh::geom
