/* The ABI 1.0 size of every table and struct, as literals: appending a slot
 * to a header must leave these untouched, and a change to a published struct
 * fails here. Compiled as C11 and C++20 by the abi_frozen_sizes_* tests. The
 * literals are those of the LP64 data model (64-bit Linux, macOS). */
#include <capmesh/capmesh.h>

#ifdef __cplusplus
#define FROZEN(expr, value) static_assert((expr) == (value), #expr " is frozen at " #value)
#else
#define FROZEN(expr, value) _Static_assert((expr) == (value), #expr " is frozen at " #value)
#endif

#if defined(__LP64__) || defined(_LP64)
FROZEN(CAPMESH_PLUGIN_SIZE_1_0, 48);
FROZEN(CAPMESH_PLUGIN_DESCRIPTOR_SIZE_1_0, 56);
FROZEN(CAPMESH_HOST_SIZE_1_0, 64);
FROZEN(CAPMESH_KERNEL_SIZE_1_0, 200);
FROZEN(CAPMESH_MODEL_INFO_SIZE_1_0, 80);
FROZEN(CAPMESH_FACE_INFO_SIZE_1_0, 80);
FROZEN(CAPMESH_EDGE_INFO_SIZE_1_0, 48);
FROZEN(CAPMESH_COEDGE_INFO_SIZE_1_0, 24);
FROZEN(CAPMESH_MESHER_SIZE_1_0, 32);
FROZEN(CAPMESH_MESH_SINK_SIZE_1_0, 72);
FROZEN(CAPMESH_MESH_REQUEST_SIZE_1_0, 64);
FROZEN(CAPMESH_SINGULARITIES_SIZE_1_0, 16);
FROZEN(CAPMESH_MODEL_FACTORY_SIZE_1_0, 24);
FROZEN(CAPMESH_LOCAL_PROJECTION_SIZE_1_0, 16);
/* The records passed in arrays have no struct_size: their whole size is frozen. */
FROZEN(sizeof(capmesh_surface_eval), 144);
FROZEN(sizeof(capmesh_curve_eval), 72);
FROZEN(sizeof(capmesh_pcurve_eval), 48);
FROZEN(sizeof(capmesh_entity), 8);
FROZEN(sizeof(capmesh_face_projection), 48);
FROZEN(sizeof(capmesh_curvature), 64);
FROZEN(sizeof(capmesh_singularity), 72);
FROZEN(sizeof(capmesh_node), 56);
FROZEN(sizeof(capmesh_triangle), 32);
FROZEN(sizeof(capmesh_segment), 24);
FROZEN(sizeof(capmesh_face_result), 280);
FROZEN(sizeof(capmesh_layer_result), 56);
#endif

/* Every slot a 1.0 table has stays where 1.0 put it (a few witnesses: the first
 * and last slot of each table). */
#if defined(__LP64__) || defined(_LP64)
FROZEN(offsetof(capmesh_kernel, load_file), 16);
FROZEN(offsetof(capmesh_mesher, parameter_schema), 8);
FROZEN(offsetof(capmesh_plugin, init), 24);
#endif

int main(void) { return 0; }
