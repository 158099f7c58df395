/*
 * capmesh/kernel.h: the geometry-kernel interface, "capmesh.kernel/1".
 *
 * A kernel loads a B-rep model and answers topological and geometric queries
 * about it. The meaning, units and edge cases of every slot are specified in
 * api/README.md (the kernel contract); this header gives types, thread rules
 * and ownership.
 *
 * Thread rules. Each slot carries one tag:
 *   [any-thread]   may be called from any thread at any time after init.
 *   [model-query]  a const query on one model. Concurrency is governed by the
 *                  kernel's declared `thread_safety` level (below).
 *   [model-owner]  load and release: never concurrently with any other call on
 *                  the same model.
 * Errors. A slot returning a status other than CAPMESH_OK or CAPMESH_DEGRADED
 * leaves its outputs unspecified and sets a thread-local error text readable
 * with last_error() on the same thread.
 * Ownership. capmesh_model objects are created by load_* and destroyed by
 * release_model; the caller owns them in between. All other pointers are
 * borrowed for the duration of the call: inputs owned by the caller, output
 * arrays allocated by the caller with the stated capacity.
 */
#ifndef CAPMESH_KERNEL_H
#define CAPMESH_KERNEL_H

#include "capmesh/common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CAPMESH_KERNEL_INTERFACE "capmesh.kernel/1"

/* An opaque loaded model, owned by the caller between load_* and release_model. */
typedef struct capmesh_model capmesh_model;

/* How much concurrency the kernel allows (capmesh_kernel.thread_safety). */
typedef int32_t capmesh_thread_safety;
enum {
    /* One call at a time into the whole kernel, across all models. */
    CAPMESH_THREAD_SERIAL = 0,
    /* Calls on different models may run concurrently; calls on one model are serial. */
    CAPMESH_THREAD_PER_MODEL = 1,
    /* [model-query] slots may run concurrently on one model from any number of threads. */
    CAPMESH_THREAD_CONCURRENT_QUERIES = 2
};

/* Coarse classification of a face's surface or an edge's curve, for reports. */
typedef int32_t capmesh_geometry_type;
enum {
    CAPMESH_GEOM_OTHER = 0,
    CAPMESH_GEOM_PLANE = 1,
    CAPMESH_GEOM_CYLINDER = 2,
    CAPMESH_GEOM_CONE = 3,
    CAPMESH_GEOM_SPHERE = 4,
    CAPMESH_GEOM_TORUS = 5,
    CAPMESH_GEOM_BSPLINE = 6, /* B-spline or NURBS surface or curve */
    CAPMESH_GEOM_REVOLUTION = 7,
    CAPMESH_GEOM_EXTRUSION = 8,
    CAPMESH_GEOM_OFFSET = 9,
    CAPMESH_GEOM_LINE = 10,
    CAPMESH_GEOM_CIRCLE = 11,
    CAPMESH_GEOM_ELLIPSE = 12,
    CAPMESH_GEOM_NONE = 13 /* a degenerate edge: no 3D curve */
};

/* Whole-model facts. */
typedef struct capmesh_model_info {
    uint32_t struct_size;      /* set by the caller to sizeof(capmesh_model_info)          */
    double length_unit_m;      /* metres per model length unit (1e-3 for a mm file); 0 = unknown */
    double tolerance;          /* the model's global linear tolerance, model units       */
    double bbox[6];            /* xmin, ymin, zmin, xmax, ymax, zmax                     */
    const char* file_unit;     /* the length unit the file states ("MILLIMETRE", "INCH"), or "";
                                  model-owned, valid while the model lives                 */
} capmesh_model_info;

/* Facts about one face. */
typedef struct capmesh_face_info {
    uint32_t struct_size;          /* set by the caller                                   */
    capmesh_geometry_type surface; /* kind of underlying surface                           */
    int32_t sense;                 /* +1: outward normal = du x dv; -1: = -(du x dv)       */
    double u_range[2];             /* parametric box of the trimmed face, [min, max]       */
    double v_range[2];
    int32_t periodic_u;            /* non-zero if the surface is periodic (closed) in u   */
    int32_t periodic_v;
    double period_u;               /* the period in u when periodic_u, else 0              */
    double period_v;
    double tolerance;              /* linear tolerance of the face, model units            */
} capmesh_face_info;

/* Facts about one edge. */
typedef struct capmesh_edge_info {
    uint32_t struct_size;        /* set by the caller                                       */
    capmesh_geometry_type curve; /* CAPMESH_GEOM_NONE for a degenerate edge                 */
    double t_range[2];           /* parameter range of the edge, t_range[0] < t_range[1]     */
    int32_t degenerate;          /* non-zero: zero 3D length (pole, apex); no 3D curve       */
    int32_t closed;              /* non-zero: start vertex == end vertex                     */
    int32_t start_vertex;        /* vertex index at t_range[0]                               */
    int32_t end_vertex;          /* vertex index at t_range[1] (== start when closed/degenerate) */
    double tolerance;            /* linear tolerance of the edge, model units                */
} capmesh_edge_info;

