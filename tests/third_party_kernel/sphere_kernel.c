/*
 * A third-party kernel plugin in plain C, built only against the installed
 * capmesh headers: an analytic sphere of radius R (read from a one-line
 * ".sphere" file, "radius 2.5"), given as one face with two poles and a seam.
 *
 * Parametrization: u in [0, 2pi] (longitude), v in [-pi/2, pi/2] (latitude),
 *   sigma(u, v) = R (cos v cos u, cos v sin u, sin v),  du x dv = R cos v sigma.
 * Topology:
 *   vertices 0 south pole, 1 north pole
 *   edges    0 seam meridian at u = 0, t = latitude in [-pi/2, pi/2], v0 -> v1
 *            1 south pole, degenerate, t = u in [0, 2pi]
 *            2 north pole, degenerate, t = u in [0, 2pi]
 *   coedges  (one loop, counter-clockwise in uv)
 *            0 edge 1, sense +1, pcurve (t, -pi/2)
 *            1 edge 0, sense +1, pcurve (2pi, t)     seam, partner 3
 *            2 edge 2, sense -1, pcurve (t,  pi/2)
 *            3 edge 0, sense -1, pcurve (0, t)       seam, partner 1
 *   loop 0, face 0, shell 0, region 0.
 *
 * Built with one of these defined, it breaks the kernel contract in one way,
 * for the tests that prove `capmesh check-kernel` catches it (and only the
 * check made for it fails):
 *   MUTATE_NORMAL_SIGN      face_normal points inwards, against sense * (du x dv)
 *   MUTATE_LOOP_CLOCKWISE   the loop runs clockwise in uv (coedges reversed)
 *   MUTATE_PCURVE_DIRECTION the seam pcurve at u = 2pi reports d(uv)/dt reversed
 *   MUTATE_VERTEX           eval_vertex puts the north pole 1 % of the radius aside
 *   MUTATE_BOUNDING_BOX     the face's box misses its southern half
 */
#include <capmesh/capmesh.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define TWO_PI (2.0 * M_PI)
#define HALF_PI (0.5 * M_PI)

struct capmesh_model {
    double radius;
};

static _Thread_local char g_error[512];

static capmesh_status fail(capmesh_status status, const char* message) {
    snprintf(g_error, sizeof g_error, "%s", message);
    return status;
}

static const char* sphere_last_error(void) { return g_error; }

static capmesh_status sphere_load_file(const char* path, const char* options_json, capmesh_model** out) {
    (void)options_json;
    FILE* file = fopen(path, "r");
    if (!file) {
        snprintf(g_error, sizeof g_error, "%s: cannot open the file", path);
        return CAPMESH_BAD_INPUT;
    }
    double radius = 0;
    const int read = fscanf(file, " radius %lf", &radius);
    fclose(file);
    if (read != 1 || !(radius > 0) || !isfinite(radius)) {
        snprintf(g_error, sizeof g_error, "%s:1: expected 'radius <positive number>'", path);
        return CAPMESH_BAD_INPUT;
    }
    capmesh_model* model = (capmesh_model*)malloc(sizeof *model);
    if (!model) return fail(CAPMESH_FAILURE, "out of memory");
    model->radius = radius;
    *out = model;
    return CAPMESH_OK;
}

static void sphere_release(capmesh_model* model) { free(model); }

static const int32_t k_counts[CAPMESH_KIND_COUNT] = {
    [CAPMESH_VERTEX] = 2, [CAPMESH_EDGE] = 3,  [CAPMESH_FACE] = 1,  [CAPMESH_REGION] = 1,
    [CAPMESH_COEDGE] = 4, [CAPMESH_LOOP] = 1,  [CAPMESH_SHELL] = 1, [CAPMESH_MODEL] = 1,
};

static int valid(capmesh_entity e) {
    return e.kind >= 0 && e.kind < CAPMESH_KIND_COUNT && e.index >= 0 && e.index < k_counts[e.kind];
}

