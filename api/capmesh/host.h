/*
 * capmesh/host.h: services the host gives to plugins.
 *
 * The host passes one capmesh_host to a plugin's init() (process-wide
 * services, e.g. logging while loading a model), and a job-scoped one with
 * every mesh request (its progress and cancellation belong to that job).
 * The host owns every capmesh_host; a plugin must not free it and must not use
 * the job-scoped one after the call that received it has returned.
 */
#ifndef CAPMESH_HOST_H
#define CAPMESH_HOST_H

#include "capmesh/common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct capmesh_host capmesh_host;

struct capmesh_host {
    uint32_t struct_size;        /* sizeof(capmesh_host) as the host knows it */
    capmesh_abi_version abi;     /* the ABI the host speaks                   */
    const char* host_name;       /* e.g. "capmesh"; static, host-owned        */
    const char* host_version;    /* e.g. "0.1.0"; static, host-owned          */
    void* host_data;             /* opaque to the plugin                      */

    /* --- ABI 1.0 --- */

    /* [any-thread] Emit one log line. `message` is borrowed for the call and
     * must not end with a newline. Never fails. */
    void (*log)(const capmesh_host* host, capmesh_log_level level, const char* message);

    /* [any-thread] Report progress of the current job: `fraction` in [0, 1]
     * (values outside are clamped), `stage` a short borrowed text such as
     * "meshing faces". Cheap; the host throttles display. May be a no-op. */
    void (*progress)(const capmesh_host* host, double fraction, const char* stage);

    /* [any-thread] Non-zero once the user or a limit has asked the current job
     * to stop. A plugin polls it at least every ~50 ms of work and then returns
     * CAPMESH_CANCELLED promptly, leaving no partial output behind. */
    int32_t (*is_cancelled)(const capmesh_host* host);
};

#define CAPMESH_HOST_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_host, is_cancelled)

#ifdef __cplusplus
}
#endif

#endif /* CAPMESH_HOST_H */
