/*
 * capmesh/common.h: types shared by every capmesh plugin ABI.
 *
 * Rules that hold for every header under api/:
 *  - Plain C11. Every header also compiles as C++17 and C++20 with -pedantic.
 *  - No C++ exception ever crosses the boundary: a plugin written in C++ catches
 *    everything inside each entry point and turns it into a capmesh_status.
 *  - Published structs never change. New slots are appended at the end of a
 *    table, each group marked with the ABI minor version that added it, and
 *    every table and out-struct starts with `struct_size` so that the reader can
 *    tell which slots the writer knew about (CAPMESH_HAS_SLOT).
 *  - Strings handed *into* a plugin are UTF-8, NUL-terminated and only borrowed
 *    for the duration of the call. Strings handed *out* are either static
 *    (lifetime of the loaded library) or written into caller buffers
 *    (`buffer, capacity`), as each slot states.
 */
#ifndef CAPMESH_COMMON_H
#define CAPMESH_COMMON_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The ABI this header describes. The major changes only on a break; the minor
 * grows each time slots are appended. A plugin built against minor m runs on a
 * host of the same major and any minor (the host reads struct_size). */
#define CAPMESH_ABI_MAJOR 1
#define CAPMESH_ABI_MINOR 1

typedef struct capmesh_abi_version {
    uint32_t major;
    uint32_t minor;
} capmesh_abi_version;

/* Graded outcome of every call (after mmg: a degraded result is still a
 * result). The numeric values are part of the ABI. */
typedef int32_t capmesh_status;
enum {
    CAPMESH_OK = 0,          /* done, result fully valid                         */
    CAPMESH_DEGRADED = 1,    /* a valid result of lower quality than asked for    */
    CAPMESH_FAILURE = 2,     /* nothing usable was produced                       */
    CAPMESH_UNSUPPORTED = 3, /* this plugin does not implement the request        */
    CAPMESH_BAD_INPUT = 4,   /* the arguments or the input data are invalid       */
    CAPMESH_CANCELLED = 5    /* stopped because the host asked for cancellation   */
};

/* True for the two statuses whose outputs may be used. */
#define CAPMESH_SUCCEEDED(status) ((status) == CAPMESH_OK || (status) == CAPMESH_DEGRADED)

/* Kinds of topological entity. A kernel numbers the entities of each kind
 * 0..count-1; an index is stable for the life of a loaded model and is the same
 * each time the same file is loaded with the same options. */
typedef int32_t capmesh_kind;
enum {
    CAPMESH_VERTEX = 0,
    CAPMESH_EDGE = 1,
    CAPMESH_FACE = 2,
    CAPMESH_REGION = 3,
    CAPMESH_COEDGE = 4, /* one use of an edge by a loop                       */
    CAPMESH_LOOP = 5,   /* a closed, ordered ring of coedges bounding a face   */
    CAPMESH_SHELL = 6,  /* a connected set of faces                           */
    CAPMESH_MODEL = 7,  /* the whole model; its only index is 0                */
    CAPMESH_KIND_COUNT = 8
};

/* A handle on one topological entity of one model. */
typedef struct capmesh_entity {
    capmesh_kind kind;
    int32_t index;
} capmesh_entity;

/* Kind of plugin, in the descriptor. */
typedef int32_t capmesh_plugin_kind;
enum {
    CAPMESH_PLUGIN_KERNEL = 1, /* exposes CAPMESH_KERNEL_INTERFACE */
    CAPMESH_PLUGIN_MESHER = 2  /* exposes CAPMESH_MESHER_INTERFACE */
};

/* Log levels, shared by host services and plugins. */
typedef int32_t capmesh_log_level;
enum {
    CAPMESH_LOG_TRACE = 0,
    CAPMESH_LOG_DEBUG = 1,
    CAPMESH_LOG_INFO = 2,
    CAPMESH_LOG_WARN = 3,
    CAPMESH_LOG_ERROR = 4
};

/* The size of `type` up to and including `member`: what a table or struct was
 * when `member` was its last slot. Each header defines its tables' frozen ABI
 * 1.0 sizes this way (CAPMESH_KERNEL_SIZE_1_0, ...), and tests/abi checks them
 * against literals, so that appending a slot cannot change them. */
#define CAPMESH_SIZE_THROUGH(type, member) (offsetof(type, member) + sizeof(((type*)0)->member))

/* True when a struct written by the other side, whose first member is
 * `uint32_t struct_size`, is large enough to contain `member`. */
#define CAPMESH_HAS_SLOT(ptr, type, member) ((ptr)->struct_size >= CAPMESH_SIZE_THROUGH(type, member))

/* Symbol visibility for the single exported entry point of a plugin. */
#if defined(_WIN32)
#define CAPMESH_EXPORT __declspec(dllexport)
#elif defined(__GNUC__) || defined(__clang__)
#define CAPMESH_EXPORT __attribute__((visibility("default")))
#else
#define CAPMESH_EXPORT
#endif

#ifdef __cplusplus
}
#endif

#endif /* CAPMESH_COMMON_H */
