#include "singular_layer_builder.h"

#include "initial_mesh.h"
#include "singular_layers.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace capmesh::mesher::front_detail {
namespace {

LayerPoint boundary_point(const Front& f, int v, double key) {
    LayerPoint p;
    p.uv[0] = f.fm.uv.uv(v)[0];
    p.uv[1] = f.fm.uv.uv(v)[1];
    p.xyz = f.p(v);
    p.key = key;
    p.vertex = v;
    return p;
}

// Connects stripe `in` (towards the singular side) to stripe `out`, both
// ordered by key from the B side to the C side, starting from the front edge
// in[0] -> out[0]. Points with the same key are joined (level matching);
// between two matches, a 1D front picks each next triangle, advancing on the
// inner or the outer stripe, in key order (the better triangle in 3D on a tie).
bool connect_stripes(Front& f, const std::vector<LayerPoint>& in, const std::vector<LayerPoint>& out, int layer) {
    std::vector<std::pair<size_t, size_t>> matches;
    for (size_t i = 0, j = 0; i < in.size() && j < out.size();) {
        if (in[i].key == out[j].key) matches.push_back({i++, j++});
        else if (in[i].key < out[j].key) ++i;
        else ++j;
    }
    if (matches.empty() || matches.front() != std::pair<size_t, size_t>{0, 0} ||
        matches.back() != std::pair<size_t, size_t>{in.size() - 1, out.size() - 1})
        return false;
    size_t i = 0, j = 0, next = 1;
    while (i + 1 < in.size() || j + 1 < out.size()) {
        while (next < matches.size() && (matches[next].first <= i && matches[next].second <= j)) ++next;
        const auto [mi, mj] = matches[next];
        const int a = in[i].vertex, b = out[j].vertex;
        struct Move {
            bool outer;
            int c;
            double quality;
        };
        std::vector<Move> moves;
        // Along a collapsed side the next copy of the singular point is taken
        // while it lies behind the outer stripe, so that each fan triangle
        // uses the copy whose uv matches it (its uv centroid then lies where
        // the triangle is in 3D).
        const bool apex_behind = i < mi && f.dist(in[i].vertex, in[i + 1].vertex) == 0 && in[i + 1].key <= out[j].key;
        if (j < mj && !apex_behind) moves.push_back({true, out[j + 1].vertex, 0});
        if (i < mi) moves.push_back({false, in[i + 1].vertex, 0});
        for (Move& m : moves) {
            m.quality = orient2d(f.fm.uv.uv(a), f.fm.uv.uv(b), f.fm.uv.uv(m.c)) > 0 ? gamma_quality(f.p(a), f.p(b), f.p(m.c)) : -1;
        }
        // The stripe whose next point comes first by key advances first, the
        // better triangle on a tie: chosen by quality alone, the outer stripe
        // of a graded apex ran three points ahead of the inner one, and the
        // triangle that had to close the gap folded.
        auto next_key = [&](const Move& m) { return m.outer ? out[j + 1].key : in[i + 1].key; };
        std::sort(moves.begin(), moves.end(), [&](const Move& x, const Move& y) {
            const double kx = next_key(x), ky = next_key(y);
            if (std::abs(kx - ky) > 1e-12) return kx < ky;
            return x.quality > y.quality;
        });
        bool built = false;
        for (const Move& m : moves) {
            if (m.quality < 0 || !f.build(a, b, m.c, layer, true)) continue;
            (m.outer ? j : i) += 1;
            built = true;
            break;
        }
        if (!built) return false;
    }
    return true;
}

}  // namespace

