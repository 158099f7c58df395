#include "geom/model_edges.h"

#include <algorithm>
#include <limits>
#include <map>

namespace capmesh::geom {

namespace {

bool point_at(const KernelView& k, int edge, double t, P3& p) {
    capmesh_curve_eval e{};
    if (!CAPMESH_SUCCEEDED(k.kernel().eval_edge(k.model(), edge, t, 0, &e))) return false;
    p = {e.p[0], e.p[1], e.p[2]};
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

}  // namespace

ModelEdges::ModelEdges(const KernelView& k, double spacing) : k_(k), grid_(2 * spacing) {
    const int n = k.count(CAPMESH_EDGE);
    edges_.resize(static_cast<size_t>(std::max(0, n)));
    for (int e = 0; e < n; ++e) {
        Edge& edge = edges_[static_cast<size_t>(e)];
        const auto info = k.edge(e);
        edge.info = info;
        edge.degenerate = info.degenerate != 0;
        edge.faces = k.adjacent(CAPMESH_EDGE, e, CAPMESH_FACE);
        edge.vertices = k.adjacent(CAPMESH_EDGE, e, CAPMESH_VERTEX);
        std::map<int, int> uses;
        for (int c : k.adjacent(CAPMESH_EDGE, e, CAPMESH_COEDGE)) ++uses[k.coedge(c).face];
        for (const auto& [f, count] : uses)
            if (count > 1) edge.seam_faces.push_back(f);
        double tol = 0;
        if (CAPMESH_SUCCEEDED(k.kernel().tolerance(k.model(), {CAPMESH_EDGE, e}, &tol)) && std::isfinite(tol))
            edge.tolerance = tol;
        if (edge.degenerate) continue;
        // A first pass at even t gives the length; the samples then lie at
        // even arc length, so a parametrization crowded at one end still
        // gets samples all along.
        const double t0 = info.t_range[0], t1 = info.t_range[1];
        constexpr int kFirst = 64;
        std::vector<double> ts, lengths;
        std::vector<P3> ps;
        for (int i = 0; i <= kFirst; ++i) {
            const double t = t0 + (t1 - t0) * i / kFirst;
            P3 p;
            if (!point_at(k, e, t, p)) continue;
            lengths.push_back(ps.empty() ? 0 : lengths.back() + norm(sub(p, ps.back())));
            ts.push_back(t);
            ps.push_back(p);
        }
        if (ps.size() < 2) continue;
        const double length = lengths.back();
        const int m = static_cast<int>(std::clamp(std::ceil(length / spacing), 8.0, 4096.0));
        size_t j = 0;
        for (int i = 0; i <= m; ++i) {
            const double s = length * i / m;
            while (j + 2 < lengths.size() && lengths[j + 1] < s) ++j;
            const double span = lengths[j + 1] - lengths[j];
            const double w = span > 0 ? std::clamp((s - lengths[j]) / span, 0.0, 1.0) : 0;
            const double t = ts[j] + w * (ts[j + 1] - ts[j]);
            P3 p;
            if (point_at(k, e, t, p)) edge.samples.push_back({p, t});
        }
        for (size_t i = 0; i + 1 < edge.samples.size(); ++i) {
            const Sample &a = edge.samples[i], &b = edge.samples[i + 1];
            P3 mid;
            double deviation = 0;
            if (point_at(k, e, 0.5 * (a.t + b.t), mid))
                deviation = norm(sub(mid, P3{0.5 * (a.p[0] + b.p[0]), 0.5 * (a.p[1] + b.p[1]), 0.5 * (a.p[2] + b.p[2])}));
            // A curve strays from its chord by about the sagitta at its middle;
            // twice that bounds it for the curves CAD holds.
            pieces_.push_back({e, a.t, b.t, 2 * deviation});
            max_deviation_ = std::max(max_deviation_, 2 * deviation);
            grid_.add(a.p, b.p, static_cast<uint32_t>(e));
        }
    }
}

bool ModelEdges::seam_of(int edge, int face) const {
    const auto& s = edges_[static_cast<size_t>(edge)].seam_faces;
    return std::find(s.begin(), s.end(), face) != s.end();
}

ModelEdges::Near ModelEdges::foot(int edge, const P3& p, double seed_t) const {
    double t = seed_t, closest[3], d = 0;
    const auto& K = k_.kernel();
    Near best{edge, std::numeric_limits<double>::infinity(), seed_t};
    if (CAPMESH_SUCCEEDED(K.project_edge(k_.model(), edge, p.data(), &seed_t, &t, closest, &d)) && std::isfinite(d))
        best = {edge, d, t};
    // A seed across a closed edge's seam from p may lead a kernel's local
    // search astray: the global search settles it.
    if (best.distance > tolerance(edge) && CAPMESH_SUCCEEDED(K.project_edge(k_.model(), edge, p.data(), nullptr, &t, closest, &d)) &&
        std::isfinite(d) && d < best.distance)
        best = {edge, d, t};
    return best;
}

std::vector<std::pair<double, double>> ModelEdges::piece(int edge, double t0, double t1) const {
    const auto& i = info(edge);
    const double lo = i.t_range[0], hi = i.t_range[1], range = hi - lo;
    if (t0 > t1) std::swap(t0, t1);
    if (!i.closed || t1 - t0 <= 0.5 * range) return {{t0, t1}};
    return {{lo, t0}, {t1, hi}};
}

double ModelEdges::piece_sagitta(int edge, double t0, double t1) const {
    P3 a, b;
    if (!point_at(k_, edge, t0, a) || !point_at(k_, edge, t1, b)) return 0;
    double worst = 0;
    constexpr int kSamples = 8;
    for (const auto& [lo, hi] : piece(edge, t0, t1))
        for (int s = 1; s < kSamples; ++s) {
            P3 p;
            if (point_at(k_, edge, lo + (hi - lo) * s / kSamples, p)) worst = std::max(worst, point_segment_distance(p, a, b));
        }
    return worst;
}

std::vector<ModelEdges::Near> ModelEdges::near(const P3& p, double r) const {
    // The polyline finds the candidates; the kernel measures each.
    struct Seed {
        double distance, t, deviation;
    };
    std::map<int, Seed> seeds;
    grid_.within(p, r + max_deviation_, [&](uint32_t i, double d, double along) {
        const Piece& piece = pieces_[i];
        if (d > r + piece.deviation) return;
        const Seed seed{d, piece.t0 + along * (piece.t1 - piece.t0), piece.deviation};
        auto [it, added] = seeds.try_emplace(piece.edge, seed);
        if (!added && d < it->second.distance) it->second = seed;
    });
    std::vector<Near> out;
    for (const auto& [edge, seed] : seeds) {
        double t = seed.t, closest[3], exact = 0;
        // A projection that lands farther than the polyline allows found
        // another local minimum: the polyline's distance stands then.
        const bool projected =
            CAPMESH_SUCCEEDED(k_.kernel().project_edge(k_.model(), edge, p.data(), &seed.t, &t, closest, &exact)) &&
            std::isfinite(exact) && exact <= seed.distance + seed.deviation;
        const Near n{edge, projected ? exact : seed.distance, projected ? t : seed.t};
        if (n.distance <= r) out.push_back(n);
    }
    std::sort(out.begin(), out.end(), [](const Near& a, const Near& b) { return a.distance < b.distance; });
    return out;
}

}  // namespace capmesh::geom
