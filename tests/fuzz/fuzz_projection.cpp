// Fuzz target: closest-point projection onto the NURBS primitives, at random
// points near and far. The answer must be finite, inside the face's box, on
// the surface, and no farther than any point of a sampling grid (a local
// minimum would show up here).
#include "fuzz_input.h"
#include "model.h"
#include "primitives.h"
#include "projection.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

using namespace capmesh::nurbs;

namespace {

const Model& primitive(size_t index) {
    static std::map<size_t, Model> built;
    auto it = built.find(index);
    if (it == built.end()) it = built.emplace(index, make_primitive(primitive_catalog()[index].kind, nlohmann::json::object())).first;
    return it->second;
}

double distance(const Vec3& a, const Vec3& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

[[noreturn]] void fail(const std::string& kind, int face, const Vec3& q, const std::string& what) {
    std::fprintf(stderr, "%s face %d, q = (%.17g, %.17g, %.17g): %s\n", kind.c_str(), face, q[0], q[1], q[2], what.c_str());
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    capmesh::fuzz::FuzzInput in(data, size);
    const size_t index = static_cast<size_t>(in.byte()) % primitive_catalog().size();
    const Model& m = primitive(index);
    const std::string& kind = primitive_catalog()[index].kind;
    const int face = in.in_range(0, static_cast<int>(m.faces.size()) - 1);
    const Face& f = m.faces[static_cast<size_t>(face)];
    double box[6];
    f.surface.control_box(box);
    const double diag = std::sqrt((box[3] - box[0]) * (box[3] - box[0]) + (box[4] - box[1]) * (box[4] - box[1]) +
                                  (box[5] - box[2]) * (box[5] - box[2]));
    // Near the surface mostly, sometimes far from it.
    const double reach = in.flag() ? 0.5 : 3.0;
    Vec3 q;
    for (int c = 0; c < 3; ++c) {
        const double mid = 0.5 * (box[c] + box[c + 3]);
        q[c] = mid + in.real(-reach, reach) * diag;
    }
    ParamBox pb = f.box;
    pb.closed_u = f.closed_u;
    pb.closed_v = f.closed_v;
    double seed[2];
    const bool seeded = in.flag();
    if (seeded) seed[0] = in.real(pb.u0, pb.u1), seed[1] = in.real(pb.v0, pb.v1);
    const SurfaceProjection r = project_to_surface(f.surface, q, seeded ? seed : nullptr, pb);
    if (!std::isfinite(r.u) || !std::isfinite(r.v) || !std::isfinite(r.distance)) fail(kind, face, q, "not finite");
    const double du = 1e-9 * (pb.u1 - pb.u0 + 1), dv = 1e-9 * (pb.v1 - pb.v0 + 1);
    if (r.u < pb.u0 - du || r.u > pb.u1 + du || r.v < pb.v0 - dv || r.v > pb.v1 + dv) fail(kind, face, q, "outside the box");
    const double tol = 1e-7 * diag;
    if (distance(f.surface.point(r.u, r.v), r.p) > tol) fail(kind, face, q, "the point is not S(u, v)");
    if (std::abs(distance(r.p, q) - r.distance) > tol) fail(kind, face, q, "the distance is not |p - q|");
    constexpr int kGrid = 24;
    for (int i = 0; i <= kGrid; ++i)
        for (int j = 0; j <= kGrid; ++j) {
            const double u = pb.u0 + (pb.u1 - pb.u0) * i / kGrid, v = pb.v0 + (pb.v1 - pb.v0) * j / kGrid;
            const double d = distance(f.surface.point(u, v), q);
            if (d < r.distance - 1e-6 * diag) {
                char what[160];
                std::snprintf(what, sizeof what, "grid point (%g, %g) is at %.9g, the projection at %.9g", u, v, d, r.distance);
                fail(kind, face, q, what);
            }
        }
    return 0;
}
