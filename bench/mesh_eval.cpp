#include "mesh_eval.h"

#include "geom/face_domain.h"
#include "geom/kernel_view.h"
#include "geom/quality.h"
#include "geom/surface_facing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace capmesh::bench {
namespace {

using geom::P3;
using geom::sub;

double angle_deg(const P3& at, const P3& p, const P3& q) {
    const P3 u = sub(p, at), v = sub(q, at);
    return std::atan2(geom::norm(geom::cross(u, v)), geom::dot(u, v)) * 180 / M_PI;
}

bool inside_box(const double box[6], const P3& p, double pad) {
    for (int i = 0; i < 3; ++i)
        if (p[i] < box[i] - pad || p[i] > box[i + 3] + pad) return false;
    return true;
}

// The model face an MSH surface lies on: of the faces nearest to a few of its
// triangles, the one whose trimmed domain holds their foot points, then the
// one they face the way of (two faces of a file may lie on one surface, even
// one on the other with opposite senses). Faces whose box is far are not
// tried; each face's domain is built once, when first asked.
class FaceMatcher {
public:
    FaceMatcher(const KernelView& k, double pad) : k_(k), pad_(pad) {
        const int faces = k.count(CAPMESH_FACE);
        boxes_.resize(static_cast<size_t>(std::max(0, faces)));
        domains_.resize(boxes_.size());
        // A face the kernel gives no box for is never skipped by its box.
        for (int f = 0; f < faces; ++f)
            if (!CAPMESH_SUCCEEDED(k.kernel().bounding_box(k.model(), capmesh_entity{CAPMESH_FACE, f}, boxes_[static_cast<size_t>(f)].data())))
                boxes_[static_cast<size_t>(f)] = {-INFINITY, -INFINITY, -INFINITY, INFINITY, INFINITY, INFINITY};
        const auto info = k.info();
        slack_ = std::max(info.tolerance, 1e-7 * k.diagonal());
    }

