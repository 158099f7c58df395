#include "geom/surface_facing.h"

namespace capmesh::geom {

namespace {

struct Probe {
    bool known = false;
    double cosine = 1, distance = 0;
};

// The surface's normal at the projection of `centre` from `seed` (null: the
// kernel's global search for the closest point), against `n`.
Probe probe(const KernelView& k, int face, const P3& centre, const P3& n, const double* seed) {
    Probe out;
    capmesh_face_projection pr{};
    double normal[3];
    if (!CAPMESH_SUCCEEDED(k.kernel().project_face(k.model(), face, centre.data(), seed, &pr)) ||
        !CAPMESH_SUCCEEDED(k.kernel().face_normal(k.model(), face, pr.uv, normal)))
        return out;
    const double nn = norm(n), nm = norm(P3{normal[0], normal[1], normal[2]});
    if (!(nn > 0 && nm > 0)) return out;
    out.known = true;
    out.cosine = dot(n, P3{normal[0], normal[1], normal[2]}) / (nn * nm);
    out.distance = pr.distance;
    return out;
}

}  // namespace

FacingResult triangle_facing(const KernelView& k, int face, const P3& a, const P3& b, const P3& c,
                             const std::array<const double*, 3>& node_uv) {
    const P3 centre{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    const P3 n = cross(sub(b, a), sub(c, a));
    FacingResult r;
    const bool seeded = node_uv[0] || node_uv[1] || node_uv[2];
    auto agrees = [](const Probe& p) { return p.known && p.cosine > 0; };
    if (seeded) {
        // The own sheet first, from the nodes' uv: cheap local projections.
        bool any_known = false;
        for (const double* uv : node_uv) {
            if (!uv) continue;
            const Probe p = probe(k, face, centre, n, uv);
            if (!p.known) continue;
            if (!any_known || agrees(p)) r.cosine = p.cosine, r.distance = p.distance;
            any_known = true;
            if (agrees(p)) {
                r.facing = Facing::along;
                return r;
            }
        }
        const Probe closest = probe(k, face, centre, n, nullptr);
        if (!closest.known) {
            r.facing = any_known ? Facing::against : Facing::unknown;
            return r;
        }
        r.cosine = closest.cosine;
        if (!any_known) r.distance = closest.distance;
        r.facing = agrees(closest) ? Facing::along : Facing::against;
        return r;
    }
    // No uv known: the closest point first, then the own sheet from each
    // node's foot point.
    const Probe closest = probe(k, face, centre, n, nullptr);
    if (!closest.known) return r;
    r.cosine = closest.cosine;
    r.distance = closest.distance;
    if (agrees(closest)) {
        r.facing = Facing::along;
        return r;
    }
    for (const P3* node : {&a, &b, &c}) {
        capmesh_face_projection foot{};
        if (!CAPMESH_SUCCEEDED(k.kernel().project_face(k.model(), face, node->data(), nullptr, &foot))) continue;
        const Probe own = probe(k, face, centre, n, foot.uv);
        if (agrees(own)) {
            r.facing = Facing::along;
            r.distance = own.distance;
            return r;
        }
    }
    r.facing = Facing::against;
    return r;
}

}  // namespace capmesh::geom
