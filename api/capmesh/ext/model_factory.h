/*
 * capmesh/ext/model_factory.h: kernel extension "capmesh.kernel.model-factory/1".
 *
 * A kernel that can build parametrised models of its own (analytic
 * primitives) offers them here; `capmesh make-model` uses it. The produced
 * model is text in the kernel's own format, loadable with load_memory.
 */
#ifndef CAPMESH_EXT_MODEL_FACTORY_H
#define CAPMESH_EXT_MODEL_FACTORY_H

#include "capmesh/common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CAPMESH_EXT_MODEL_FACTORY "capmesh.kernel.model-factory/1"

typedef struct capmesh_kernel_model_factory {
    uint32_t struct_size;

    /* --- ABI 1.0 --- */

    /* [any-thread] The catalogue as JSON text: an array of
     * {"kind": "...", "description": "...", "parameters": {"name": default, ...}}.
     * Static and plugin-owned. */
    const char* (*catalog)(void);

    /* [any-thread] Build model `kind` with `params_json` (a JSON object of
     * parameter overrides, borrowed; NULL means defaults). On success *text is
     * the model in the kernel's format: plugin-owned, valid until the next call
     * of make() on the same thread. CAPMESH_BAD_INPUT for an unknown kind or
     * parameter, with the kernel's last_error() saying which. */
    capmesh_status (*make)(const char* kind, const char* params_json, const char** text, size_t* size);
} capmesh_kernel_model_factory;

#define CAPMESH_MODEL_FACTORY_SIZE_1_0 CAPMESH_SIZE_THROUGH(capmesh_kernel_model_factory, make)

#ifdef __cplusplus
}
#endif

#endif /* CAPMESH_EXT_MODEL_FACTORY_H */