    // `tag_face`: the face the file's surface number would name (tag - 1).
    int match(const std::vector<std::array<P3, 3>>& triangles, int tag_face) {
        struct Candidate {
            int face;
            double distance = 0;
            int inside = 0, along = 0;
        };
        std::vector<Candidate> candidates;
        double best = INFINITY;
        for (int f = 0; f < static_cast<int>(boxes_.size()); ++f) {
            Candidate c{f};
            bool near = true;
            for (const auto& t : triangles) {
                const P3 centre = centroid(t);
                capmesh_face_projection pr{};
                if (!inside_box(boxes_[static_cast<size_t>(f)].data(), centre, pad_) ||
                    !CAPMESH_SUCCEEDED(k_.kernel().project_face(k_.model(), f, centre.data(), nullptr, &pr))) {
                    near = false;
                    break;
                }
                // A mesh's nodes lie on their face, its centroids only
                // within the chords' sagitta: on a coarse mesh of a small
                // cylinder they can lie nearer another, coaxial one.
                double farthest = 0;
                for (const P3& node : t) {
                    capmesh_face_projection q{};
                    farthest = CAPMESH_SUCCEEDED(k_.kernel().project_face(k_.model(), f, node.data(), pr.uv, &q))
                                   ? std::max(farthest, q.distance)
                                   : INFINITY;
                }
                c.distance += farthest;
                const geom::FaceDomain& d = domain(f);
                c.inside += d.contains({pr.uv[0], pr.uv[1]});
            }
            if (!near) continue;
            best = std::min(best, c.distance);
            candidates.push_back(c);
        }
        // Of the faces near enough (no farther than the nearest by more than
        // an eighth of the size a sample), the ones the triangles face the
        // way of; of those, the
        // nearest, and the faces as near as it within the tolerance (one
        // surface split into faces, or one face held twice): then the one
        // whose trimmed domain holds the foot points, one no other surface
        // took, the one the file's own surface number names.
        const double near_enough = best + (10 * slack_ + pad_ / 8) * static_cast<double>(triangles.size());
        int most_along = -1;
        for (auto& c : candidates) {
            if (c.distance > near_enough) continue;
            for (const auto& t : triangles)
                c.along += geom::triangle_facing(k_, c.face, t[0], t[1], t[2], {}).facing == geom::Facing::along;
            most_along = std::max(most_along, c.along);
        }
        double nearest = INFINITY;
        for (const auto& c : candidates)
            if (c.distance <= near_enough && c.along == most_along) nearest = std::min(nearest, c.distance);
        const Candidate* pick = nullptr;
        auto rank = [&](const Candidate& x) { return std::tuple{-x.inside, taken_.count(x.face), x.face != tag_face, x.distance}; };
        for (const auto& c : candidates)
            if (c.distance <= near_enough && c.along == most_along &&
                c.distance <= nearest + 10 * slack_ * static_cast<double>(triangles.size()) && (!pick || rank(c) < rank(*pick)))
                pick = &c;
        const int chosen = pick ? pick->face : -1;
        if (chosen >= 0) taken_.insert(chosen);
        return chosen;
    }

private:
    static P3 centroid(const std::array<P3, 3>& t) {
        return {(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3, (t[0][2] + t[1][2] + t[2][2]) / 3};
    }
    const geom::FaceDomain& domain(int f) {
        auto& d = domains_[static_cast<size_t>(f)];
        if (!d) d = std::make_unique<geom::FaceDomain>(k_, f, 16);
        return *d;
    }
    const KernelView& k_;
    double pad_, slack_ = 0;
    std::vector<std::array<double, 6>> boxes_;
    std::vector<std::unique_ptr<geom::FaceDomain>> domains_;
    std::set<int> taken_;
};

}  // namespace

MeshMeasures measure_mesh(const SurfaceMesh& m, double h, const capmesh_kernel* K, const capmesh_model* model,
                          double min_size, int threads) {
    MeshMeasures r;
    r.triangles = m.triangles.size();
    r.nodes = m.nodes.size();
    const double lo = h / std::sqrt(2.0), hi = h * std::sqrt(2.0);
    std::unordered_map<uint64_t, int> uses;
    uses.reserve(m.triangles.size() * 2);
    double gamma_sum = 0;
    for (const auto& t : m.triangles) {
        const P3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
        const double g = geom::gamma_quality(a, b, c);
        gamma_sum += g;
        r.gamma_min = std::min(r.gamma_min, g);
        r.min_angle_deg = std::min({r.min_angle_deg, angle_deg(a, b, c), angle_deg(b, c, a), angle_deg(c, a, b)});
        for (int e = 0; e < 3; ++e) {
            const uint64_t x = t[static_cast<size_t>(e)], y = t[static_cast<size_t>((e + 1) % 3)];
            ++uses[std::min(x, y) << 32 | std::max(x, y)];
        }
    }
    if (r.triangles) r.gamma_mean = gamma_sum / static_cast<double>(r.triangles);
    else r.gamma_min = 0, r.min_angle_deg = 0;
    size_t in_band = 0;
    for (const auto& [key, n] : uses) {
        const double l = geom::norm(sub(m.nodes[key >> 32], m.nodes[key & 0xffffffffu]));
        in_band += l >= lo && l <= hi;
        r.open_edges += n == 1;
        r.nonmanifold_edges += n > 2;
    }
    if (!uses.empty()) r.band_share = static_cast<double>(in_band) / static_cast<double>(uses.size());
    if (!K || !model) return r;

    // Each MSH surface on the model face under it; a surface meshed the
    // other way round as a whole is an orientation choice, not a fold: it is
    // turned over before the judgement, and counted apart.
    const KernelView view(*K, model);
    FaceMatcher matcher(view, h);
    std::map<int, std::vector<size_t>> by_surface;
    for (size_t i = 0; i < m.triangles.size(); ++i) by_surface[m.surface[i]].push_back(i);
    geom::MeshSoup soup;
    soup.points = m.nodes;
    for (const auto& [tag, list] : by_surface) {
        std::vector<std::array<P3, 3>> samples;
        const size_t n_samples = std::min<size_t>(5, list.size());
        for (size_t s = 0; s < n_samples; ++s) {
            const auto& t = m.triangles[list[s * list.size() / n_samples]];
            samples.push_back({m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]]});
        }
        const int face = matcher.match(samples, tag - 1);
        if (face < 0) {
            ++r.unmatched_surfaces;
            continue;
        }
        size_t against = 0, asked = 0;
        for (size_t s = 0; s < std::min<size_t>(25, list.size()); ++s) {
            const auto& t = m.triangles[list[s * list.size() / std::min<size_t>(25, list.size())]];
            const auto facing = geom::triangle_facing(view, face, m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], {});
            asked += facing.facing != geom::Facing::unknown;
            against += facing.facing == geom::Facing::against;
        }
        const bool reversed = 2 * against > asked;
        r.reversed_surfaces += reversed;
        for (size_t i : list) {
            auto t = m.triangles[i];
            if (reversed) std::swap(t[1], t[2]);
            soup.triangles.push_back(t);
            soup.face.push_back(face);
        }
    }
    geom::JudgeOptions options;
    options.size = h;
    options.min_size = min_size > 0 ? min_size : h / 100;
    options.threads = threads;
    const geom::Judgement j = geom::judge_mesh(soup, view, options);
    r.inverted = j.inverted_count;
    r.defects = j.defects;
    return r;
}

}  // namespace capmesh::bench