/* Facts about one coedge (one use of an edge by a loop of a face). */
typedef struct capmesh_coedge_info {
    uint32_t struct_size; /* set by the caller                                             */
    int32_t edge;         /* the edge it uses                                               */
    int32_t loop;         /* the loop it belongs to                                         */
    int32_t face;         /* the face of that loop                                          */
    int32_t sense;        /* +1: the loop runs along increasing t; -1: decreasing          */
    int32_t seam_partner; /* the other coedge of the same edge on the same face, or -1     */
} capmesh_coedge_info;

/* Position and derivatives of a face at (u, v). Entries beyond the order asked
 * for are left untouched. */
typedef struct capmesh_surface_eval {
    double p[3];
    double du[3], dv[3];
    double duu[3], duv[3], dvv[3];
} capmesh_surface_eval;

/* Position and derivatives of an edge's 3D curve at t. */
typedef struct capmesh_curve_eval {
    double p[3];
    double d1[3];
    double d2[3];
} capmesh_curve_eval;

/* Position and derivatives of a coedge's pcurve at the edge parameter t. */
typedef struct capmesh_pcurve_eval {
    double uv[2];
    double d1[2];
    double d2[2];
} capmesh_pcurve_eval;

/* Result of a projection onto a face. */
typedef struct capmesh_face_projection {
    double uv[2];     /* parameters of the closest point, inside the face's parametric box */
    double p[3];      /* that closest point                                               */
    double distance;  /* |p - query|                                                      */
} capmesh_face_projection;

/* Principal curvatures of a face, signed against the oriented normal
 * (positive where the face bends away from its outward normal, as on a sphere
 * seen from outside). */
typedef struct capmesh_curvature {
    double k1, k2;     /* k1 >= k2, in 1 / model length unit */
    double dir1[3];    /* unit principal direction of k1     */
    double dir2[3];    /* unit principal direction of k2     */
} capmesh_curvature;

typedef struct capmesh_kernel capmesh_kernel;

struct capmesh_kernel {
    uint32_t struct_size;                /* sizeof(capmesh_kernel) as the plugin knows it */
    capmesh_thread_safety thread_safety; /* the concurrency this kernel guarantees        */
    /* File extensions this kernel loads, lower case without dot, NULL-terminated
     * array; static, plugin-owned. e.g. {"step", "stp", NULL}. */
    const char* const* file_extensions;

    /* --- ABI 1.0: lifetime and errors --- */

    /* [model-owner] Load the model in the file `path` (borrowed) with
     * `options_json` (a JSON object as text, borrowed; NULL or "" means
     * defaults). On success *out is a new model owned by the caller.
     * CAPMESH_BAD_INPUT for an unreadable or invalid file, with last_error()
     * naming the file and the place. Optional (NULL if unsupported). */
    capmesh_status (*load_file)(const char* path, const char* options_json, capmesh_model** out);

    /* [model-owner] Load a model from `size` bytes of text at `data` (borrowed),
     * e.g. a JSON model. `name` (borrowed, may be NULL) names the source in
     * errors. Optional. */
    capmesh_status (*load_memory)(const char* data, size_t size, const char* name,
                                  const char* options_json, capmesh_model** out);

    /* [model-owner] Destroy a model. NULL is ignored. Required. */
    void (*release_model)(capmesh_model* model);

    /* [any-thread] The error text of the last failed call on this thread, or
     * "" if none. Kernel-owned; valid until the next call into the kernel from
     * the same thread. Required. */
    const char* (*last_error)(void);

    /* --- ABI 1.0: topology --- */

    /* [model-query] Number of entities of `kind` (1 for CAPMESH_MODEL). Required. */
    capmesh_status (*count)(const capmesh_model* model, capmesh_kind kind, int32_t* out);

    /* [model-query] Entities of `kind` adjacent to `entity`, in the order the
     * contract defines (e.g. the coedges of a loop in loop order, the loops of
     * a face outer first, the vertices of an edge start then end). Writes up to
     * `capacity` indices to `out` (may be NULL when capacity is 0) and the total
     * number to *total, so a caller can ask for the size first. Required. */
    capmesh_status (*adjacent)(const capmesh_model* model, capmesh_entity entity, capmesh_kind kind,
                               int32_t* out, size_t capacity, size_t* total);

