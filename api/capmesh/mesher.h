/*
 * capmesh/mesher.h: the mesher interface, "capmesh.mesher/1".
 *
 * A mesher meshes a model that the host has loaded through some kernel. It
 * queries geometry only through the capmesh_kernel table it is handed, so it
 * works on every kernel, and it emits its result through a sink the host
 * provides, so it never allocates memory the host must free.
 */
#ifndef CAPMESH_MESHER_H
#define CAPMESH_MESHER_H

#include "capmesh/common.h"
#include "capmesh/host.h"
#include "capmesh/kernel.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CAPMESH_MESHER_INTERFACE "capmesh.mesher/1"

/* One mesh node. `id`s are chosen by the mesher, unique within one request,
 * and referenced by later triangles and segments. */
typedef struct capmesh_node {
    int64_t id;
    double p[3];         /* position, model units                                   */
    capmesh_kind dim;    /* classification: CAPMESH_VERTEX, CAPMESH_EDGE or CAPMESH_FACE */
    int32_t entity;      /* index of the vertex, edge or face it lies on             */
    double param[2];     /* t on an edge (param[1] = 0), uv on a face, unused on a vertex */
} capmesh_node;

/* One triangle, counter-clockwise seen from the face's outward normal. */
typedef struct capmesh_triangle {
    int64_t nodes[3];
    int32_t face;
} capmesh_triangle;

/* One edge segment, oriented along increasing edge parameter. Its nodes need
 * not be the triangles' nodes: the host judges the mesh by geometry (a
 * boundary edge of the triangles on a model edge used by one face is free,
 * else a crack), and writes the segments as given. */
typedef struct capmesh_segment {
    int64_t nodes[2];
    int32_t edge;
} capmesh_segment;

/* How one face went, for reports and partial failure. */
typedef struct capmesh_face_result {
    int32_t face;            /* face index                                              */
    capmesh_status status;   /* CAPMESH_OK, CAPMESH_DEGRADED, or why the face is missing */
    int32_t triangles;       /* triangles emitted on it                                 */
    double seconds;          /* wall time spent on it                                   */
    char message[256];       /* NUL-terminated; the reason when status is not OK; else
                                empty, or a note: "rebuilt: WHY" when the mesher built
                                the face more than once (counted by the host's report) */
} capmesh_face_result;

/* The semi-structured layers a mesher built at one singular place of a face
 * (a collapsed side or point), for reports. */
typedef struct capmesh_layer_result {
    int32_t face;       /* face index                                          */
    double uv[2];       /* the middle of the collapsed side, in the face's uv  */
    double p[3];        /* the singular point                                  */
    int32_t layers;     /* complete layers built there (0: none)               */
} capmesh_layer_result;

/* Where the mesher writes its result. Host-owned; valid for the duration of
 * the mesh() call. [serialized]: the mesher never calls the sink's slots from
 * two threads at once (it serializes them itself when meshing in parallel).
 * Each slot copies what it needs before returning; arrays are borrowed. A slot
 * that returns anything but CAPMESH_OK (e.g. out of memory, cancelled) makes
 * the mesher stop and return that status. Nodes are emitted before any
 * triangle or segment that references them. */
typedef struct capmesh_mesh_sink {
    uint32_t struct_size;
    void* sink_data;  /* opaque to the mesher */
    capmesh_status (*add_nodes)(void* sink_data, const capmesh_node* nodes, size_t count);
    capmesh_status (*add_triangles)(void* sink_data, const capmesh_triangle* triangles, size_t count);
    capmesh_status (*add_segments)(void* sink_data, const capmesh_segment* segments, size_t count);
    /* Optional: the mesher checks CAPMESH_HAS_SLOT and non-NULL before calling.
     * The target element size (model units) the mesher aimed at at each node,
     * for quality reports that measure edges against the size field. */
    capmesh_status (*add_node_sizes)(void* sink_data, const int64_t* ids, const double* sizes, size_t count);
    /* Optional, as above: one record per face of the request, emitted last. */
    capmesh_status (*add_face_results)(void* sink_data, const capmesh_face_result* results, size_t count);
    /* Optional, as above: one record per singular place where the mesher
     * could build layers (with 0 where it built none), emitted last. */
    capmesh_status (*add_layer_results)(void* sink_data, const capmesh_layer_result* results, size_t count);
    /* Optional, as above: how many more records of each kind the mesher is
     * about to emit (0 for a kind it is not about to emit), called before
     * emitting them, as often as it likes. A hint for the host to allocate
     * once; the mesher may emit more or fewer. On a mesh of 10^6 triangles,
     * arrays grown piece by piece cost the host a third more memory at its
     * peak. */
    capmesh_status (*reserve)(void* sink_data, size_t nodes, size_t triangles, size_t segments);
} capmesh_mesh_sink;

