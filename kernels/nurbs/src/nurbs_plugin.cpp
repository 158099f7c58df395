// The NURBS kernel as a plugin (org.capmesh.nurbs): its tables are in
// nurbs_abi.cpp.
#include "nurbs_abi.h"

extern "C" CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi) {
    return host_abi && host_abi->major == CAPMESH_ABI_MAJOR ? capmesh::nurbs::nurbs_plugin() : nullptr;
}