    /* [model-query] Fill the info struct; the caller sets info->struct_size. Required. */
    capmesh_status (*model_info)(const capmesh_model* model, capmesh_model_info* info);
    capmesh_status (*face_info)(const capmesh_model* model, int32_t face, capmesh_face_info* info);
    capmesh_status (*edge_info)(const capmesh_model* model, int32_t edge, capmesh_edge_info* info);
    capmesh_status (*coedge_info)(const capmesh_model* model, int32_t coedge, capmesh_coedge_info* info);

    /* --- ABI 1.0: geometry --- */

    /* [model-query] Position of a vertex. Required. */
    capmesh_status (*eval_vertex)(const capmesh_model* model, int32_t vertex, double p[3]);

    /* [model-query] Position and up to `order` (0, 1 or 2) derivatives of an
     * edge at t. A degenerate edge returns its vertex and zero derivatives.
     * Required. */
    capmesh_status (*eval_edge)(const capmesh_model* model, int32_t edge, double t, int32_t order,
                                capmesh_curve_eval* out);

    /* [model-query] Position and up to `order` derivatives of the surface of
     * a face at uv (untrimmed: any uv in the face's parametric box). Required. */
    capmesh_status (*eval_face)(const capmesh_model* model, int32_t face, const double uv[2],
                                int32_t order, capmesh_surface_eval* out);

    /* [model-query] uv (and derivatives in t) of the pcurve of a coedge at the
     * *edge* parameter t. Defined for degenerate and seam edges. Required. */
    capmesh_status (*eval_pcurve)(const capmesh_model* model, int32_t coedge, double t, int32_t order,
                                  capmesh_pcurve_eval* out);

    /* [model-query] Unit outward normal of a face at uv, face sense applied.
     * CAPMESH_DEGRADED where du x dv vanishes (pole, apex): the normal is then
     * a limit from nearby points. Required. */
    capmesh_status (*face_normal)(const capmesh_model* model, int32_t face, const double uv[2], double n[3]);

    /* [model-query] Closest point of the face's surface (within its parametric
     * box) to `p`. `seed_uv` (may be NULL) is a nearby guess that selects the
     * branch near seams and poles. Required. */
    capmesh_status (*project_face)(const capmesh_model* model, int32_t face, const double p[3],
                                   const double* seed_uv, capmesh_face_projection* out);

    /* [model-query] Closest point of an edge to `p`: its parameter in
     * t_range, the point and the distance. `seed_t` may be NULL. Required. */
    capmesh_status (*project_edge)(const capmesh_model* model, int32_t edge, const double p[3],
                                   const double* seed_t, double* t, double closest[3], double* distance);

    /* [model-query] Principal curvatures at uv. CAPMESH_DEGRADED at a singular
     * point. Optional (CAPMESH_CAP_KERNEL_CURVATURE). */
    capmesh_status (*face_curvature)(const capmesh_model* model, int32_t face, const double uv[2],
                                     capmesh_curvature* out);

    /* [model-query] Curvature of an edge at t (0 for a line or degenerate edge).
     * Optional (CAPMESH_CAP_KERNEL_CURVATURE). */
    capmesh_status (*edge_curvature)(const capmesh_model* model, int32_t edge, double t, double* curvature);

    /* [model-query] Axis-aligned box (xmin, ymin, zmin, xmax, ymax, zmax)
     * containing the entity, possibly loose by the tolerance. Required. */
    capmesh_status (*bounding_box)(const capmesh_model* model, capmesh_entity entity, double box[6]);

    /* [model-query] Linear tolerance of the entity (model units). Required. */
    capmesh_status (*tolerance)(const capmesh_model* model, capmesh_entity entity, double* out);

    /* [model-query] A human-readable name of the entity (the file's own label
     * or id), written NUL-terminated into `buffer` (capacity bytes, truncated).
     * CAPMESH_UNSUPPORTED if the file names nothing. Optional. */
    capmesh_status (*entity_name)(const capmesh_model* model, capmesh_entity entity, char* buffer,
                                  size_t capacity);

    /* [any-thread] An extension table by id, e.g. CAPMESH_EXT_SINGULARITIES,
     * or NULL. Static and plugin-owned. Required (may always return NULL). */
    const void* (*get_extension)(const char* extension_id);
};

/* The frozen ABI 1.0 sizes: the smallest struct_size a host accepts. */
#define CAPMESH_KERNEL_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_kernel, get_extension)
#define CAPMESH_MODEL_INFO_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_model_info, file_unit)
#define CAPMESH_FACE_INFO_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_face_info, tolerance)
#define CAPMESH_EDGE_INFO_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_edge_info, tolerance)
#define CAPMESH_COEDGE_INFO_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_coedge_info, seam_partner)

#ifdef __cplusplus
}
#endif

#endif /* CAPMESH_KERNEL_H */
