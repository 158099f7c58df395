/* Compiled as C11, C++17 and C++20 with -pedantic -Werror by the abi_headers_* tests:
 * every public header must stay valid in all three. */
#include <capmesh/capmesh.h>

/* Use each type once so that a broken declaration cannot hide. */
static const capmesh_plugin* entry_type_check(const capmesh_abi_version* v) { return capmesh_plugin_entry(v); }

int main(void) {
    capmesh_entity e = {CAPMESH_FACE, 0};
    capmesh_surface_eval s;
    capmesh_face_info info;
    capmesh_singularity sing;
    capmesh_mesh_request request;
    capmesh_mesh_sink sink;
    capmesh_entry_fn fn = entry_type_check;
    info.struct_size = (uint32_t)sizeof info;
    s.p[0] = 0.0;
    sing.kind = CAPMESH_SING_COLLAPSED_SIDE;
    request.struct_size = (uint32_t)sizeof request;
    sink.struct_size = (uint32_t)sizeof sink;
    (void)fn;
    return (e.kind == CAPMESH_FACE && CAPMESH_HAS_SLOT(&info, capmesh_face_info, tolerance) &&
            CAPMESH_SUCCEEDED(CAPMESH_DEGRADED) && s.p[0] == 0.0 && sing.kind == 1 &&
            request.struct_size > 0 && sink.struct_size > 0)
               ? 0
               : 1;
}
