/*
 * A third-party mesher plugin in plain C, built against the capmesh headers
 * alone: it covers each face's parametric box with a grid of
 * `divisions` x `divisions` cells, two triangles a cell, evaluated on the
 * surface. Deliberately poor, it is the second mesher the host is tested
 * with, and the source of meshes that are wrong in known ways:
 *   - "trim": "cells" keeps the cells whose centre lies inside the face's
 *     loops, so the mesh around a trimmed hole is a staircase that follows no
 *     model edge; "none" (the default) keeps every cell (right on an
 *     untrimmed face).
 *   - "segments": "own" emits the edge segments on nodes of their own, not
 *     shared with the triangles; "none" (the default) emits no segment.
 * Node ids are chosen by this mesher and are not 0, 1, 2... in order.
 * Parameters are parsed by looking for their keys; the schema says what is
 * accepted.
 */
#include <capmesh/capmesh.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_LOOP_POINTS 4096

static const char* const k_schema =
    "{\"$schema\": \"https://json-schema.org/draft/2020-12/schema\", \"type\": \"object\","
    " \"additionalProperties\": false, \"properties\": {"
    " \"divisions\": {\"type\": \"integer\", \"minimum\": 1, \"maximum\": 1000},"
    " \"trim\": {\"enum\": [\"none\", \"cells\"]},"
    " \"segments\": {\"enum\": [\"none\", \"own\"]}}}";

static const char* grid_parameter_schema(void) { return k_schema; }

static void say(char* message, size_t capacity, const char* text) {
    if (message && capacity) snprintf(message, capacity, "%s", text);
}

/* The value text after "key": in a flat JSON object, or NULL. */
static const char* find_value(const char* json, const char* key) {
    char pattern[64];
    snprintf(pattern, sizeof pattern, "\"%s\"", key);
    const char* at = json ? strstr(json, pattern) : NULL;
    if (!at) return NULL;
    at = strchr(at + strlen(pattern), ':');
    if (!at) return NULL;
    ++at;
    while (*at == ' ') ++at;
    return at;
}

typedef struct options {
    int divisions;
    int trim_cells;
    int own_segments;
} options;

static options parse(const char* json) {
    options o = {8, 0, 0};
    const char* v = find_value(json, "divisions");
    if (v) o.divisions = atoi(v);
    v = find_value(json, "trim");
    if (v) o.trim_cells = strncmp(v, "\"cells\"", 7) == 0;
    v = find_value(json, "segments");
    if (v) o.own_segments = strncmp(v, "\"own\"", 5) == 0;
    return o;
}

/* Node ids: spread out and offset, to prove the host takes any unique ids. */
static int64_t node_id(int64_t n) { return 1000 + 3 * n; }

typedef struct emitter {
    const capmesh_mesh_sink* sink;
    int64_t nodes;
} emitter;

static capmesh_status emit_node(emitter* e, const double p[3], capmesh_kind dim, int32_t entity, double a, double b,
                                int64_t* id) {
    capmesh_node n;
    memset(&n, 0, sizeof n);
    n.id = node_id(e->nodes++);
    memcpy(n.p, p, sizeof n.p);
    n.dim = dim;
    n.entity = entity;
    n.param[0] = a;
    n.param[1] = b;
    *id = n.id;
    return e->sink->add_nodes(e->sink->sink_data, &n, 1);
}

/* Whether (u, v) lies inside the face's loops: the even-odd rule over the
 * loops' pcurves, sampled. */
static int inside(const double* loop_uv, size_t points, const size_t* loop_end, size_t loops, double u, double v) {
    int in = 0;
    size_t start = 0;
    for (size_t l = 0; l < loops; ++l) {
        const size_t end = loop_end[l];
        for (size_t i = start; i < end; ++i) {
            const size_t j = i + 1 < end ? i + 1 : start;
            const double u0 = loop_uv[2 * i], v0 = loop_uv[2 * i + 1], u1 = loop_uv[2 * j], v1 = loop_uv[2 * j + 1];
            if ((v0 > v) != (v1 > v) && u < u0 + (v - v0) * (u1 - u0) / (v1 - v0)) in = !in;
        }
        start = end;
    }
    (void)points;
    return in;
}

