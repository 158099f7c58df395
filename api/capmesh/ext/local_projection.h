/*
 * capmesh/ext/local_projection.h: kernel extension "capmesh.kernel.local-projection/1".
 *
 * project_face() answers the closest point of the whole face: with a seed it
 * still has to rule out every other part of the surface, which costs a global
 * search whenever the query is not on the surface already. A mesher mostly
 * projects points it has just placed next to a known surface point (a new
 * point beside a front edge, a node moved by smoothing), and wants the foot
 * point on that part of the surface, not on another sheet that happens to be
 * closer. This is that query (as EGADS' EG_invEvaluateGuess is to
 * EG_invEvaluate). A mesher must not rely on it: without it, project_face.
 */
#ifndef CAPMESH_EXT_LOCAL_PROJECTION_H
#define CAPMESH_EXT_LOCAL_PROJECTION_H

#include "capmesh/common.h"
#include "capmesh/kernel.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CAPMESH_EXT_LOCAL_PROJECTION "capmesh.kernel.local-projection/1"

typedef struct capmesh_kernel_local_projection {
    uint32_t struct_size;

    /* --- ABI 1.0 --- */

    /* [model-query] The foot point of `p` on `face` reached from `seed_uv`
     * (required, borrowed): a local closest point (r orthogonal to the
     * tangent plane) inside the face's parametric box, found by descent from
     * the seed. Where the descent ends on a side of the box instead (a seam,
     * a pole, the face's border), the answer is project_face's global one.
     * Writes the caller's `out`. CAPMESH_BAD_INPUT for a non-finite point. */
    capmesh_status (*project_face_near)(const capmesh_model* model, int32_t face, const double p[3],
                                        const double seed_uv[2], capmesh_face_projection* out);
} capmesh_kernel_local_projection;

#define CAPMESH_LOCAL_PROJECTION_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_kernel_local_projection, project_face_near)

#ifdef __cplusplus
}
#endif

#endif /* CAPMESH_EXT_LOCAL_PROJECTION_H */