/* Everything a mesher needs for one job. Host-owned, borrowed for the call. */
typedef struct capmesh_mesh_request {
    uint32_t struct_size;
    const capmesh_kernel* kernel; /* the kernel that loaded `model`                        */
    const capmesh_model* model;   /* only [model-query] slots may be called on it          */
    const char* parameters_json;  /* a JSON object valid against parameter_schema()        */
    const capmesh_host* host;     /* job-scoped: log, progress, cancellation               */
    int32_t threads;              /* threads the mesher may use, >= 1                      */
    const int32_t* faces;         /* the faces to mesh, or NULL for all faces              */
    size_t face_count;            /* length of `faces`                                     */

    /* --- ABI 1.1 --- */

    /* The sizes the job asks for, the same block for every mesher, as a JSON
     * object (borrowed; NULL or "" from a 1.0 host: the mesher's defaults):
     *   "global": the target size; absent: 1/50 of the model's bounding-box diagonal
     *   "min", "max": the sizes no element goes under or over
     *   "gradation": > 1, how fast sizes may grow away from small features
     *   "faces", "edges": {"INDEX": size} overrides
     *   "curvature": {"chordal_tolerance": d, "max_angle_deg": a}
     *   "boxes": [{"min": [x,y,z], "max": [x,y,z], "size": h}]
     * A mesher honours the keys its sizes_honoured() lists; the host tells the
     * user about the others. Parameters of the mesher's own, in
     * parameters_json, are its business. */
    const char* sizes_json;
} capmesh_mesh_request;

typedef struct capmesh_mesher capmesh_mesher;

struct capmesh_mesher {
    uint32_t struct_size; /* sizeof(capmesh_mesher) as the plugin knows it */

    /* --- ABI 1.0 --- */

    /* [any-thread] The JSON Schema (draft 2020-12) of the parameters this
     * mesher accepts, as text. Static and plugin-owned. Required. */
    const char* (*parameter_schema)(void);

    /* [any-thread] Mesh the request's faces and emit nodes, triangles and
     * segments into `sink`. Several calls may run concurrently on different
     * requests. Returns CAPMESH_OK; CAPMESH_DEGRADED when a mesh was emitted
     * with lower quality than asked for, or with some faces missing; a failure
     * status otherwise. `message` (host-owned, `message_capacity` bytes)
     * receives a NUL-terminated summary or the reason for failure. Required. */
    capmesh_status (*mesh)(const capmesh_mesh_request* request, const capmesh_mesh_sink* sink,
                           char* message, size_t message_capacity);

    /* [any-thread] An extension table by id, or NULL. Static and plugin-owned.
     * Required (may always return NULL). */
    const void* (*get_extension)(const char* extension_id);

    /* --- ABI 1.1 --- */

    /* [any-thread] The keys of the request's sizes block this mesher honours,
     * as a JSON array of strings ("global", "min", ...). Static and
     * plugin-owned. Optional: NULL (or a 1.0 mesher) honours none. */
    const char* (*sizes_honoured)(void);
};

/* The frozen ABI 1.0 sizes: the smallest struct_size a host accepts. */
#define CAPMESH_MESHER_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_mesher, get_extension)
#define CAPMESH_MESH_SINK_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_mesh_sink, reserve)
#define CAPMESH_MESH_REQUEST_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_mesh_request, face_count)

#ifdef __cplusplus
}
#endif

#endif /* CAPMESH_MESHER_H */
