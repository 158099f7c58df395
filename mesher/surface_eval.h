// Surface evaluation where a failure means the face cannot be meshed: the
// kernel's reason is thrown, so the face is reported as failed (and the other
// faces still meshed) instead of meshing on zeroed positions.
#pragma once

#include "geom/kernel_view.h"

namespace capmesh::mesher {

using namespace geom;  // the shared geometry vocabulary (P3, quality, kernel view)

// CAPMESH_DEGRADED (e.g. no normal at a singular point) still has a position;
// a failure throws capmesh::KernelFailure (geom/kernel_view.h).
inline capmesh_surface_eval eval_surface(const KernelView& k, int face, const double uv[2], int order) {
    return k.face_point(face, uv, order);
}

}  // namespace capmesh::mesher