static capmesh_status sphere_count(const capmesh_model* model, capmesh_kind kind, int32_t* out) {
    (void)model;
    if (kind < 0 || kind >= CAPMESH_KIND_COUNT) return fail(CAPMESH_BAD_INPUT, "unknown entity kind");
    *out = k_counts[kind];
    return CAPMESH_OK;
}

static const int32_t k_coedge_edge[4] = {1, 0, 2, 0};
#ifdef MUTATE_LOOP_CLOCKWISE
static const int32_t k_coedge_sense[4] = {-1, -1, +1, +1};
static const int32_t k_loop_order[4] = {3, 2, 1, 0};
#else
static const int32_t k_coedge_sense[4] = {+1, +1, -1, -1};
static const int32_t k_loop_order[4] = {0, 1, 2, 3};
#endif

static capmesh_status emit(const int32_t* list, size_t n, int32_t* out, size_t capacity, size_t* total) {
    for (size_t i = 0; i < n && i < capacity; ++i) out[i] = list[i];
    *total = n;
    return CAPMESH_OK;
}

static capmesh_status sphere_adjacent(const capmesh_model* model, capmesh_entity e, capmesh_kind kind,
                                      int32_t* out, size_t capacity, size_t* total) {
    (void)model;
    if (!valid(e) || kind < 0 || kind >= CAPMESH_KIND_COUNT || kind == CAPMESH_MODEL)
        return fail(CAPMESH_BAD_INPUT, "invalid entity or kind");
    static const int32_t all[4] = {0, 1, 2, 3};
    static const int32_t seam_coedges[2] = {1, 3}, south_edges[2] = {0, 1}, north_edges[2] = {0, 2};
    static const int32_t face_edges[3] = {1, 0, 2};
    const int32_t one = 0;
    switch (e.kind * 16 + kind) {
        case CAPMESH_EDGE * 16 + CAPMESH_VERTEX: {
            const int32_t seam[2] = {0, 1}, pole = e.index == 1 ? 0 : 1;
            return e.index == 0 ? emit(seam, 2, out, capacity, total) : emit(&pole, 1, out, capacity, total);
        }
        case CAPMESH_EDGE * 16 + CAPMESH_COEDGE: {
            const int32_t pole = e.index == 1 ? 0 : 2;
            return e.index == 0 ? emit(seam_coedges, 2, out, capacity, total) : emit(&pole, 1, out, capacity, total);
        }
        case CAPMESH_VERTEX * 16 + CAPMESH_EDGE:
            return emit(e.index == 0 ? south_edges : north_edges, 2, out, capacity, total);
        case CAPMESH_VERTEX * 16 + CAPMESH_COEDGE: {
            const int32_t south[3] = {0, 1, 3}, north[3] = {1, 2, 3};
            return emit(e.index == 0 ? south : north, 3, out, capacity, total);
        }
        case CAPMESH_COEDGE * 16 + CAPMESH_EDGE: return emit(&k_coedge_edge[e.index], 1, out, capacity, total);
        case CAPMESH_COEDGE * 16 + CAPMESH_VERTEX: {
            const int32_t seam[2] = {0, 1}, pole = e.index == 0 ? 0 : 1;
            return k_coedge_edge[e.index] == 0 ? emit(seam, 2, out, capacity, total)
                                               : emit(&pole, 1, out, capacity, total);
        }
        case CAPMESH_FACE * 16 + CAPMESH_EDGE:
        case CAPMESH_LOOP * 16 + CAPMESH_EDGE: return emit(face_edges, 3, out, capacity, total);
        case CAPMESH_FACE * 16 + CAPMESH_COEDGE:
        case CAPMESH_LOOP * 16 + CAPMESH_COEDGE: return emit(k_loop_order, 4, out, capacity, total);
        default:
            /* Everything else is either the entity itself or all entities of
             * that kind: the model is one connected sphere. */
            if (kind == e.kind) return emit(&e.index, 1, out, capacity, total);
            if (k_counts[kind] == 1) return emit(&one, 1, out, capacity, total);
            return emit(all, (size_t)k_counts[kind], out, capacity, total);
    }
}

