#include "picture_uv_command.h"
#include "mesher_param.h"

#include "atomic_file.h"
#include "exit_codes.h"
#include "geom/kernel_view.h"
#include "mesh_data.h"
#include "model_loader.h"
#include "picture.h"
#include "geom/quality.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

namespace capmesh::host {

int run_picture_uv(const PluginRegistry& registry, const PictureUvOptions& o, const capmesh_host* host) {
    namespace fs = std::filesystem;
    if (fs::path(o.output).extension() != ".svg") {
        std::cerr << "capmesh: picture-uv: " << o.output << ": the parametric picture is written as .svg\n";
        return kExitBadInput;
    }
    if (!o.window.empty() && (o.window.size() != 4 || !(o.window[0] < o.window[1]) || !(o.window[2] < o.window[3]))) {
        std::cerr << "capmesh: picture-uv: --window: expected U0,U1,V0,V1 with U0 < U1 and V0 < V1\n";
        return kExitBadInput;
    }
    const LoadedPlugin* mesher = registry.find(o.mesher, CAPMESH_PLUGIN_MESHER);
    if (!mesher) {
        std::cerr << "capmesh: picture-uv: no mesher plugin '" << o.mesher << "' is loaded (see capmesh plugins)\n";
        return kExitPluginError;
    }
    std::unique_ptr<LoadedModel> model;
    try {
        model = load_model(registry, o.model, o.kernel, o.kernel_options);
    } catch (const LoadError& e) {
        std::cerr << "capmesh: " << e.what() << "\n";
        return e.exit_code;
    }
    const capmesh::KernelView view(model->k(), model->model());
    if (o.face < 0 || o.face >= view.count(CAPMESH_FACE)) {
        std::cerr << "capmesh: picture-uv: " << o.model << ": --face " << o.face << ": the model has faces 0 to "
                  << view.count(CAPMESH_FACE) - 1 << "\n";
        return kExitBadInput;
    }
    nlohmann::json params = nlohmann::json::object();
    for (const std::string& kv : o.params)
        if (const auto wrong = set_mesher_param(params, kv)) {
            std::cerr << "capmesh: picture-uv: --param " << kv << ": " << *wrong << "\n";
            return kExitBadInput;
        }
    nlohmann::json sizes = nlohmann::json::object();
    if (o.size > 0) sizes["global"] = o.size;
    const std::string text = params.dump(), sizes_text = sizes.dump();
    MeshData data;
    MeshReceiver receiver(data);
    const capmesh_mesh_sink sink = receiver.sink();
    const int32_t faces[1] = {o.face};
    capmesh_mesh_request request{};
    request.struct_size = sizeof request;
    request.kernel = &model->k();
    request.model = model->model();
    request.parameters_json = text.c_str();
    request.host = host;
    request.threads = 1;
    request.faces = faces;
    request.face_count = 1;
    request.sizes_json = sizes_text.c_str();
    char message[1024] = "";
    const capmesh_status status = mesher->mesher->mesh(&request, &sink, message, sizeof message);
    if (!CAPMESH_SUCCEEDED(status)) {
        std::cerr << "capmesh: picture-uv: " << o.model << ": " << message << "\n";
        return status == CAPMESH_BAD_INPUT ? kExitBadInput : kExitMeshingFailed;
    }
    // Parameters of each triangle's corners: face nodes carry theirs; nodes
    // on edges and vertices are projected, seeded by a face node of the same
    // triangle, and unwrapped to the seed's period (a seam node has two uvs).
    const auto info = view.face(o.face);
    std::vector<std::array<double, 6>> tris;
    std::vector<double> gammas;
    for (const auto& t : data.triangles) {
        if (t.face != o.face) continue;
        const double* seed = nullptr;
        for (int c = 0; c < 3; ++c) {
            const auto& n = data.nodes[static_cast<size_t>(t.nodes[c])];
            if (n.dim == CAPMESH_FACE && n.entity == o.face) seed = n.param;
        }
        std::array<double, 6> uv{};
        bool projected = true;
        double reference[2] = {0, 0};
        bool have_reference = seed != nullptr;
        if (seed) reference[0] = seed[0], reference[1] = seed[1];
        for (int c = 0; c < 3; ++c) {
            const auto& n = data.nodes[static_cast<size_t>(t.nodes[c])];
            double p[2] = {n.param[0], n.param[1]};
            if (!(n.dim == CAPMESH_FACE && n.entity == o.face)) {
                capmesh_face_projection pr{};
                // A node the kernel cannot place on the face leaves its triangle out of the picture.
                projected = projected && CAPMESH_SUCCEEDED(model->k().project_face(model->model(), o.face, n.p,
                                                                                   have_reference ? reference : nullptr, &pr));
                p[0] = pr.uv[0], p[1] = pr.uv[1];
            }
            if (have_reference) {
                if (info.periodic_u && info.period_u > 0) p[0] += info.period_u * std::round((reference[0] - p[0]) / info.period_u);
                if (info.periodic_v && info.period_v > 0) p[1] += info.period_v * std::round((reference[1] - p[1]) / info.period_v);
            } else {
                reference[0] = p[0], reference[1] = p[1];
                have_reference = true;
            }
            uv[static_cast<size_t>(2 * c)] = p[0];
            uv[static_cast<size_t>(2 * c + 1)] = p[1];
        }
        if (!projected) continue;
        tris.push_back(uv);
        geom::P3 q[3];
        for (int c = 0; c < 3; ++c) {
            const auto& x = data.nodes[static_cast<size_t>(t.nodes[c])].p;
            q[c] = {x[0], x[1], x[2]};
        }
        gammas.push_back(geom::gamma_quality(q[0], q[1], q[2]));
    }
    const std::string title = o.model + ", face " + std::to_string(o.face) + ": " + std::to_string(tris.size()) +
                              " triangles in the parametric plane";
    UvWindow window{};
    if (!o.window.empty()) {
        window = {o.window[0], o.window[1], o.window[2], o.window[3]};
        size_t shown = 0;
        for (const auto& t : tris)
            for (int c = 0; c < 3; ++c)
                if (t[2 * c] >= window[0] && t[2 * c] <= window[1] && t[2 * c + 1] >= window[2] && t[2 * c + 1] <= window[3]) {
                    ++shown;
                    break;
                }
        if (shown == 0) {
            std::cerr << "capmesh: picture-uv: " << o.output << ": --window: no triangle of face " << o.face
                      << " has a vertex in it\n";
            return kExitBadInput;
        }
    }
    try {
        write_file_atomically(o.output, render_uv_svg(tris, gammas, title, {}, o.window.empty() ? nullptr : &window));
    } catch (const std::exception& e) {
        std::cerr << "capmesh: picture-uv: " << e.what() << "\n";
        return kExitBadInput;
    }
    std::printf("%s: face %d, %zu triangles\n", o.output.c_str(), o.face, tris.size());
    return kExitOk;
}

}  // namespace capmesh::host
