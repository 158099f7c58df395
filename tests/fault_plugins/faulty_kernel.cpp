// A kernel plugin that breaks one face on purpose, for the partial-failure
// and fault-isolation tests. It wraps the real NURBS kernel plugin (loaded
// with dlopen from NURBS_PLUGIN_PATH) and reads `.faulty` files, which are
// NURBS model files. Its own kernel options pick the fault; the rest are
// passed to the NURBS kernel:
//   {"fail_face": 2}   every evaluation on face 2 returns CAPMESH_FAILURE
//   {"crash_face": 2}  the first evaluation on face 2 raises SIGSEGV
// Without either it behaves exactly like the NURBS kernel.
#include <capmesh/capmesh.h>

#include <nlohmann/json.hpp>

#include <dlfcn.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

struct FaultyModel {
    capmesh_model* inner = nullptr;
    int fail_face = -1;
    int crash_face = -1;
};

const capmesh_kernel* g_inner = nullptr;
thread_local std::string g_error;

const FaultyModel& un(const capmesh_model* m) { return *reinterpret_cast<const FaultyModel*>(m); }
const capmesh_model* in(const capmesh_model* m) { return un(m).inner; }

// CAPMESH_OK when the face may be evaluated; otherwise the fault.
capmesh_status fault(const capmesh_model* m, int32_t face) {
    const FaultyModel& f = un(m);
    if (face == f.crash_face) std::raise(SIGSEGV);
    if (face == f.fail_face) {
        g_error = "face " + std::to_string(face) + " is broken on purpose (fail_face)";
        return CAPMESH_FAILURE;
    }
    return CAPMESH_OK;
}

capmesh_status faulty_load_file(const char* path, const char* options, capmesh_model** out) {
    if (!g_inner) {
        g_error = "the NURBS kernel plugin could not be loaded from " NURBS_PLUGIN_PATH;
        return CAPMESH_FAILURE;
    }
    auto model = new FaultyModel;
    nlohmann::json rest = nlohmann::json::object();
    if (options && *options) {
        const auto opts = nlohmann::json::parse(options, nullptr, false);
        if (!opts.is_object()) {
            delete model;
            g_error = "kernel options are not a JSON object";
            return CAPMESH_BAD_INPUT;
        }
        for (const auto& [key, value] : opts.items()) {
            if (key == "fail_face" && value.is_number_integer()) model->fail_face = value.get<int>();
            else if (key == "crash_face" && value.is_number_integer()) model->crash_face = value.get<int>();
            else rest[key] = value;
        }
    }
    const std::string rest_text = rest.empty() ? "" : rest.dump();
    const capmesh_status s = g_inner->load_file(path, rest_text.c_str(), &model->inner);
    if (s != CAPMESH_OK) {
        g_error = g_inner->last_error();
        delete model;
        return s;
    }
    *out = reinterpret_cast<capmesh_model*>(model);
    return CAPMESH_OK;
}

void faulty_release(capmesh_model* m) {
    if (!m) return;
    auto* f = reinterpret_cast<FaultyModel*>(m);
    g_inner->release_model(f->inner);
    delete f;
}

const char* faulty_last_error() { return g_error.empty() ? g_inner->last_error() : g_error.c_str(); }

// Each query clears our own error so last_error() reports the inner one.
#define FORWARD(call)      \
    do {                   \
        g_error.clear();   \
        return g_inner->call; \
    } while (0)

capmesh_status faulty_count(const capmesh_model* m, capmesh_kind kind, int32_t* out) { FORWARD(count(in(m), kind, out)); }
capmesh_status faulty_adjacent(const capmesh_model* m, capmesh_entity e, capmesh_kind kind, int32_t* out, size_t cap,
                               size_t* n) {
    FORWARD(adjacent(in(m), e, kind, out, cap, n));
}
capmesh_status faulty_model_info(const capmesh_model* m, capmesh_model_info* i) { FORWARD(model_info(in(m), i)); }
capmesh_status faulty_face_info(const capmesh_model* m, int32_t f, capmesh_face_info* i) { FORWARD(face_info(in(m), f, i)); }
capmesh_status faulty_edge_info(const capmesh_model* m, int32_t e, capmesh_edge_info* i) { FORWARD(edge_info(in(m), e, i)); }
capmesh_status faulty_coedge_info(const capmesh_model* m, int32_t c, capmesh_coedge_info* i) {
    FORWARD(coedge_info(in(m), c, i));
}
capmesh_status faulty_eval_vertex(const capmesh_model* m, int32_t v, double p[3]) { FORWARD(eval_vertex(in(m), v, p)); }
capmesh_status faulty_eval_edge(const capmesh_model* m, int32_t e, double t, int32_t order, capmesh_curve_eval* out) {
    FORWARD(eval_edge(in(m), e, t, order, out));
}
capmesh_status faulty_eval_face(const capmesh_model* m, int32_t f, const double uv[2], int32_t order,
                                capmesh_surface_eval* out) {
    if (const capmesh_status s = fault(m, f); s != CAPMESH_OK) return s;
    FORWARD(eval_face(in(m), f, uv, order, out));
}
capmesh_status faulty_eval_pcurve(const capmesh_model* m, int32_t c, double t, int32_t order, capmesh_pcurve_eval* out) {
    FORWARD(eval_pcurve(in(m), c, t, order, out));
}
capmesh_status faulty_face_normal(const capmesh_model* m, int32_t f, const double uv[2], double n[3]) {
    if (const capmesh_status s = fault(m, f); s != CAPMESH_OK) return s;
    FORWARD(face_normal(in(m), f, uv, n));
}
capmesh_status faulty_project_face(const capmesh_model* m, int32_t f, const double p[3], const double* seed,
                                   capmesh_face_projection* out) {
    if (const capmesh_status s = fault(m, f); s != CAPMESH_OK) return s;
    FORWARD(project_face(in(m), f, p, seed, out));
}
capmesh_status faulty_project_edge(const capmesh_model* m, int32_t e, const double p[3], const double* seed, double* t,
                                   double* q, double* d) {
    FORWARD(project_edge(in(m), e, p, seed, t, q, d));
}
capmesh_status faulty_face_curvature(const capmesh_model* m, int32_t f, const double uv[2], capmesh_curvature* out) {
    if (const capmesh_status s = fault(m, f); s != CAPMESH_OK) return s;
    FORWARD(face_curvature(in(m), f, uv, out));
}
capmesh_status faulty_edge_curvature(const capmesh_model* m, int32_t e, double t, double* c) {
    FORWARD(edge_curvature(in(m), e, t, c));
}
capmesh_status faulty_bounding_box(const capmesh_model* m, capmesh_entity e, double box[6]) {
    FORWARD(bounding_box(in(m), e, box));
}
capmesh_status faulty_tolerance(const capmesh_model* m, capmesh_entity e, double* out) { FORWARD(tolerance(in(m), e, out)); }
capmesh_status faulty_entity_name(const capmesh_model* m, capmesh_entity e, char* buffer, size_t cap) {
    FORWARD(entity_name(in(m), e, buffer, cap));
}
// No extensions: the NURBS kernel's would be handed our wrapper model.
const void* faulty_get_extension(const char*) { return nullptr; }

