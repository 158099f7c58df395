/*
 * capmesh/ext/singularities.h: kernel extension "capmesh.kernel.singularities/1".
 *
 * A kernel that knows where its parametrization degenerates (collapsed NURBS
 * control rows, poles, apexes) reports it here, fetched with
 * capmesh_kernel.get_extension(CAPMESH_EXT_SINGULARITIES). A mesher must not
 * rely on it: kernels without it are detected numerically.
 */
#ifndef CAPMESH_EXT_SINGULARITIES_H
#define CAPMESH_EXT_SINGULARITIES_H

#include "capmesh/common.h"
#include "capmesh/kernel.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CAPMESH_EXT_SINGULARITIES "capmesh.kernel.singularities/1"

typedef int32_t capmesh_singularity_kind;
enum {
    /* A degenerate edge of the face's boundary (zero 3D length, or flagged). */
    CAPMESH_SING_DEGENERATE_EDGE = 0,
    /* A whole side of the parameter rectangle maps to one 3D point. */
    CAPMESH_SING_COLLAPSED_SIDE = 1,
    /* An interior parametric point where du x dv vanishes (collapsed control points). */
    CAPMESH_SING_COLLAPSED_POINT = 2
};

/* Sides of a face's parameter rectangle. */
enum { CAPMESH_SIDE_NONE = -1, CAPMESH_SIDE_UMIN = 0, CAPMESH_SIDE_UMAX = 1, CAPMESH_SIDE_VMIN = 2, CAPMESH_SIDE_VMAX = 3 };

typedef struct capmesh_singularity {
    capmesh_singularity_kind kind;
    int32_t face;    /* the face it belongs to                                         */
    int32_t edge;    /* the degenerate edge, or -1                                     */
    int32_t side;    /* CAPMESH_SIDE_* for a collapsed side, else CAPMESH_SIDE_NONE     */
    double uv[2];    /* parametric location: the point, or the middle of the side      */
    double uv_end[2];/* the other end of the singular parametric segment (== uv for a point) */
    double p[3];     /* the 3D point it maps to                                         */
} capmesh_singularity;

typedef struct capmesh_kernel_singularities {
    uint32_t struct_size;

    /* --- ABI 1.0 --- */

    /* [model-query] The singularities of `face`: writes up to `capacity`
     * records into the caller's `out` and the total number to *total. */
    capmesh_status (*face_singularities)(const capmesh_model* model, int32_t face,
                                         capmesh_singularity* out, size_t capacity, size_t* total);
} capmesh_kernel_singularities;

#define CAPMESH_SINGULARITIES_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_kernel_singularities, face_singularities)

#ifdef __cplusplus
}
#endif

#endif /* CAPMESH_EXT_SINGULARITIES_H */