static capmesh_status sphere_model_info(const capmesh_model* model, capmesh_model_info* info) {
    const double r = model->radius;
    info->length_unit_m = 0;
    info->file_unit = "";
    info->tolerance = 1e-12 * r;
    const double box[6] = {-r, -r, -r, r, r, r};
    memcpy(info->bbox, box, sizeof box);
    return CAPMESH_OK;
}

static capmesh_status sphere_face_info(const capmesh_model* model, int32_t face, capmesh_face_info* info) {
    if (face != 0) return fail(CAPMESH_BAD_INPUT, "no such face");
    info->surface = CAPMESH_GEOM_SPHERE;
    info->sense = +1;
    info->u_range[0] = 0;
    info->u_range[1] = TWO_PI;
    info->v_range[0] = -HALF_PI;
    info->v_range[1] = HALF_PI;
    info->periodic_u = 1;
    info->periodic_v = 0;
    info->period_u = TWO_PI;
    info->period_v = 0;
    info->tolerance = 1e-12 * model->radius;
    return CAPMESH_OK;
}

static capmesh_status sphere_edge_info(const capmesh_model* model, int32_t edge, capmesh_edge_info* info) {
    if (edge < 0 || edge > 2) return fail(CAPMESH_BAD_INPUT, "no such edge");
    info->tolerance = 1e-12 * model->radius;
    info->closed = edge != 0;
    info->degenerate = edge != 0;
    info->curve = edge == 0 ? CAPMESH_GEOM_CIRCLE : CAPMESH_GEOM_NONE;
    info->t_range[0] = edge == 0 ? -HALF_PI : 0;
    info->t_range[1] = edge == 0 ? HALF_PI : TWO_PI;
    info->start_vertex = edge == 2 ? 1 : 0;
    info->end_vertex = edge == 0 ? 1 : info->start_vertex;
    return CAPMESH_OK;
}

static capmesh_status sphere_coedge_info(const capmesh_model* model, int32_t coedge, capmesh_coedge_info* info) {
    (void)model;
    if (coedge < 0 || coedge > 3) return fail(CAPMESH_BAD_INPUT, "no such coedge");
    info->edge = k_coedge_edge[coedge];
    info->loop = 0;
    info->face = 0;
    info->sense = k_coedge_sense[coedge];
    info->seam_partner = coedge == 1 ? 3 : coedge == 3 ? 1 : -1;
    return CAPMESH_OK;
}

static void pole(const capmesh_model* model, int32_t vertex, double p[3]) {
    p[0] = p[1] = 0;
    p[2] = vertex == 0 ? -model->radius : model->radius;
}

static capmesh_status sphere_eval_vertex(const capmesh_model* model, int32_t vertex, double p[3]) {
    if (vertex < 0 || vertex > 1) return fail(CAPMESH_BAD_INPUT, "no such vertex");
    pole(model, vertex, p);
#ifdef MUTATE_VERTEX
    if (vertex == 1) p[0] += 0.01 * model->radius;
#endif
    return CAPMESH_OK;
}