std::vector<SingularLayers> build_singular_layers(Front& f, const std::vector<std::pair<int, int>>& boundary_edges,
                                                  int max_layers) {
    std::map<int, int> next, prev;
    for (auto [a, b] : boundary_edges) next[a] = b, prev[b] = a;
    auto collapsed = [&](int a, int b) {
        return f.dist(a, b) == 0 && (f.fm.uv.uv(a)[0] != f.fm.uv.uv(b)[0] || f.fm.uv.uv(a)[1] != f.fm.uv.uv(b)[1]);
    };
    const capmesh_face_info info = f.k.face(f.fm.face);
    std::vector<SingularLayers> result;
    for (auto [first, second] : boundary_edges) {
        // A collapsed side starts where a collapsed boundary edge follows a regular one.
        if (!collapsed(first, second) || !prev.count(first) || collapsed(prev[first], first)) continue;
        std::vector<int> chain{first};  // in loop order: the C side's end first
        while (next.count(chain.back()) && collapsed(chain.back(), next[chain.back()]) && chain.size() < boundary_edges.size())
            chain.push_back(next[chain.back()]);
        const int a1 = chain.front(), a0 = chain.back();
        SingularLayers record;
        record.apex = f.p(a0);
        record.uv[0] = 0.5 * (f.fm.uv.uv(a0)[0] + f.fm.uv.uv(a1)[0]);
        record.uv[1] = 0.5 * (f.fm.uv.uv(a0)[1] + f.fm.uv.uv(a1)[1]);
        // The loop's length bounds how far the two sides may be walked.
        size_t loop = 1;
        for (int v = next[a0]; v != a0 && loop <= boundary_edges.size(); v = next.count(v) ? next[v] : a0) ++loop;
        const int reach = static_cast<int>((loop - chain.size()) / 2) - 1;
        // The directions of §4.2 in uv: along the collapsed side (from a1 to a0)
        // and across it, into the face (the interior is on the left).
        StripeRequest request;
        request.face = f.fm.face;
        request.apex = record.apex;
        const double du = f.fm.uv.uv(a0)[0] - f.fm.uv.uv(a1)[0], dv = f.fm.uv.uv(a0)[1] - f.fm.uv.uv(a1)[1];
        const double length = std::sqrt(du * du + dv * dv);
        request.along[0] = du / length;
        request.along[1] = dv / length;
        request.across[0] = -request.along[1];
        request.across[1] = request.along[0];
        request.box[0] = info.u_range[0];
        request.box[1] = info.u_range[1];
        request.box[2] = info.v_range[0];
        request.box[3] = info.v_range[1];
        request.size = [&f](const double uv[2]) { return face_point_size(f.k, f.sizes, f.gradation, f.fm.face, uv); };
        // Stripe 0 is the collapsed side itself, from the B side (a0) to the C side (a1).
        std::vector<LayerPoint> inner;
        for (size_t c = chain.size(); c-- > 0;)
            inner.push_back(boundary_point(f, chain[c], 1.0 - double(c) / double(chain.size() - 1)));
        int b = a0, c = a1;
        double inner_length = 0, inner_size = 0;
        for (int layer = 1; layer <= std::min(max_layers, reach); ++layer) {
            b = next[b];
            c = prev[c];
            request.distance = 0.5 * (f.dist(b, a0) + f.dist(c, a0));
            std::optional<std::vector<LayerPoint>> stripe;
            try {
                stripe = make_stripe(f.k, request, boundary_point(f, b, 0), boundary_point(f, c, 1));
            } catch (const KernelFailure&) {
                break;  // the front meshes the rest
            }
            if (!stripe) break;
            const double outer_length = stripe_length(*stripe);
            const double outer_size = stripe_mean_size(request, *stripe);
            if (layer > 1 && !(outer_length > kLayerGrowthStop * inner_length &&
                               (outer_size > kLayerSizeGrowth * inner_size || stripe_folds_within(inner, inner_size))))
                break;
            bool inserted = true;
            for (size_t p = 1; p + 1 < stripe->size() && inserted; ++p) {
                (*stripe)[p].vertex = f.insert_point((*stripe)[p].uv, (*stripe)[p].xyz, (*stripe)[p - 1].vertex);
                inserted = (*stripe)[p].vertex >= 0;
            }
            if (!inserted || !f.edges.count({inner.front().vertex, stripe->front().vertex}) ||
                !connect_stripes(f, inner, *stripe, layer))
                break;
            record.layers = layer;
            inner = std::move(*stripe);
            inner_length = outer_length;
            inner_size = outer_size;
        }
        result.push_back(record);
    }
    return result;
}

}  // namespace capmesh::mesher::front_detail
