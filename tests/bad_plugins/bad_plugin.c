/*
 * One plugin source, compiled once per defect (-DDEFECT_...), for the tests
 * that prove the host rejects bad plugins with a clear reason and keeps going.
 * Without a defect macro it is a valid (if useless) kernel plugin.
 */
#include <capmesh/capmesh.h>

#include <stdio.h>
#include <string.h>

#ifndef PLUGIN_ID
#define PLUGIN_ID "org.capmesh.test.bad"
#endif
#ifndef PLUGIN_NAME
#define PLUGIN_NAME "bad"
#endif

#ifdef DEFECT_NO_ENTRY
/* A shared library that exports something, but not the capmesh entry point. */
CAPMESH_EXPORT int not_a_capmesh_plugin(void) { return 42; }
#else

static capmesh_status unsupported(void) { return CAPMESH_UNSUPPORTED; }
typedef capmesh_status (*any_fn)(void);

static const char* last_error(void) { return "unsupported"; }
static void release_model(capmesh_model* m) { (void)m; }
static const void* no_extension(const char* id) {
    (void)id;
    return NULL;
}

/* The slots' signatures differ; the host only checks that they are set, and
 * these tests never call them, so one stub cast to each type is enough. */
#define STUB(type) ((type)(void (*)(void))unsupported)

static const char* const k_extensions[] = {"bad", NULL};

static const capmesh_kernel k_kernel = {
    .struct_size = sizeof(capmesh_kernel),
    .thread_safety = CAPMESH_THREAD_SERIAL,
    .file_extensions = k_extensions,
    .load_file = STUB(capmesh_status(*)(const char*, const char*, capmesh_model**)),
    .release_model = release_model,
    .last_error = last_error,
    .count = STUB(capmesh_status(*)(const capmesh_model*, capmesh_kind, int32_t*)),
    .adjacent = STUB(capmesh_status(*)(const capmesh_model*, capmesh_entity, capmesh_kind, int32_t*, size_t, size_t*)),
    .model_info = STUB(capmesh_status(*)(const capmesh_model*, capmesh_model_info*)),
    .face_info = STUB(capmesh_status(*)(const capmesh_model*, int32_t, capmesh_face_info*)),
    .edge_info = STUB(capmesh_status(*)(const capmesh_model*, int32_t, capmesh_edge_info*)),
    .coedge_info = STUB(capmesh_status(*)(const capmesh_model*, int32_t, capmesh_coedge_info*)),
    .eval_vertex = STUB(capmesh_status(*)(const capmesh_model*, int32_t, double*)),
    .eval_edge = STUB(capmesh_status(*)(const capmesh_model*, int32_t, double, int32_t, capmesh_curve_eval*)),
#ifndef DEFECT_NULL_KERNEL_SLOT
    .eval_face = STUB(capmesh_status(*)(const capmesh_model*, int32_t, const double*, int32_t, capmesh_surface_eval*)),
#endif
    .eval_pcurve = STUB(capmesh_status(*)(const capmesh_model*, int32_t, double, int32_t, capmesh_pcurve_eval*)),
    .face_normal = STUB(capmesh_status(*)(const capmesh_model*, int32_t, const double*, double*)),
    .project_face = STUB(capmesh_status(*)(const capmesh_model*, int32_t, const double*, const double*, capmesh_face_projection*)),
    .project_edge = STUB(capmesh_status(*)(const capmesh_model*, int32_t, const double*, const double*, double*, double*, double*)),
    .bounding_box = STUB(capmesh_status(*)(const capmesh_model*, capmesh_entity, double*)),
    .tolerance = STUB(capmesh_status(*)(const capmesh_model*, capmesh_entity, double*)),
    .get_extension = no_extension,
};

#ifdef DEFECT_SCHEMA_KEYWORD
/* A mesher whose parameter schema uses a keyword the host does not check. */
static const char* schema(void) {
    return "{\"type\": \"object\", \"properties\": {\"mode\": {\"type\": \"string\"}},"
           " \"if\": {\"properties\": {\"mode\": {\"const\": \"fine\"}}}, \"then\": {\"required\": [\"size\"]}}";
}
static const capmesh_mesher k_mesher = {
    .struct_size = sizeof(capmesh_mesher),
    .parameter_schema = schema,
    .mesh = STUB(capmesh_status(*)(const capmesh_mesh_request*, const capmesh_mesh_sink*, char*, size_t)),
    .get_extension = no_extension,
};
#endif

static capmesh_status init(const capmesh_host* host, char* error, size_t capacity) {
    (void)host;
#ifdef DEFECT_INIT_FAILS
    snprintf(error, capacity, "license server unreachable");
    return CAPMESH_FAILURE;
#else
    (void)error;
    (void)capacity;
    return CAPMESH_OK;
#endif
}

static void deinit(void) {}

static const void* get_interface(const char* id) {
#ifdef DEFECT_SCHEMA_KEYWORD
    return strcmp(id, CAPMESH_MESHER_INTERFACE) == 0 ? (const void*)&k_mesher : NULL;
#else
    return strcmp(id, CAPMESH_KERNEL_INTERFACE) == 0 ? &k_kernel : NULL;
#endif
}

static const capmesh_plugin_descriptor k_descriptor = {
    .struct_size = sizeof(capmesh_plugin_descriptor),
#ifdef DEFECT_NULL_DESCRIPTOR_FIELD
    .id = NULL,
#else
    .id = PLUGIN_ID,
#endif
    .name = PLUGIN_NAME,
    .version = "0.0.1",
    .description = "a test plugin with a deliberate defect",
#ifdef DEFECT_SCHEMA_KEYWORD
    .kind = CAPMESH_PLUGIN_MESHER,
    .capabilities = CAPMESH_CAP_MESHER_SURFACE,
#else
    .kind = CAPMESH_PLUGIN_KERNEL,
    .capabilities = CAPMESH_CAP_KERNEL_LOAD_FILE,
#endif
};

static const capmesh_plugin k_plugin = {
    .struct_size = sizeof(capmesh_plugin),
#ifdef DEFECT_FUTURE_ABI
    .abi = {CAPMESH_ABI_MAJOR + 98, 0},
#else
    .abi = {CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR},
#endif
    .descriptor = &k_descriptor,
    .init = init,
#ifdef DEFECT_NULL_PLUGIN_SLOT
    .deinit = NULL,
#else
    .deinit = deinit,
#endif
    .get_interface = get_interface,
};

CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi) {
    (void)host_abi;
    return &k_plugin;
}
#endif