static capmesh_status mesh_face(const capmesh_kernel* k, const capmesh_model* m, int32_t face, const options* o,
                                emitter* e, int32_t* triangles) {
    capmesh_face_info info;
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    int64_t* ids = NULL;
    capmesh_status s = k->face_info(m, face, &info);
    if (!CAPMESH_SUCCEEDED(s)) return s;
    /* The loops as uv polygons, for trimming by cells. */
    double* loop_uv = NULL;
    size_t loop_end[64], loops = 0, points = 0;
    if (o->trim_cells) {
        loop_uv = (double*)malloc(sizeof(double) * 2 * MAX_LOOP_POINTS);
        if (!loop_uv) return CAPMESH_FAILURE;
        int32_t loop_ids[64];
        size_t total = 0;
        s = k->adjacent(m, (capmesh_entity){CAPMESH_FACE, face}, CAPMESH_LOOP, loop_ids, 64, &total);
        if (!CAPMESH_SUCCEEDED(s)) goto done;
        for (size_t l = 0; l < total && l < 64; ++l) {
            int32_t coedges[256];
            size_t count = 0;
            s = k->adjacent(m, (capmesh_entity){CAPMESH_LOOP, loop_ids[l]}, CAPMESH_COEDGE, coedges, 256, &count);
            if (!CAPMESH_SUCCEEDED(s)) goto done;
            for (size_t c = 0; c < count && c < 256; ++c) {
                capmesh_coedge_info ci;
                capmesh_edge_info ei;
                memset(&ci, 0, sizeof ci);
                memset(&ei, 0, sizeof ei);
                ci.struct_size = sizeof ci;
                ei.struct_size = sizeof ei;
                if (!CAPMESH_SUCCEEDED(s = k->coedge_info(m, coedges[c], &ci))) goto done;
                if (!CAPMESH_SUCCEEDED(s = k->edge_info(m, ci.edge, &ei))) goto done;
                for (int i = 0; i < 32 && points < MAX_LOOP_POINTS; ++i) {
                    const double w = i / 32.0;
                    const double t = ci.sense > 0 ? ei.t_range[0] + w * (ei.t_range[1] - ei.t_range[0])
                                                  : ei.t_range[1] - w * (ei.t_range[1] - ei.t_range[0]);
                    capmesh_pcurve_eval pc;
                    if (!CAPMESH_SUCCEEDED(s = k->eval_pcurve(m, coedges[c], t, 0, &pc))) goto done;
                    loop_uv[2 * points] = pc.uv[0];
                    loop_uv[2 * points + 1] = pc.uv[1];
                    ++points;
                }
            }
            loop_end[loops++] = points;
        }
    }
    const int n = o->divisions;
    ids = (int64_t*)malloc(sizeof(int64_t) * (size_t)(n + 1) * (size_t)(n + 1));
    if (!ids) {
        s = CAPMESH_FAILURE;
        goto done;
    }
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const double uv[2] = {info.u_range[0] + (info.u_range[1] - info.u_range[0]) * i / n,
                                  info.v_range[0] + (info.v_range[1] - info.v_range[0]) * j / n};
            capmesh_surface_eval se;
            if (!CAPMESH_SUCCEEDED(s = k->eval_face(m, face, uv, 0, &se)) ||
                !CAPMESH_SUCCEEDED(s = emit_node(e, se.p, CAPMESH_FACE, face, uv[0], uv[1], &ids[i * (n + 1) + j])))
                goto done;
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            if (o->trim_cells) {
                const double uc = info.u_range[0] + (info.u_range[1] - info.u_range[0]) * (i + 0.5) / n;
                const double vc = info.v_range[0] + (info.v_range[1] - info.v_range[0]) * (j + 0.5) / n;
                if (!inside(loop_uv, points, loop_end, loops, uc, vc)) continue;
            }
            const int64_t a = ids[i * (n + 1) + j], b = ids[(i + 1) * (n + 1) + j], c = ids[(i + 1) * (n + 1) + j + 1],
                          d = ids[i * (n + 1) + j + 1];
            /* Counter-clockwise in uv is outward where sense is +1. */
            capmesh_triangle t[2] = {{{a, b, c}, face}, {{a, c, d}, face}};
            if (info.sense < 0) {
                t[0].nodes[1] = c, t[0].nodes[2] = b;
                t[1].nodes[1] = d, t[1].nodes[2] = c;
            }
            if (!CAPMESH_SUCCEEDED(s = e->sink->add_triangles(e->sink->sink_data, t, 2))) goto done;
            *triangles += 2;
        }
    s = CAPMESH_OK;
done:
    free(ids);
    free(loop_uv);
    return s;
}

/* Each edge as `divisions` segments on nodes of its own. */
static capmesh_status own_segments(const capmesh_kernel* k, const capmesh_model* m, const options* o, emitter* e) {
    int32_t edges = 0;
    capmesh_status s = k->count(m, CAPMESH_EDGE, &edges);
    if (!CAPMESH_SUCCEEDED(s)) return s;
    for (int32_t edge = 0; edge < edges; ++edge) {
        capmesh_edge_info ei;
        memset(&ei, 0, sizeof ei);
        ei.struct_size = sizeof ei;
        if (!CAPMESH_SUCCEEDED(s = k->edge_info(m, edge, &ei))) return s;
        if (ei.degenerate) continue;
        int64_t last = 0;
        for (int i = 0; i <= o->divisions; ++i) {
            const double t = ei.t_range[0] + (ei.t_range[1] - ei.t_range[0]) * i / o->divisions;
            capmesh_curve_eval ce;
            int64_t id = 0;
            if (!CAPMESH_SUCCEEDED(s = k->eval_edge(m, edge, t, 0, &ce))) return s;
            if (!CAPMESH_SUCCEEDED(s = emit_node(e, ce.p, CAPMESH_EDGE, edge, t, 0, &id))) return s;
            if (i > 0) {
                const capmesh_segment seg = {{last, id}, edge};
                if (!CAPMESH_SUCCEEDED(s = e->sink->add_segments(e->sink->sink_data, &seg, 1))) return s;
            }
            last = id;
        }
    }
    return CAPMESH_OK;
}

