// The NURBS kernel's C tables, for linking it statically (as SQLite links an
// extension into an application): the plugin's entry point returns the first;
// unit tests call the second's slots without a registry or dlopen.
#pragma once

#include <capmesh/capmesh.h>

namespace capmesh::nurbs {

// Static, kernel-owned, valid for the life of the program.
const capmesh_plugin* nurbs_plugin();
const capmesh_kernel* nurbs_kernel();

}  // namespace capmesh::nurbs
