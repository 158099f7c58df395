// Surface evaluation where a failure means the face cannot be meshed: the
// kernel's reason is thrown, so the face is reported as failed (and the other
// faces still meshed) instead of meshing on zeroed positions.
#pragma once

#include "geom/kernel_view.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

struct KernelFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// CAPMESH_DEGRADED (e.g. no normal at a singular point) still has a position.
inline capmesh_surface_eval eval_surface(const KernelView& k, int face, const double uv[2], int order) {
    capmesh_surface_eval s{};
    const capmesh_status status = k.kernel().eval_face(k.model(), face, uv, order, &s);
    if (!CAPMESH_SUCCEEDED(status)) {
        const char* why = k.kernel().last_error ? k.kernel().last_error() : nullptr;
        char where[96];
        std::snprintf(where, sizeof where, "(%.9g, %.9g)", uv[0], uv[1]);
        throw KernelFailure("the kernel cannot evaluate face " + std::to_string(face) + " at " + where + ": " +
                            (why && *why ? why : "no reason given"));
    }
    return s;
}

}  // namespace capmesh::mesher
