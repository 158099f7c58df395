#include "geom/face_domain.h"

#include <algorithm>
#include <cmath>

namespace capmesh::geom {

FaceDomain::FaceDomain(const KernelView& k, int face, int samples) : info_(k.face(face)) {
    const double period[2] = {info_.periodic_u ? info_.period_u : 0, info_.periodic_v ? info_.period_v : 0};
    for (int l : k.adjacent(CAPMESH_FACE, face, CAPMESH_LOOP)) {
        std::vector<UV> poly;
        double shift[2] = {0, 0};
        for (int co : k.adjacent(CAPMESH_LOOP, l, CAPMESH_COEDGE)) {
            const auto ci = k.coedge(co);
            const auto ei = k.edge(ci.edge);
            for (int s = 0; s < samples; ++s) {
                const double w = static_cast<double>(s) / samples;
                const double t = ci.sense > 0 ? ei.t_range[0] + w * (ei.t_range[1] - ei.t_range[0])
                                              : ei.t_range[1] - w * (ei.t_range[1] - ei.t_range[0]);
                capmesh_pcurve_eval pc{};
                if (!CAPMESH_SUCCEEDED(k.kernel().eval_pcurve(k.model(), co, t, 0, &pc))) {
                    valid_ = closed_ = false;
                    return;
                }
                UV p{pc.uv[0] + shift[0], pc.uv[1] + shift[1]};
                if (s == 0 && !poly.empty())
                    for (int d = 0; d < 2; ++d)
                        if (period[d] > 0) {
                            const double jump = period[d] * std::round((poly.back()[static_cast<size_t>(d)] - p[static_cast<size_t>(d)]) / period[d]);
                            shift[d] += jump;
                            p[static_cast<size_t>(d)] += jump;
                        }
                poly.push_back(p);
            }
        }
        bool closed = poly.size() >= 3;
        for (int d = 0; d < 2; ++d)
            if (closed && period[d] > 0 &&
                std::fabs(poly.back()[static_cast<size_t>(d)] - poly.front()[static_cast<size_t>(d)]) > 0.5 * period[d])
                closed = false;
        closed_ = closed_ && closed;
        loop_closed_.push_back(closed);
        loops_.push_back(std::move(poly));
    }
}

double FaceDomain::signed_area(size_t i) const {
    if (i >= loops_.size() || !loop_closed_[i]) return 0;
    const auto& p = loops_[i];
    double area = 0;
    for (size_t a = 0; a < p.size(); ++a) {
        const UV &x = p[a], &y = p[(a + 1) % p.size()];
        area += x[0] * y[1] - y[0] * x[1];
    }
    return 0.5 * area;
}

bool FaceDomain::contains(const UV& uv) const {
    // Even-odd along a ray: along +u, or along +v where a loop wraps around
    // the u period (a band of a cylinder or a sphere, whose loops do not
    // close but cross every line of constant u once).
    const double period[2] = {info_.periodic_u ? info_.period_u : 0, info_.periodic_v ? info_.period_v : 0};
    bool wraps[2] = {false, false};
    for (size_t l = 0; l < loops_.size(); ++l)
        if (!loop_closed_[l] && !loops_[l].empty())
            for (int d = 0; d < 2; ++d)
                if (period[d] > 0 && std::fabs(loops_[l].back()[static_cast<size_t>(d)] - loops_[l].front()[static_cast<size_t>(d)]) >
                                         0.5 * period[d])
                    wraps[d] = true;
    if (wraps[0] && wraps[1]) return true;
    const size_t along = wraps[0] ? 1 : 0, across = 1 - along;  // the ray runs along `along`
    int crossings = 0;
    for (size_t l = 0; l < loops_.size(); ++l) {
        const auto& p = loops_[l];
        if (p.size() < 2) continue;
        // The query on the loop's sheet of each period.
        UV q = uv;
        for (size_t d = 0; d < 2; ++d)
            if (period[d] > 0) {
                double lo = p[0][d];
                for (const UV& x : p) lo = std::min(lo, x[d]);
                q[d] = lo + std::fmod(std::fmod(q[d] - lo, period[d]) + period[d], period[d]);
            }
        const size_t segments = loop_closed_[l] ? p.size() : p.size() - 1;
        for (size_t i = 0; i < segments; ++i) {
            const UV &a = p[i], &b = p[(i + 1) % p.size()];
            if ((a[across] <= q[across]) == (b[across] <= q[across])) continue;
            const double at = a[along] + (q[across] - a[across]) * (b[along] - a[along]) / (b[across] - a[across]);
            crossings += at > q[along];
        }
    }
    return crossings % 2 == 1;
}

double FaceDomain::distance_to_loops(const UV& uv) const {
    double best = INFINITY;
    for (const auto& p : loops_)
        for (size_t i = 0; i < p.size(); ++i) {
            const UV &a = p[i], &b = p[(i + 1) % p.size()];
            const double ex = b[0] - a[0], ey = b[1] - a[1], l2 = ex * ex + ey * ey;
            const double q = l2 > 0 ? std::clamp(((uv[0] - a[0]) * ex + (uv[1] - a[1]) * ey) / l2, 0.0, 1.0) : 0;
            best = std::min(best, std::hypot(uv[0] - a[0] - q * ex, uv[1] - a[1] - q * ey));
        }
    return best;
}

}  // namespace capmesh::geom