static capmesh_status grid_mesh(const capmesh_mesh_request* request, const capmesh_mesh_sink* sink, char* message,
                                size_t capacity) {
    if (!request || !sink || !request->kernel || !request->model) {
        say(message, capacity, "the mesh request is incomplete");
        return CAPMESH_BAD_INPUT;
    }
    const capmesh_kernel* k = request->kernel;
    const options o = parse(request->parameters_json);
    if (o.divisions < 1 || o.divisions > 1000) {
        say(message, capacity, "divisions must be from 1 to 1000");
        return CAPMESH_BAD_INPUT;
    }
    int32_t faces = 0;
    capmesh_status s = k->count(request->model, CAPMESH_FACE, &faces);
    if (!CAPMESH_SUCCEEDED(s)) {
        say(message, capacity, k->last_error());
        return s;
    }
    emitter e = {sink, 0};
    const size_t wanted = request->faces ? request->face_count : (size_t)faces;
    capmesh_face_result* results = (capmesh_face_result*)calloc(wanted ? wanted : 1, sizeof *results);
    if (!results) return CAPMESH_FAILURE;
    int failed = 0;
    for (size_t i = 0; i < wanted; ++i) {
        const int32_t face = request->faces ? request->faces[i] : (int32_t)i;
        results[i].face = face;
        results[i].status = mesh_face(k, request->model, face, &o, &e, &results[i].triangles);
        if (!CAPMESH_SUCCEEDED(results[i].status)) {
            snprintf(results[i].message, sizeof results[i].message, "%s", k->last_error());
            ++failed;
        }
    }
    if (o.own_segments && !CAPMESH_SUCCEEDED(s = own_segments(k, request->model, &o, &e))) {
        free(results);
        say(message, capacity, "an edge could not be evaluated");
        return s;
    }
    if (CAPMESH_HAS_SLOT(sink, capmesh_mesh_sink, add_face_results) && sink->add_face_results)
        sink->add_face_results(sink->sink_data, results, wanted);
    free(results);
    say(message, capacity, failed ? "some faces failed" : "meshed on a grid");
    return failed ? CAPMESH_DEGRADED : CAPMESH_OK;
}

static const void* grid_get_extension(const char* id) {
    (void)id;
    return NULL;
}

/* It honours no key of the sizes block (its `divisions` parameter decides).
 * Built with GRID_ABI_1_0, it is a mesher of ABI 1.0: its table stops before
 * sizes_honoured, and it never reads the request's sizes_json. */
#ifdef GRID_ABI_1_0
static const capmesh_mesher k_mesher = {CAPMESH_MESHER_SIZE_1_0, grid_parameter_schema, grid_mesh, grid_get_extension, NULL};
#define GRID_MINOR 0
#else
static const char* grid_sizes_honoured(void) { return "[]"; }
static const capmesh_mesher k_mesher = {sizeof(capmesh_mesher), grid_parameter_schema, grid_mesh, grid_get_extension,
                                        grid_sizes_honoured};
#define GRID_MINOR CAPMESH_ABI_MINOR
#endif

static capmesh_status grid_init(const capmesh_host* host, char* error, size_t capacity) {
    (void)host, (void)error, (void)capacity;
    return CAPMESH_OK;
}
static void grid_deinit(void) {}
static const void* grid_get_interface(const char* id) {
    return id && strcmp(id, CAPMESH_MESHER_INTERFACE) == 0 ? &k_mesher : NULL;
}

static const capmesh_plugin_descriptor k_descriptor = {
    sizeof(capmesh_plugin_descriptor), "org.example.grid", "grid", "1.0.0",
    "a uv-grid surface mesher (deliberately poor; a test of the host)", CAPMESH_PLUGIN_MESHER, CAPMESH_CAP_MESHER_SURFACE};

static const capmesh_plugin k_plugin = {sizeof(capmesh_plugin),        {CAPMESH_ABI_MAJOR, GRID_MINOR},
                                        &k_descriptor,                 grid_init,
                                        grid_deinit,                   grid_get_interface};

CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi) {
    return host_abi && host_abi->major == CAPMESH_ABI_MAJOR ? &k_plugin : NULL;
}
