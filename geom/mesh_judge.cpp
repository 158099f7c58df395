#include "geom/mesh_judge.h"

#include "geom/corner_angles.h"
#include "geom/face_area.h"
#include "geom/model_edges.h"
#include "geom/self_intersections.h"
#include "geom/surface_facing.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <limits>
#include <optional>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

namespace capmesh::geom {

namespace {

constexpr double kPi = 3.14159265358979323846;

P3 midpoint(const P3& a, const P3& b) { return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])}; }
P3 centroid(const P3& a, const P3& b, const P3& c) {
    return {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
}
std::string figure(const char* format, double value) {
    char text[96];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

// Runs body(i) for i in [0, n) on up to `threads` threads (the calling one
// too), handing out chunks as threads free up: the cost per item varies.
template <class Body>
void parallel_for(size_t n, int threads, Body&& body) {
    constexpr size_t kChunk = 64;
    std::atomic<size_t> next{0};
    auto run = [&] {
        for (size_t begin = next.fetch_add(kChunk); begin < n; begin = next.fetch_add(kChunk))
            for (size_t i = begin; i < std::min(n, begin + kChunk); ++i) body(i);
    };
    const size_t workers = std::min<size_t>(static_cast<size_t>(std::max(threads, 1)), n / kChunk + 1);
    std::vector<std::thread> pool;
    for (size_t w = 1; w < workers; ++w) pool.emplace_back(run);
    run();
    for (auto& t : pool) t.join();
}

// A mesh edge lies on a model edge when both its ends lie on that edge
// within its tolerance and its middle is no farther from the curve than the
// piece of curve between those ends strays from their chord.
struct OnEdge {
    int edge = -1;
    double t0 = 0, t1 = 0;    // where its ends lie on the edge
    double mid_distance = 0;  // of its middle from the curve
    double excess = 0;        // <= 0: on it; else by how much it misses it (for the worst place)
};

// Every model edge passing near a mesh edge, and whether the mesh edge lies
// on it (`excess` <= 0) or by how much it misses.
std::vector<OnEdge> edges_under(const ModelEdges& edges, double slack, const P3& a, const P3& b) {
    std::vector<OnEdge> out;
    const double length = norm(sub(b, a));
    for (const auto& n : edges.near(midpoint(a, b), 0.5 * length + slack)) {
        const double tol = edges.tolerance(n.edge) + slack;
        const ModelEdges::Near fa = edges.foot(n.edge, a, n.t), fb = edges.foot(n.edge, b, n.t);
        double excess = std::max(fa.distance, fb.distance) - tol;
        if (excess <= 0) excess = n.distance - (tol + 1.5 * edges.piece_sagitta(n.edge, fa.t, fb.t));
        out.push_back({n.edge, fa.t, fb.t, n.distance, excess});
    }
    return out;
}

// The first of them `accept` takes that the mesh edge lies on (edge -1 when
// none, with the least excess among those it takes, or half the mesh edge's
// length when it takes none).
template <class Accept>
OnEdge first_on(const std::vector<OnEdge>& under, double length, Accept&& accept) {
    OnEdge out;
    out.excess = 0.5 * length;
    bool any = false;
    for (const OnEdge& x : under) {
        if (!accept(x.edge)) continue;
        if (x.excess <= 0) return x;
        out.excess = any ? std::min(out.excess, x.excess) : x.excess;
        any = true;
    }
    return out;
}

}  // namespace

Judgement judge_mesh(const MeshSoup& m, const KernelView& k, const JudgeOptions& o) {
    Judgement j;
    j.min_size = o.min_size;
    const size_t n = m.triangles.size();
    const int face_count = k.count(CAPMESH_FACE);
    const auto info = k.info();
    const double diag = norm(sub(P3{info.bbox[3], info.bbox[4], info.bbox[5]}, P3{info.bbox[0], info.bbox[1], info.bbox[2]}));
    const double h = o.size > 0 ? o.size : diag / 50;
    // What two computations of one point may differ by: the model's
    // tolerance, or rounding at the model's scale.
    const double slack = std::max({std::isfinite(info.tolerance) ? info.tolerance : 0.0, 1e-7 * diag, 1e-300});
    const int threads = k.kernel().thread_safety == CAPMESH_THREAD_CONCURRENT_QUERIES ? o.threads : 1;
    auto P = [&](uint32_t i) -> const P3& { return m.points[i]; };

    // 1. Each triangle against its face's normal.
    j.inverted.assign(n, 0);
    std::vector<float> cosine(n, 1), sagitta(n, 0);
    const bool with_uv = m.uv_face.size() == m.points.size() && m.uv.size() == m.points.size();
    parallel_for(n, threads, [&](size_t t) {
        const auto& c = m.triangles[t];
        std::array<const double*, 3> uv{};
        if (with_uv)
            for (int q = 0; q < 3; ++q)
                if (m.uv_face[c[static_cast<size_t>(q)]] == m.face[t]) uv[static_cast<size_t>(q)] = m.uv[c[static_cast<size_t>(q)]].data();
        const FacingResult r = triangle_facing(k, m.face[t], P(c[0]), P(c[1]), P(c[2]), uv);
        j.inverted[t] = r.facing == Facing::against;
        cosine[t] = static_cast<float>(r.cosine);
        sagitta[t] = static_cast<float>(r.distance);
    });
    Defect inverted{"inverted", "inverted triangles", "inverted triangle", 0, {}, {}};
    double worst_cosine = 2;
    for (size_t t = 0; t < n; ++t)
        if (j.inverted[t]) {
            ++j.inverted_count;
            if (cosine[t] < worst_cosine) {
                worst_cosine = cosine[t];
                const auto& c = m.triangles[t];
                inverted.worst = {m.face[t], centroid(P(c[0]), P(c[1]), P(c[2]))};
            }
        }
    inverted.count = j.inverted_count;
    if (inverted.count)
        inverted.what = figure("%.1f deg against the surface normal", std::acos(std::clamp(worst_cosine, -1.0, 1.0)) * 180 / kPi);

    // 2. Edges: how many triangles use each, which way, and of which faces.
    // 12-byte records, sorted (a map of edges cost about 100 bytes a triangle).
#pragma pack(push, 4)
    struct HalfEdge {
        uint64_t key;   // smaller point << 32 | larger
        uint32_t triangle_and_direction;  // triangle * 2 + 1 when it runs smaller -> larger
    };
#pragma pack(pop)
    static_assert(sizeof(HalfEdge) == 12);
    std::vector<HalfEdge> half_edges;
    half_edges.reserve(3 * n);
    for (size_t t = 0; t < n; ++t)
        for (int e = 0; e < 3; ++e) {
            const uint64_t x = m.triangles[t][static_cast<size_t>(e)], y = m.triangles[t][static_cast<size_t>((e + 1) % 3)];
            half_edges.push_back({std::min(x, y) << 32 | std::max(x, y), static_cast<uint32_t>(t * 2 + (x < y ? 1 : 0))});
        }
    std::sort(half_edges.begin(), half_edges.end(),
              [](const HalfEdge& a, const HalfEdge& b) { return a.key < b.key || (a.key == b.key && a.triangle_and_direction < b.triangle_and_direction); });
    struct Boundary {
        uint32_t a, b;
        int face;
    };
    std::vector<Boundary> open, nonmanifold, face_boundary;
    Defect conflicts{"orientation_conflict", "edges two triangles run the same way", "edge two triangles run the same way", 0, {}, {}};
    for (size_t i = 0; i < half_edges.size();) {
        size_t e = i;
        int forward = 0, backward = 0;
        for (; e < half_edges.size() && half_edges[e].key == half_edges[i].key; ++e)
            ((half_edges[e].triangle_and_direction & 1) ? forward : backward)++;
        const auto a = static_cast<uint32_t>(half_edges[i].key >> 32), b = static_cast<uint32_t>(half_edges[i].key & 0xffffffffu);
        const int uses = forward + backward;
        const int first_face = m.face[half_edges[i].triangle_and_direction >> 1];
        ++j.edges;
        if (uses == 1) open.push_back({a, b, first_face});
        if (uses > 2) nonmanifold.push_back({a, b, first_face});
        if (uses == 2 && (forward == 2 || backward == 2)) {
            if (!conflicts.count) conflicts.worst = {first_face, midpoint(P(a), P(b))};
            ++conflicts.count;
        }
        // The boundary of each face's own mesh: used once by that face.
        for (size_t x = i; x < e; ++x) {
            const int f = m.face[half_edges[x].triangle_and_direction >> 1];
            size_t same = 0;
            for (size_t y = i; y < e; ++y) same += m.face[half_edges[y].triangle_and_direction >> 1] == f;
            if (same == 1) face_boundary.push_back({a, b, f});
        }
        i = e;
    }
    std::vector<HalfEdge>().swap(half_edges);
    j.open_edges = open.size();
    j.nonmanifold_edges = nonmanifold.size();
    j.orientation_conflicts = conflicts.count;

    // Missing faces: reported, or without a triangle.
    std::vector<size_t> per_face(static_cast<size_t>(std::max(face_count, 0)), 0);
    for (size_t t = 0; t < n; ++t)
        if (m.face[t] >= 0 && m.face[t] < face_count) ++per_face[static_cast<size_t>(m.face[t])];
    std::set<int> missing(o.reported_missing.begin(), o.reported_missing.end());
    for (int f = 0; f < face_count; ++f)
        if (per_face[static_cast<size_t>(f)] == 0) missing.insert(f);
    j.missing_faces.assign(missing.begin(), missing.end());

    // 3. Open and non-manifold edges, by where they lie on the model.
    const ModelEdges edges(k, h / 4);
    std::vector<int> coedge_uses(static_cast<size_t>(edges.edge_count()), 0);
    for (int e = 0; e < edges.edge_count(); ++e) coedge_uses[static_cast<size_t>(e)] = static_cast<int>(k.adjacent(CAPMESH_EDGE, e, CAPMESH_COEDGE).size());
    // Where each mesh edge bounding a face's mesh lies on the model: once per
    // mesh edge, though two faces (or more) have it on their boundary.
    std::vector<uint64_t> keys;
    for (const auto* list : {&face_boundary, &nonmanifold})
        for (const auto& s : *list) keys.push_back(static_cast<uint64_t>(s.a) << 32 | s.b);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<std::vector<OnEdge>> under(keys.size());
    parallel_for(keys.size(), threads, [&](size_t i) {
        under[i] = edges_under(edges, slack, P(static_cast<uint32_t>(keys[i] >> 32)), P(static_cast<uint32_t>(keys[i] & 0xffffffffu)));
    });
    auto under_of = [&](const Boundary& s) -> const std::vector<OnEdge>& {
        return under[static_cast<size_t>(std::lower_bound(keys.begin(), keys.end(), static_cast<uint64_t>(s.a) << 32 | s.b) - keys.begin())];
    };
    Defect cracks{"crack", "cracks (open edges on no free model edge)", "crack (an open edge on no free model edge)", 0, {}, {}};
    double longest_crack = 0;
    for (const auto& s : open) {
        const double length = norm(sub(P(s.b), P(s.a)));
        const auto& on = under_of(s);
        if (first_on(on, length, [&](int e) { return coedge_uses[static_cast<size_t>(e)] == 1; }).edge >= 0) {
            ++j.free_edges;
            continue;
        }
        const OnEdge beside = first_on(on, length, [&](int e) {
            const auto& fs = edges.faces(e);
            return std::any_of(fs.begin(), fs.end(), [&](int f) { return missing.count(f) > 0; });
        });
        if (beside.edge >= 0) {
            ++j.open_at_missing_faces;
            continue;
        }
        ++j.cracks;
        if (length > longest_crack) longest_crack = length, cracks.worst = {s.face, midpoint(P(s.a), P(s.b))};
    }
    cracks.count = j.cracks;
    if (cracks.count) cracks.what = figure("open edge %.4g long", longest_crack);
    Defect nonmanifold_defect{"nonmanifold_edge", "non-manifold edges the model does not have", "non-manifold edge the model does not have", 0, {}, {}};
    for (const auto& s : nonmanifold) {
        const auto& on = under_of(s);
        if (first_on(on, 0, [&](int e) { return coedge_uses[static_cast<size_t>(e)] > 2; }).edge >= 0) {
            ++j.nonmanifold_in_model;
            continue;
        }
        if (!nonmanifold_defect.count) nonmanifold_defect.worst = {s.face, midpoint(P(s.a), P(s.b))};
        ++nonmanifold_defect.count;
    }

    // 4. Each face's mesh bounded by the face's own edges, both ways, and
    // covering the face's area: every boundary edge of the face's mesh on
    // one of its model edges, and every such model edge (but seams, where
    // the mesh runs across) spanned by them.
    Defect boundary{"boundary", "boundary edges and edge samples where a face's mesh leaves its model edges", "boundary edge or edge sample where a face's mesh leaves its model edges", 0, {}, {}};
    double worst_excess = 0;
    std::optional<Place> uncovered_place;
    std::vector<double> boundary_allowance(static_cast<size_t>(std::max(face_count, 0)), 0);
    std::map<std::pair<int, int>, std::vector<std::pair<double, double>>> spans;  // (face, edge) -> pieces covered
    std::map<std::pair<int, int>, std::vector<uint32_t>> span_ends;              // (face, edge) -> their end points
    for (const auto& s : face_boundary) {
        if (s.face < 0 || s.face >= face_count) continue;
        auto of_face = [&](int e) {
            const auto& fs = edges.faces(e);
            return std::find(fs.begin(), fs.end(), s.face) != fs.end() && !edges.seam_of(e, s.face);
        };
        const auto& on = under_of(s);
        const OnEdge first = first_on(on, norm(sub(P(s.b), P(s.a))), of_face);
        if (first.edge < 0) {
            ++j.faces[s.face].off_boundary;
            ++j.off_boundary;
            if (first.excess > worst_excess) worst_excess = first.excess, boundary.worst = {s.face, midpoint(P(s.a), P(s.b))};
            continue;
        }
        // The area between a chord and its curve, about two thirds of the
        // chord times the sagitta, and the band the edge's tolerance leaves
        // between its curve and the face's trimming curve: both allowed.
        boundary_allowance[static_cast<size_t>(s.face)] +=
            norm(sub(P(s.b), P(s.a))) * (first.mid_distance + edges.tolerance(first.edge));
        // Where edges of the model coincide, the mesh edge spans each.
        for (const OnEdge& x : on) {
            if (x.excess > 0 || !of_face(x.edge)) continue;
            for (const auto& piece : edges.piece(x.edge, x.t0, x.t1)) spans[{s.face, x.edge}].push_back(piece);
            span_ends[{s.face, x.edge}].push_back(s.a);
            span_ends[{s.face, x.edge}].push_back(s.b);
        }
    }
    for (int e = 0; e < edges.edge_count(); ++e)
        for (int f : edges.faces(e)) {
            if (missing.count(f) || edges.seam_of(e, f) || edges.degenerate(e)) continue;
            auto& pieces = spans[{f, e}];
            std::sort(pieces.begin(), pieces.end());
            FaceCoverage& c = j.faces[f];
            // A sample is covered when a piece spans it; pieces meet where
            // the mesh has a node, so a sample there is covered by either.
            for (const auto& sample : edges.samples(e)) {
                const double t = sample.t, eps = 1e-9 * (edges.info(e).t_range[1] - edges.info(e).t_range[0]);
                const auto it = std::upper_bound(pieces.begin(), pieces.end(), std::pair{t + eps, HUGE_VAL});
                bool covered = false;
                for (auto p = pieces.begin(); p != it && !covered; ++p) covered = p->first <= t + eps && t - eps <= p->second;
                // Or at one of their ends, in space (the ends' parameters
                // come from projections).
                for (uint32_t x : span_ends[{f, e}])
                    covered = covered || norm(sub(P(x), sample.p)) <= edges.tolerance(e) + slack;
                if (covered) continue;
                ++c.uncovered;
                if (!uncovered_place) uncovered_place = Place{f, sample.p};
            }
        }
    // Areas, face by face.
    std::vector<int> face_list;
    for (int f = 0; f < face_count; ++f)
        if (!missing.count(f)) face_list.push_back(f);
    std::vector<std::optional<FaceArea>> model_area(face_list.size());
    parallel_for(face_list.size(), threads, [&](size_t i) { model_area[i] = face_area(k, face_list[i], h); });
    std::vector<double> mesh_area(static_cast<size_t>(std::max(face_count, 0)), 0), bending(mesh_area.size(), 0);
    for (size_t t = 0; t < n; ++t) {
        const int f = m.face[t];
        if (f < 0 || f >= face_count) continue;
        const auto& c = m.triangles[t];
        const P3 &a = P(c[0]), &b = P(c[1]), &q = P(c[2]);
        const double area = 0.5 * norm(cross(sub(b, a), sub(q, a)));
        mesh_area[static_cast<size_t>(f)] += area;
        // The surface over a flat triangle is larger by about (sagitta /
        // circumradius)^2 of its area; four times that is allowed.
        const double la = norm(sub(b, q)), lb = norm(sub(q, a)), lc = norm(sub(a, b));
        const double circumradius = area > 0 ? la * lb * lc / (4 * area) : 0;
        if (circumradius > 0) bending[static_cast<size_t>(f)] += 4 * area * std::pow(sagitta[t] / circumradius, 2);
    }
    Defect area_defect{"area", "faces whose mesh area is not the face's", "face whose mesh area is not the face's", 0, {}, {}};
    double worst_ratio = 0;
    for (size_t i = 0; i < face_list.size(); ++i) {
        const int f = face_list[i];
        FaceCoverage& c = j.faces[f];
        j.uncovered += c.uncovered;
        c.mesh_area = mesh_area[static_cast<size_t>(f)];
        // A face whose area the quadrature cannot pin down to a few per cent
        // is not judged by it.
        if (!model_area[i] || model_area[i]->error > 0.05 * model_area[i]->area) {
            ++j.area_unchecked;
            continue;
        }
        c.model_area = model_area[i]->area;
        c.allowance = 1e-3 * *c.model_area + model_area[i]->error + bending[static_cast<size_t>(f)] +
                      boundary_allowance[static_cast<size_t>(f)];
        const double miss = std::fabs(c.mesh_area - *c.model_area);
        if (miss <= c.allowance) continue;
        ++j.area_mismatches;
        const double ratio = *c.model_area > 0 ? miss / *c.model_area : 1;
        if (ratio > worst_ratio) {
            worst_ratio = ratio;
            double box[6];
            P3 centre{};
            if (CAPMESH_SUCCEEDED(k.kernel().bounding_box(k.model(), {CAPMESH_FACE, f}, box)))
                centre = {0.5 * (box[0] + box[3]), 0.5 * (box[1] + box[4]), 0.5 * (box[2] + box[5])};
            area_defect.worst = {f, centre};
            area_defect.what = figure("mesh area off the face's by %.2f %%", 100 * ratio) +
                               figure(" (face %.6g, ", *c.model_area) + figure("mesh %.6g)", c.mesh_area);
        }
    }
    area_defect.count = j.area_mismatches;
    boundary.count = j.off_boundary + j.uncovered;
    if (!j.off_boundary && uncovered_place) boundary.worst = *uncovered_place;
    if (boundary.count) boundary.what = j.off_boundary ? figure("a boundary edge %.3g off the face's edges", worst_excess) : "a model edge no mesh edge follows";

    // 5. Small angles, and whether the model forces them: a model corner as
    // sharp (within kForcedCornerSlackDeg), or a face narrower there than half the
    // minimum size.
    const auto corners = face_corners(k);
    std::map<std::array<int, 3>, int> faces_at;  // (vertex, edges) -> faces
    auto corner_key = [](const FaceCorner& c) {
        return std::array<int, 3>{c.vertex, std::min(c.edge_in, c.edge_out), std::max(c.edge_in, c.edge_out)};
    };
    for (const auto& c : corners) ++faces_at[corner_key(c)];
    // Where two faces meet at a vertex between the same two edges (the skins
    // of a wing at its tip), one of them must split its corner, or both would
    // join the same two nodes: half the corner is then the best either can do.
    std::map<std::pair<int, int>, double> corner;
    for (const auto& c : corners) {
        auto& a = corner.try_emplace({c.face, c.vertex}, 360).first->second;
        a = std::min(a, faces_at[corner_key(c)] > 1 ? c.angle_deg / 2 : c.angle_deg);
        j.sharpest_corner_deg = std::min(j.sharpest_corner_deg, c.angle_deg);
    }
    SegmentGrid vertex_grid(h);
    const int vertex_count = k.count(CAPMESH_VERTEX);
    std::vector<std::optional<P3>> vertex_at(static_cast<size_t>(vertex_count));
    for (int v = 0; v < vertex_count; ++v) {
        double p[3];
        if (CAPMESH_SUCCEEDED(k.kernel().eval_vertex(k.model(), v, p))) {
            vertex_grid.add({p[0], p[1], p[2]}, {p[0], p[1], p[2]}, static_cast<uint32_t>(v));
            vertex_at[static_cast<size_t>(v)] = P3{p[0], p[1], p[2]};
        }
    }
    auto corner_at = [&](const P3& p, int face) {
        double sharpest = 360;
        vertex_grid.within(p, slack, [&](uint32_t i, double, double) {
            const auto it = corner.find({face, static_cast<int>(vertex_grid.segments()[i].id)});
            if (it != corner.end()) sharpest = std::min(sharpest, it->second);
        });
        return sharpest;
    };
    auto narrow_at = [&](const P3& p, int face) {
        const double limit = 0.5 * o.min_size;
        if (!(limit > 0)) return false;
        auto on_face = [&](int e) {
            const auto& fs = edges.faces(e);
            return std::find(fs.begin(), fs.end(), face) != fs.end();
        };
        const auto first = edges.nearest(p, limit, on_face);
        if (first.edge < 0) return false;
        // Near a corner both of its edges are close: a second edge sharing
        // a vertex with the first counts only a minimum size or more away
        // from that vertex, where the face between them is really that
        // narrow (a needle face, a thin wedge), not merely near its corner.
        const auto& shared = edges.vertices(first.edge);
        const auto second = edges.nearest(p, limit - first.distance, [&](int e) {
            if (!on_face(e) || e == first.edge) return false;
            for (int v : edges.vertices(e))
                if (std::find(shared.begin(), shared.end(), v) != shared.end()) {
                    const auto& at = vertex_at[static_cast<size_t>(v)];
                    if (!at || norm(sub(p, *at)) < o.min_size) return false;
                }
            return true;
        });
        return second.edge >= 0;
    };
    Defect small{"small_angle", "triangles under 10 deg that the model does not force", "triangle under 10 deg that the model does not force", 0, {}, {}};
    double smallest = 180;
    for (size_t t = 0; t < n; ++t) {
        const auto& c = m.triangles[t];
        const P3 p[3] = {P(c[0]), P(c[1]), P(c[2])};
        double angle[3];
        for (int q = 0; q < 3; ++q) angle[q] = angle_at(p[q], p[(q + 1) % 3], p[(q + 2) % 3]);
        if (std::min({angle[0], angle[1], angle[2]}) >= kSmallAngleDeg) continue;
        ++j.small_angle;
        bool by_corners = true;
        double unforced = 180;
        for (int q = 0; q < 3; ++q)
            if (angle[q] < kSmallAngleDeg && !(corner_at(p[q], m.face[t]) <= angle[q] + kForcedCornerSlackDeg)) {
                by_corners = false;
                unforced = std::min(unforced, angle[q]);
            }
        if (by_corners) {
            ++j.small_forced_by_corners;
            continue;
        }
        // Narrow where the triangle is thin: at its middle, or across its
        // shortest edge (a triangle whose shortest edge spans a strip
        // narrower than half the minimum size, its third node outside).
        const int q = static_cast<int>(std::min_element(angle, angle + 3) - angle);
        const P3 across = midpoint(p[(q + 1) % 3], p[(q + 2) % 3]);
        if (narrow_at(centroid(p[0], p[1], p[2]), m.face[t]) || narrow_at(across, m.face[t])) {
            ++j.small_forced_by_width;
            continue;
        }
        ++small.count;
        if (unforced < smallest) smallest = unforced, small.worst = {m.face[t], centroid(p[0], p[1], p[2])};
    }
    if (small.count) small.what = figure("angle %.2f deg", smallest);

    // 6. Triangles crossing each other.
    // Two faces whose surfaces themselves cross or touch there (solids of an
    // assembly that meet, faces the file holds twice) make triangles cross
    // that no mesh could keep apart: alternate projections onto the two
    // faces from the crossing find a common point within their tolerances,
    // and one that is not on an edge they share (where the skins of a thin
    // trailing edge meet, chords that cross are the mesh's fault).
    std::vector<int> shell_of(static_cast<size_t>(std::max(face_count, 0)), -1);
    for (int f = 0; f < face_count; ++f) {
        const auto shells = k.adjacent(CAPMESH_FACE, f, CAPMESH_SHELL);
        if (!shells.empty()) shell_of[static_cast<size_t>(f)] = shells.front();
    }
    auto models_own = [&](size_t a, size_t b, const P3& x) {
        const int fa = m.face[a], fb = m.face[b];
        if (fa == fb || fa < 0 || fb < 0 || fa >= face_count || fb >= face_count) return false;
        const double ta = k.tolerance({CAPMESH_FACE, fa}), tb = k.tolerance({CAPMESH_FACE, fb});
        const double touch = (std::isfinite(ta) ? ta : 0) + (std::isfinite(tb) ? tb : 0) + 2 * slack;
        auto on_shared_edge = [&](const P3& p) {
            for (const auto& near : edges.near(p, touch)) {
                const auto& fs = edges.faces(near.edge);
                if (std::find(fs.begin(), fs.end(), fa) != fs.end() && std::find(fs.begin(), fs.end(), fb) != fs.end()) return true;
            }
            return false;
        };
        auto distance_to = [&](int face, const P3& p) {
            capmesh_face_projection pr{};
            return CAPMESH_SUCCEEDED(k.kernel().project_face(k.model(), face, p.data(), nullptr, &pr)) ? pr.distance : HUGE_VAL;
        };
        if (on_shared_edge(x)) return false;
        // Solids of an assembly that touch or cut each other (a ball in its
        // race, a bolt in its hole): each is meshed for itself.
        const int sa = shell_of[static_cast<size_t>(fa)], sb = shell_of[static_cast<size_t>(fb)];
        if (sa >= 0 && sb >= 0 && sa != sb) return true;
        // A node of one triangle on the other's face (a sphere resting on
        // a plane, a node at the point of contact).
        for (const auto& [t, u, other] : {std::tuple{a, b, fb}, std::tuple{b, a, fa}})
            for (uint32_t v : m.triangles[t]) {
                const auto& others = m.triangles[u];
                if (std::find(others.begin(), others.end(), v) != others.end()) continue;  // a corner of both
                if (distance_to(other, P(v)) <= touch && !on_shared_edge(P(v))) return true;
            }
        P3 p = x;
        bool touching = false;
        for (int step = 0; step < 20 && !touching; ++step) {
            capmesh_face_projection on_a{}, on_b{};
            if (!CAPMESH_SUCCEEDED(k.kernel().project_face(k.model(), fa, p.data(), nullptr, &on_a)) ||
                !CAPMESH_SUCCEEDED(k.kernel().project_face(k.model(), fb, on_a.p, nullptr, &on_b)))
                return false;
            touching = on_b.distance <= touch;
            p = {on_b.p[0], on_b.p[1], on_b.p[2]};
        }
        return touching && !on_shared_edge(p);
    };
    const SelfIntersections crossings = find_self_intersections(m.points, m.triangles, models_own, o.threads);
    j.self_intersections = crossings.pairs;
    j.self_intersections_in_model = crossings.in_model;
    Defect crossing{"self_intersection", "pairs of triangles crossing each other", "pair of triangles crossing each other", crossings.pairs, {}, {}};
    if (crossings.pairs) crossing.worst = {m.face[crossings.first[0]], crossings.place};

    Defect missing_defect{"missing_face", "faces missing from the mesh", "face missing from the mesh", j.missing_faces.size(), {}, {}};
    if (!j.missing_faces.empty()) {
        const int f = j.missing_faces.front();
        double box[6];
        if (CAPMESH_SUCCEEDED(k.kernel().bounding_box(k.model(), {CAPMESH_FACE, f}, box)))
            missing_defect.worst = {f, {0.5 * (box[0] + box[3]), 0.5 * (box[1] + box[4]), 0.5 * (box[2] + box[5])}};
        else
            missing_defect.worst = {f, {}};
    }
    for (Defect* d : {&inverted, &cracks, &nonmanifold_defect, &conflicts, &crossing, &missing_defect, &small, &boundary, &area_defect})
        if (d->count) j.defects.push_back(*d);
    return j;
}

}  // namespace capmesh::geom
