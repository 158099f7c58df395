// Fuzz target: the whole meshing path on random NURBS patches. A random
// control net (degrees 2 and 3, up to 6 x 6 poles, optional weights) over the
// unit square, with its first and/or last row sometimes collapsed to a point
// (the paper's singular patches), is written as a model, loaded through the
// NURBS kernel plugin and meshed by the afront plugin at a random size. The
// mesher may fail the face with a reason, but what it emits must be a valid
// mesh: no inverted triangle, no crack, no non-manifold or flipped edge.
#include "fuzz_input.h"
#include "fuzz_registry.h"
#include "mesh_data.h"
#include "mesh_quality.h"
#include "model_builder.h"
#include "model_io.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

using namespace capmesh::nurbs;

namespace {

[[noreturn]] void fail(const std::string& model, const std::string& what) {
    std::fprintf(stderr, "%s\nmodel: %s\n", what.c_str(), model.c_str());
    std::abort();
}

// The patch the bytes describe, or nothing when the builder rejects it.
bool random_patch(capmesh::fuzz::FuzzInput& in, std::string& text) {
    // Degree 1 would put C0 creases inside the face (along its inner knot
    // lines), which CAD faces do not have and the mesher does not follow.
    const int pu = in.in_range(2, 3), pv = in.in_range(2, 3);
    const int nu = in.in_range(pu + 1, std::max(pu + 1, 6)), nv = in.in_range(pv + 1, std::max(pv + 1, 6));
    const bool collapse_first = in.flag(), collapse_last = in.flag(), rational = in.flag();
    std::vector<Vec3> poles(static_cast<size_t>(nu * nv));
    std::vector<double> weights;
    // A jittered grid: the jitter stays under half a spacing, so the patch
    // is regular except where a row is collapsed on purpose.
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double x = double(i) / (nu - 1) + in.real(-0.4, 0.4) / (nu - 1);
            const double y = double(j) / (nv - 1) + in.real(-0.4, 0.4) / (nv - 1);
            poles[static_cast<size_t>(i * nv + j)] = {x, y, in.real(-0.3, 0.3)};
        }
    for (int row : {0, nu - 1}) {
        if ((row == 0 && !collapse_first) || (row == nu - 1 && !collapse_last)) continue;
        Vec3 apex{0, 0, 0};
        for (int j = 0; j < nv; ++j)
            for (int c = 0; c < 3; ++c) apex[c] += poles[static_cast<size_t>(row * nv + j)][c] / nv;
        for (int j = 0; j < nv; ++j) poles[static_cast<size_t>(row * nv + j)] = apex;
    }
    if (rational)
        for (int k = 0; k < nu * nv; ++k) weights.push_back(in.real(0.5, 2.0));
    try {
        NurbsSurface s(clamped_uniform(pu, nu), clamped_uniform(pv, nv), poles, weights);
        if (s.validate()) return false;
        ModelBuilder b;
        b.patch_face(s, 1, "patch");
        text = write_model(b.finish()).dump();
        return true;
    } catch (const std::exception&) {
        return false;  // e.g. both rows collapsed onto one point
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    capmesh::fuzz::FuzzInput in(data, size);
    std::string text;
    if (!random_patch(in, text)) return 0;
    // From 4 to 24 sizes across the patch: coarse ones leave triangles
    // large against the surface's curvature next to the collapsed row.
    const int divisions = in.in_range(4, 24);
    auto& reg = capmesh::fuzz::registry();
    const auto* nurbs = reg.find("nurbs", CAPMESH_PLUGIN_KERNEL);
    const auto* afront = reg.find("afront", CAPMESH_PLUGIN_MESHER);
    if (!nurbs || !afront) fail("", "the nurbs and afront plugins are not in " CAPMESH_FUZZ_PLUGIN_DIR);
    capmesh_model* model = nullptr;
    if (nurbs->kernel->load_memory(text.data(), text.size(), "patch.json", nullptr, &model) != CAPMESH_OK) {
        // The builder made it, so the kernel must read it.
        fail(text, std::string("the kernel rejects a built patch: ") + nurbs->kernel->last_error());
    }
    capmesh_model_info info{};
    info.struct_size = sizeof info;
    nurbs->kernel->model_info(model, &info);
    const double diag = std::sqrt(std::pow(info.bbox[3] - info.bbox[0], 2) + std::pow(info.bbox[4] - info.bbox[1], 2) +
                                  std::pow(info.bbox[5] - info.bbox[2], 2));
    const double h = diag / divisions;
    const std::string params = nlohmann::json{{"size", h}}.dump();
    capmesh::host::MeshData mesh;
    capmesh::host::MeshReceiver receiver(mesh);
    const capmesh_mesh_sink sink = receiver.sink();
    capmesh_mesh_request request{};
    request.struct_size = sizeof request;
    request.kernel = nurbs->kernel;
    request.model = model;
    request.parameters_json = params.c_str();
    request.threads = 1;
    char message[512] = "";
    const capmesh_status status = afront->mesher->mesh(&request, &sink, message, sizeof message);
    if (CAPMESH_SUCCEEDED(status) && !mesh.triangles.empty()) {
        const auto q = capmesh::host::measure(mesh, capmesh::KernelView(*nurbs->kernel, model), h, h / 100);
        const auto& j = q.judged;
        const size_t nonmanifold = j.nonmanifold_edges - j.nonmanifold_in_model;
        if (q.inverted || j.cracks || nonmanifold || j.orientation_conflicts || j.self_intersections) {
            char what[320];
            std::snprintf(what, sizeof what,
                          "invalid mesh at h = %g: %zu inverted, %zu cracks, %zu non-manifold, %zu flipped, %zu crossing (%zu triangles)",
                          h, q.inverted, j.cracks, nonmanifold, j.orientation_conflicts, j.self_intersections, q.triangles);
            fail(text, what);
        }
    }
    nurbs->kernel->release_model(model);
    return 0;
}