static void set3(double out[3], double x, double y, double z) {
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

static capmesh_status sphere_eval_edge(const capmesh_model* model, int32_t edge, double t, int32_t order,
                                       capmesh_curve_eval* out) {
    const double r = model->radius;
    if (edge < 0 || edge > 2) return fail(CAPMESH_BAD_INPUT, "no such edge");
    if (edge != 0) {
        pole(model, edge == 1 ? 0 : 1, out->p);
        if (order >= 1) set3(out->d1, 0, 0, 0);
        if (order >= 2) set3(out->d2, 0, 0, 0);
        return CAPMESH_OK;
    }
    /* The contract: outside the range, clamp and say so. */
    const capmesh_status status = (t < -HALF_PI || t > HALF_PI) ? CAPMESH_DEGRADED : CAPMESH_OK;
    t = t < -HALF_PI ? -HALF_PI : t > HALF_PI ? HALF_PI : t;
    set3(out->p, r * cos(t), 0, r * sin(t));
    if (order >= 1) set3(out->d1, -r * sin(t), 0, r * cos(t));
    if (order >= 2) set3(out->d2, -r * cos(t), 0, -r * sin(t));
    return status;
}

static capmesh_status sphere_eval_face(const capmesh_model* model, int32_t face, const double uv[2], int32_t order,
                                       capmesh_surface_eval* out) {
    if (face != 0) return fail(CAPMESH_BAD_INPUT, "no such face");
    /* u is periodic and wraps by itself; v is clamped into its range. */
    const double v = uv[1] < -HALF_PI ? -HALF_PI : uv[1] > HALF_PI ? HALF_PI : uv[1];
    const capmesh_status status = v != uv[1] ? CAPMESH_DEGRADED : CAPMESH_OK;
    const double r = model->radius, cu = cos(uv[0]), su = sin(uv[0]), cv = cos(v), sv = sin(v);
    set3(out->p, r * cv * cu, r * cv * su, r * sv);
    if (order >= 1) {
        set3(out->du, -r * cv * su, r * cv * cu, 0);
        set3(out->dv, -r * sv * cu, -r * sv * su, r * cv);
    }
    if (order >= 2) {
        set3(out->duu, -r * cv * cu, -r * cv * su, 0);
        set3(out->duv, r * sv * su, -r * sv * cu, 0);
        set3(out->dvv, -r * cv * cu, -r * cv * su, -r * sv);
    }
    return status;
}

static capmesh_status sphere_eval_pcurve(const capmesh_model* model, int32_t coedge, double t, int32_t order,
                                         capmesh_pcurve_eval* out) {
    (void)model;
    switch (coedge) {
        case 0: out->uv[0] = t; out->uv[1] = -HALF_PI; break;
        case 1: out->uv[0] = TWO_PI; out->uv[1] = t; break;
        case 2: out->uv[0] = t; out->uv[1] = HALF_PI; break;
        case 3: out->uv[0] = 0; out->uv[1] = t; break;
        default: return fail(CAPMESH_BAD_INPUT, "no such coedge");
    }
    const int along_u = coedge == 0 || coedge == 2;
    if (order >= 1) {
        out->d1[0] = along_u ? 1 : 0;
        out->d1[1] = along_u ? 0 : 1;
#ifdef MUTATE_PCURVE_DIRECTION
        if (coedge == 1) out->d1[1] = -1;
#endif
    }
    if (order >= 2) out->d2[0] = out->d2[1] = 0;
    return CAPMESH_OK;
}

static int at_pole(const double uv[2]) { return fabs(cos(uv[1])) < 1e-12; }

static capmesh_status sphere_face_normal(const capmesh_model* model, int32_t face, const double uv[2], double n[3]) {
    (void)model;
    if (face != 0) return fail(CAPMESH_BAD_INPUT, "no such face");
    /* The normal is sigma / R everywhere; at a pole it is the limit. */
    set3(n, cos(uv[1]) * cos(uv[0]), cos(uv[1]) * sin(uv[0]), sin(uv[1]));
    capmesh_status status = CAPMESH_OK;
    if (at_pole(uv)) {
        set3(n, 0, 0, uv[1] > 0 ? 1 : -1);
        status = CAPMESH_DEGRADED;
    }
#ifdef MUTATE_NORMAL_SIGN
    set3(n, -n[0], -n[1], -n[2]);
#endif
    return status;
}

static capmesh_status sphere_project_face(const capmesh_model* model, int32_t face, const double p[3],
                                          const double* seed_uv, capmesh_face_projection* out) {
    if (face != 0) return fail(CAPMESH_BAD_INPUT, "no such face");
    const double rho = hypot(p[0], p[1]), len = hypot(rho, p[2]);
    double u = rho > 0 ? atan2(p[1], p[0]) : (seed_uv ? seed_uv[0] : 0);
    if (u < 0) u += TWO_PI;
    /* On the seam, take the side the seed is on. */
    if (seed_uv && u < 1e-9 && seed_uv[0] > M_PI) u = TWO_PI;
    if (u > TWO_PI) u = TWO_PI;
    const double v = len > 0 ? atan2(p[2], rho) : (seed_uv ? seed_uv[1] : 0);
    out->uv[0] = u;
    out->uv[1] = v;
    capmesh_surface_eval e;
    sphere_eval_face(model, 0, out->uv, 0, &e);
    memcpy(out->p, e.p, sizeof e.p);
    out->distance = fabs(len - model->radius);
    return CAPMESH_OK;
}

static capmesh_status sphere_project_edge(const capmesh_model* model, int32_t edge, const double p[3],
                                          const double* seed_t, double* t, double closest[3], double* distance) {
    if (edge < 0 || edge > 2) return fail(CAPMESH_BAD_INPUT, "no such edge");
    if (edge != 0) {
        *t = seed_t ? seed_t[0] : 0;
    } else {
        double angle = atan2(p[2], p[0]);
        if (angle > HALF_PI || angle < -HALF_PI) angle = p[2] >= 0 ? HALF_PI : -HALF_PI;
        *t = angle;
    }
    capmesh_curve_eval e;
    sphere_eval_edge(model, edge, *t, 0, &e);
    memcpy(closest, e.p, sizeof e.p);
    *distance = sqrt((p[0] - e.p[0]) * (p[0] - e.p[0]) + (p[1] - e.p[1]) * (p[1] - e.p[1]) +
                     (p[2] - e.p[2]) * (p[2] - e.p[2]));
    return CAPMESH_OK;
}

static capmesh_status sphere_face_curvature(const capmesh_model* model, int32_t face, const double uv[2],
                                            capmesh_curvature* out) {
    if (face != 0) return fail(CAPMESH_BAD_INPUT, "no such face");
    out->k1 = out->k2 = 1.0 / model->radius;
    if (at_pole(uv)) {
        set3(out->dir1, 1, 0, 0);
        set3(out->dir2, 0, 1, 0);
        return CAPMESH_DEGRADED;
    }
    set3(out->dir1, -sin(uv[0]), cos(uv[0]), 0);
    set3(out->dir2, -sin(uv[1]) * cos(uv[0]), -sin(uv[1]) * sin(uv[0]), cos(uv[1]));
    return CAPMESH_OK;
}

static capmesh_status sphere_edge_curvature(const capmesh_model* model, int32_t edge, double t, double* curvature) {
    (void)t;
    if (edge < 0 || edge > 2) return fail(CAPMESH_BAD_INPUT, "no such edge");
    *curvature = edge == 0 ? 1.0 / model->radius : 0;
    return CAPMESH_OK;
}

static capmesh_status sphere_bounding_box(const capmesh_model* model, capmesh_entity e, double box[6]) {
    if (!valid(e)) return fail(CAPMESH_BAD_INPUT, "no such entity");
    const double r = model->radius;
    double b[6] = {-r, -r, -r, r, r, r};
    if (e.kind == CAPMESH_VERTEX) {
        double p[3] = {0, 0, 0};
        sphere_eval_vertex(model, e.index, p);
        const double point[6] = {p[0], p[1], p[2], p[0], p[1], p[2]};
        memcpy(b, point, sizeof b);
    } else if (e.kind == CAPMESH_EDGE && e.index != 0) {
        const double z = e.index == 1 ? -r : r;
        const double point[6] = {0, 0, z, 0, 0, z};
        memcpy(b, point, sizeof b);
    } else if (e.kind == CAPMESH_EDGE) {
        const double seam[6] = {0, 0, -r, r, 0, r};
        memcpy(b, seam, sizeof b);
    }
#ifdef MUTATE_BOUNDING_BOX
    if (e.kind == CAPMESH_FACE) b[2] = 0;
#endif
    memcpy(box, b, sizeof b);
    return CAPMESH_OK;
}

static capmesh_status sphere_tolerance(const capmesh_model* model, capmesh_entity e, double* out) {
    if (!valid(e)) return fail(CAPMESH_BAD_INPUT, "no such entity");
    *out = 1e-12 * model->radius;
    return CAPMESH_OK;
}

static const void* sphere_get_extension(const char* id) {
    (void)id;
    return NULL;
}

static const char* const k_extensions[] = {"sphere", NULL};

#ifdef CAPMESH_TEST_APPENDED_SLOT
/* Built against a header with one slot appended (tests/abi/): the slot a
 * host of the older minor never sees. */
static int32_t sphere_appended_slot(const capmesh_model* model) {
    (void)model;
    return 42;
}
#endif

static const capmesh_kernel k_kernel = {
    .struct_size = sizeof(capmesh_kernel),
    .thread_safety = CAPMESH_THREAD_CONCURRENT_QUERIES,
    .file_extensions = k_extensions,
    .load_file = sphere_load_file,
    .load_memory = NULL,
    .release_model = sphere_release,
    .last_error = sphere_last_error,
    .count = sphere_count,
    .adjacent = sphere_adjacent,
    .model_info = sphere_model_info,
    .face_info = sphere_face_info,
    .edge_info = sphere_edge_info,
    .coedge_info = sphere_coedge_info,
    .eval_vertex = sphere_eval_vertex,
    .eval_edge = sphere_eval_edge,
    .eval_face = sphere_eval_face,
    .eval_pcurve = sphere_eval_pcurve,
    .face_normal = sphere_face_normal,
    .project_face = sphere_project_face,
    .project_edge = sphere_project_edge,
    .face_curvature = sphere_face_curvature,
    .edge_curvature = sphere_edge_curvature,
    .bounding_box = sphere_bounding_box,
    .tolerance = sphere_tolerance,
    .entity_name = NULL,
    .get_extension = sphere_get_extension,
#ifdef CAPMESH_TEST_APPENDED_SLOT
    .appended_slot = sphere_appended_slot,
#endif
};

static capmesh_status sphere_init(const capmesh_host* host, char* error, size_t capacity) {
    (void)host;
    (void)error;
    (void)capacity;
    return CAPMESH_OK;
}

static void sphere_deinit(void) {}

static const void* sphere_get_interface(const char* id) {
    return strcmp(id, CAPMESH_KERNEL_INTERFACE) == 0 ? &k_kernel : NULL;
}

static const capmesh_plugin_descriptor k_descriptor = {
    .struct_size = sizeof(capmesh_plugin_descriptor),
    .id = "org.example.sphere",
    .name = "sphere",
    .version = "1.0.0",
    .description = "Analytic sphere with two poles and a seam (third-party example)",
    .kind = CAPMESH_PLUGIN_KERNEL,
    .capabilities = CAPMESH_CAP_KERNEL_LOAD_FILE | CAPMESH_CAP_KERNEL_SECOND_DERIV |
                    CAPMESH_CAP_KERNEL_SEEDED_PROJECT | CAPMESH_CAP_KERNEL_CURVATURE,
};

static const capmesh_plugin k_plugin = {
    .struct_size = sizeof(capmesh_plugin),
    .abi = {CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR},
    .descriptor = &k_descriptor,
    .init = sphere_init,
    .deinit = sphere_deinit,
    .get_interface = sphere_get_interface,
};

CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi) {
    return host_abi->major == CAPMESH_ABI_MAJOR ? &k_plugin : NULL;
}