const char* const k_extensions[] = {"faulty", nullptr};

capmesh_kernel make_kernel() {
    capmesh_kernel k{};
    k.struct_size = sizeof(capmesh_kernel);
    k.thread_safety = CAPMESH_THREAD_SERIAL;
    k.file_extensions = k_extensions;
    k.load_file = faulty_load_file;
    k.release_model = faulty_release;
    k.last_error = faulty_last_error;
    k.count = faulty_count;
    k.adjacent = faulty_adjacent;
    k.model_info = faulty_model_info;
    k.face_info = faulty_face_info;
    k.edge_info = faulty_edge_info;
    k.coedge_info = faulty_coedge_info;
    k.eval_vertex = faulty_eval_vertex;
    k.eval_edge = faulty_eval_edge;
    k.eval_face = faulty_eval_face;
    k.eval_pcurve = faulty_eval_pcurve;
    k.face_normal = faulty_face_normal;
    k.project_face = faulty_project_face;
    k.project_edge = faulty_project_edge;
    k.face_curvature = faulty_face_curvature;
    k.edge_curvature = faulty_edge_curvature;
    k.bounding_box = faulty_bounding_box;
    k.tolerance = faulty_tolerance;
    k.entity_name = faulty_entity_name;
    k.get_extension = faulty_get_extension;
    return k;
}

const capmesh_kernel k_kernel = make_kernel();
void* g_library = nullptr;

capmesh_status faulty_init(const capmesh_host*, char* error, size_t capacity) {
    g_library = dlopen(NURBS_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
    auto entry = g_library ? reinterpret_cast<capmesh_entry_fn>(dlsym(g_library, CAPMESH_ENTRY_SYMBOL)) : nullptr;
    const capmesh_abi_version abi{CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR};
    const capmesh_plugin* plugin = entry ? entry(&abi) : nullptr;
    if (plugin) {
        char inner_error[256] = "";
        if (plugin->init(nullptr, inner_error, sizeof inner_error) == CAPMESH_OK)
            g_inner = static_cast<const capmesh_kernel*>(plugin->get_interface(CAPMESH_KERNEL_INTERFACE));
    }
    if (!g_inner) {
        std::snprintf(error, capacity, "cannot load the NURBS kernel from %s", NURBS_PLUGIN_PATH);
        return CAPMESH_FAILURE;
    }
    return CAPMESH_OK;
}
void faulty_deinit() {}
const void* faulty_get_interface(const char* id) {
    return id && std::strcmp(id, CAPMESH_KERNEL_INTERFACE) == 0 ? &k_kernel : nullptr;
}

const capmesh_plugin_descriptor k_descriptor = {
    sizeof(capmesh_plugin_descriptor), "org.capmesh.test.faulty", "faulty", "0.1.0",
    "Test kernel: the NURBS kernel with one face broken on purpose", CAPMESH_PLUGIN_KERNEL,
    CAPMESH_CAP_KERNEL_LOAD_FILE | CAPMESH_CAP_KERNEL_SEEDED_PROJECT | CAPMESH_CAP_KERNEL_CURVATURE,
};

const capmesh_plugin k_plugin = {
    sizeof(capmesh_plugin), {CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR}, &k_descriptor, faulty_init, faulty_deinit,
    faulty_get_interface,
};

}  // namespace

extern "C" CAPMESH_EXPORT const capmesh_plugin* capmesh_plugin_entry(const capmesh_abi_version* host_abi) {
    return host_abi && host_abi->major == CAPMESH_ABI_MAJOR ? &k_plugin : nullptr;
}
