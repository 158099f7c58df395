/*
 * capmesh/plugin.h: the one exported entry point of every plugin.
 *
 * A plugin is a shared library that exports exactly one symbol,
 * CAPMESH_ENTRY_SYMBOL, a function of type capmesh_entry_fn. The host calls
 * it with the ABI version it speaks (Vulkan-loader style); the plugin answers
 * with its capmesh_plugin table, or NULL if it cannot serve that host. The host
 * then checks the table's ABI major, calls init(), and fetches interfaces by id
 * (CLAP style), so new interfaces never change this table.
 *
 *   CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi)
 *   {
 *       return host_abi->major == CAPMESH_ABI_MAJOR ? &my_plugin : NULL;
 *   }
 */
#ifndef CAPMESH_PLUGIN_H
#define CAPMESH_PLUGIN_H

#include "capmesh/common.h"
#include "capmesh/host.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CAPMESH_ENTRY_SYMBOL "capmesh_plugin_entry"

/* Capability bits of a kernel plugin (descriptor.capabilities). A bit says
 * that the matching optional slot is implemented and meaningful. */
#define CAPMESH_CAP_KERNEL_LOAD_FILE      (UINT64_C(1) << 0)  /* load_file                          */
#define CAPMESH_CAP_KERNEL_LOAD_MEMORY    (UINT64_C(1) << 1)  /* load_memory                        */
#define CAPMESH_CAP_KERNEL_SECOND_DERIV   (UINT64_C(1) << 2)  /* eval order 2 on faces and edges     */
#define CAPMESH_CAP_KERNEL_SEEDED_PROJECT (UINT64_C(1) << 3)  /* projections use the seed            */
#define CAPMESH_CAP_KERNEL_CURVATURE      (UINT64_C(1) << 4)  /* face_curvature, edge_curvature      */
#define CAPMESH_CAP_KERNEL_SINGULARITIES  (UINT64_C(1) << 5)  /* extension capmesh.kernel.singularities */
#define CAPMESH_CAP_KERNEL_REGIONS        (UINT64_C(1) << 6)  /* models may have shells and regions  */

/* Capability bits of a mesher plugin. */
#define CAPMESH_CAP_MESHER_SURFACE        (UINT64_C(1) << 0)  /* triangulates faces                 */
#define CAPMESH_CAP_MESHER_PARALLEL       (UINT64_C(1) << 1)  /* uses request.threads > 1            */
#define CAPMESH_CAP_MESHER_SINGULARITIES  (UINT64_C(1) << 2)  /* treats parametric singularities     */

/* Static facts about a plugin. Plugin-owned, immutable, valid until the
 * library is unloaded. */
typedef struct capmesh_plugin_descriptor {
    uint32_t struct_size;          /* sizeof(capmesh_plugin_descriptor)            */
    const char* id;                /* reverse-DNS, unique: "org.capmesh.occ"       */
    const char* name;              /* short name for users and job files: "occ"    */
    const char* version;           /* the plugin's own version: "1.2.0"            */
    const char* description;       /* one line; may be NULL                       */
    capmesh_plugin_kind kind;      /* CAPMESH_PLUGIN_KERNEL or CAPMESH_PLUGIN_MESHER */
    uint64_t capabilities;         /* CAPMESH_CAP_* bits of that kind              */
} capmesh_plugin_descriptor;

#define CAPMESH_PLUGIN_DESCRIPTOR_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_plugin_descriptor, capabilities)

typedef struct capmesh_plugin capmesh_plugin;

struct capmesh_plugin {
    uint32_t struct_size;                      /* sizeof(capmesh_plugin)            */
    capmesh_abi_version abi;                   /* the ABI the plugin was built for  */
    const capmesh_plugin_descriptor* descriptor; /* required; plugin-owned          */

    /* --- ABI 1.0 --- */

    /* [main-thread] Called once after loading, before any other slot. `host`
     * stays valid until deinit() returns and may be kept. Returns CAPMESH_OK,
     * or another status after which the host unloads the plugin without
     * calling deinit(); `error` (host-owned, `error_capacity` bytes) then
     * receives a one-line NUL-terminated reason. Required. */
    capmesh_status (*init)(const capmesh_host* host, char* error, size_t error_capacity);

    /* [main-thread] Called once before unloading, after every model and job
     * of this plugin has been released. Required. */
    void (*deinit)(void);

    /* [any-thread, after init] The interface table named `interface_id`
     * (CAPMESH_KERNEL_INTERFACE, CAPMESH_MESHER_INTERFACE, or an extension
     * id), or NULL if the plugin has none. The table is plugin-owned, static
     * and must not be freed. Required. */
    const void* (*get_interface)(const char* interface_id);
};

#define CAPMESH_PLUGIN_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_plugin, get_interface)

/* The type of the exported entry point. [main-thread] May be called more than
 * once; must be cheap and side-effect free. The returned table is static and
 * plugin-owned. `host_abi` is borrowed. */
typedef const capmesh_plugin* (*capmesh_entry_fn)(const capmesh_abi_version* host_abi);

/* Declaration a plugin defines (exactly this name, C linkage). */
CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi);

#ifdef __cplusplus
}
#endif

#endif /* CAPMESH_PLUGIN_H */
