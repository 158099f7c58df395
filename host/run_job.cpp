#include "run_job.h"

#include "kernel_call_counter.h"

#include "atomic_file.h"
#include "exit_codes.h"
#include "isolated_run.h"
#include "json_schema_check.h"
#include "geom/kernel_view.h"
#include "kernel_call_counter.h"
#include "mesh_data.h"
#include "mesh_quality.h"
#include "model_loader.h"
#include "picture.h"
#include "report.h"
#include "run_outcome.h"
#include "singular_quality.h"
#include "singularity_list.h"
#include "triangle_estimate.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <spdlog/spdlog.h>

namespace capmesh::host {

double global_size(const capmesh::KernelView& view, const MeshRun& r) {
    const double h = r.sizes.contains("global") ? r.sizes["global"].get<double>() : 0;
    return h > 0 ? h : view.diagonal() / 50;
}

double minimum_size(const capmesh::KernelView& view, const MeshRun& r) {
    return r.min_size > 0 ? r.min_size : global_size(view, r) / 100;
}

std::optional<std::string> over_triangle_limit(const capmesh::KernelView& view, const MeshRun& r) {
    const double h = global_size(view, r);
    const double estimate = estimate_triangles(view, h, r.sizes);
    if (!(estimate > r.max_triangles)) return std::nullopt;
    char text[512];
    std::snprintf(text, sizeof text, "%s: about %.3g triangles at size %g, more than the limit of %.3g (raise the limit, or mesh coarser)",
                  r.model.c_str(), estimate, h, r.max_triangles);
    return std::string(text);
}

namespace {

// A run that ends before anything is written: its lines, the last saying why.
RunOutcome failed(int code, std::string lines) {
    RunOutcome o;
    o.exit_code = code;
    o.stderr_text = std::move(lines);
    return o;
}

}  // namespace

RunOutcome compute_mesh_run(const PluginRegistry& registry, const MeshRun& r, HostServices& services) {
    const auto load_start = std::chrono::steady_clock::now();
    std::unique_ptr<LoadedModel> model;
    try {
        model = load_model(registry, r.model, r.kernel, r.kernel_options);
    } catch (const LoadError& e) {
        return failed(e.exit_code, std::string("capmesh: ") + e.what() + "\n");
    }
    spdlog::debug("{}: loaded in {:.3f} s", r.model,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count());
    return compute_mesh_run(registry, *model, r, services);
}

RunOutcome compute_mesh_run(const PluginRegistry& registry, const LoadedModel& loaded, const MeshRun& r,
                            HostServices& services) {
    const LoadedModel* model = &loaded;
    const capmesh_host* host = services.table();
    const std::string where = "capmesh: " + r.source + ": ";
    std::string warnings;  // lines that do not stop the run, said first
    const LoadedPlugin* mesher = registry.find(r.mesher, CAPMESH_PLUGIN_MESHER);
    if (!mesher) return failed(kExitPluginError, where + "no mesher plugin '" + r.mesher + "' is loaded (see capmesh plugins)\n");
    // The parameters must satisfy the plugin's own schema.
    const auto schema = nlohmann::json::parse(mesher->mesher->parameter_schema(), nullptr, false);
    if (!schema.is_discarded())
        if (auto e = check_against_schema(r.parameters, schema))
            return failed(kExitBadInput,
                          where + "mesher parameter " + (e->pointer.empty() ? "/" : e->pointer) + ": " + e->message + "\n");
    // The sizes block goes to every mesher; the keys it does not honour are
    // said once, here, and listed in the report.
    std::vector<std::string> ignored;
    {
        const char* text = mesher->mesher->sizes_honoured ? mesher->mesher->sizes_honoured() : nullptr;
        const auto honoured = nlohmann::json::parse(text ? text : "[]", nullptr, false);
        for (const auto& [key, unused] : r.sizes.items()) {
            (void)unused;
            const bool known = honoured.is_array() && std::find(honoured.begin(), honoured.end(), key) != honoured.end();
            if (!known) ignored.push_back("sizes." + key);
        }
        if (!ignored.empty()) {
            std::string list;
            for (const auto& k : ignored) list += (list.empty() ? "" : ", ") + k;
            warnings += where + "the mesher '" + mesher->descriptor->name + "' ignores " + list + "\n";
        }
    }
    auto since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    const capmesh::KernelView view(model->k(), model->model());
    const double h = global_size(view, r);
    // The triangle limit, before any work.
    if (const auto problem = over_triangle_limit(view, r)) return failed(kExitBadInput, warnings + where + *problem + "\n");
    // The time limit: a watchdog asks the mesher to stop.
    std::atomic<bool> timed_out{false}, finished{false};
    std::mutex watch_mutex;
    std::condition_variable watch_wake;
    std::thread watchdog;
    if (r.time_limit_s > 0)
        watchdog = std::thread([&] {
            std::unique_lock<std::mutex> lock(watch_mutex);
            if (!watch_wake.wait_for(lock, std::chrono::duration<double>(r.time_limit_s), [&] { return finished.load(); })) {
                timed_out = true;
                services.request_cancel();
            }
        });
    auto stop_watchdog = [&] {
        {
            std::lock_guard<std::mutex> lock(watch_mutex);
            finished = true;
        }
        watch_wake.notify_all();
        if (watchdog.joinable()) watchdog.join();
    };
    const std::string params_text = r.parameters.dump(), sizes_text = r.sizes.dump();
    RunOutcome out;
    MeshData& data = out.mesh;
    MeshReceiver receiver(data);
    const capmesh_mesh_sink sink = receiver.sink();
    capmesh_mesh_request request{};
    request.struct_size = sizeof request;
    std::optional<KernelCallCounter> calls(std::in_place, model->k());
    request.kernel = calls->table();
    request.model = model->model();
    request.parameters_json = params_text.c_str();
    request.host = host;
    request.threads = std::max(1, r.threads);
    request.sizes_json = sizes_text.c_str();
    char message[1024] = "";
    const auto start = std::chrono::steady_clock::now();
    const capmesh_status status = mesher->mesher->mesh(&request, &sink, message, sizeof message);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stop_watchdog();
    if (status == CAPMESH_CANCELLED && timed_out) {
        char limit[64];
        std::snprintf(limit, sizeof limit, "%g", r.time_limit_s);
        return failed(kExitMeshingFailed, warnings + where + "the time limit of " + limit + " s was reached; nothing written\n");
    }
    if (status == CAPMESH_CANCELLED) return failed(kExitInterrupted, warnings + where + "interrupted; nothing written\n");
    if (!CAPMESH_SUCCEEDED(status))
        return failed(status == CAPMESH_BAD_INPUT ? kExitBadInput : kExitMeshingFailed,
                      warnings + where + r.model + ": " + message +
                          (receiver.refusal().empty() ? "" : " (the host refused its output: " + receiver.refusal() + ")") + "\n");
    out.stderr_text = warnings;
    out.counts = {view.count(CAPMESH_VERTEX), view.count(CAPMESH_EDGE), view.count(CAPMESH_FACE)};
    for (int f = 0; f < out.counts.faces; ++f) out.face_names.push_back(view.name(CAPMESH_FACE, f));
    spdlog::debug("{}: meshed in {:.3f} s", r.model, seconds);
    std::optional<KernelCallCounts> counted, counted_verdict;
    if (calls->counting()) counted = calls->counts();
    calls.reset();  // one counter at a time: the verdict's next
    const auto measure_start = std::chrono::steady_clock::now();
    KernelCallCounter verdict_calls(model->k());
    const capmesh::KernelView judged(*verdict_calls.table(), model->model());
    const MeshQuality q = measure(data, judged, h, minimum_size(view, r), std::max(1, r.threads));
    if (verdict_calls.counting()) counted_verdict = verdict_calls.counts();
    RunInfo info;
    info.model = r.model;
    info.kernel = model->plugin().descriptor->id;
    info.mesher = mesher->descriptor->id;
    info.size = h;
    info.sizes_ignored = ignored;
    info.seconds = seconds;
    info.threads = std::max(1, r.threads);
    info.kernel_calls = counted;
    info.verdict_kernel_calls = counted_verdict;
    // The host's own measure decides, whatever the mesher said.
    const bool degraded = status == CAPMESH_DEGRADED || !q.judged.defects.empty();
    info.status = degraded ? "degraded" : "ok";
    info.message = message;
    info.face_names = out.face_names;
    nlohmann::json singular = singularities_json(view);
    const double same_point = std::max(view.info().tolerance, 1e-9 * view.diagonal());
    const NearSingularity near = add_near_quality(singular, data, q.judged.inverted, h, same_point);
    spdlog::debug("{}: measured in {:.3f} s", r.model, since(measure_start));
    if (counted) spdlog::debug("{}: the mesher's {}", r.model, kernel_calls_line(*counted, q.triangles));
    if (counted_verdict) spdlog::debug("{}: the verdict's {}", r.model, kernel_calls_line(*counted_verdict, q.triangles));
    if (!r.report.empty()) out.report_text = make_report(info, q, data, singular).dump(2) + "\n";
    std::string text;
    char line[1024];
    for (const auto& o : r.outputs) {
        std::snprintf(line, sizeof line,
                      "%s: %zu triangles, %zu nodes in %.3f s; min angle %.2f deg, gamma mean %.4f min %.4f; %zu inverted, %zu open edges\n",
                      o.path.c_str(), q.triangles, q.nodes, seconds, q.min_angle_deg, q.gamma_mean, q.gamma_min,
                      q.inverted, q.judged.open_edges);
        text += line;
    }
    out.stdout_text = text + summary_table(info, q);
    if (singular.is_array() && !singular.empty()) {
        std::string layers;
        for (const auto& l : data.layers) layers += (layers.empty() ? "" : " ") + std::to_string(l.layers);
        std::snprintf(line, sizeof line,
                      "  %zu singular places (layers built: %s); within 3h of them: %zu triangles, min angle %.2f deg, "
                      "gamma mean >= %.4f, %zu inverted, closest nodes %.2f h\n",
                      near.places, layers.empty() ? "none" : layers.c_str(), near.triangles, near.min_angle_deg,
                      near.gamma_mean, near.inverted, near.closest_nodes);
        out.stdout_text += line;
    }
    // One line per face the mesher could not mesh, one per class of defect,
    // then the verdict.
    std::string missing;
    for (const auto& f : data.faces)
        if (!CAPMESH_SUCCEEDED(f.status)) {
            const std::string name = f.face >= 0 && f.face < out.counts.faces ? out.face_names[static_cast<size_t>(f.face)] : "";
            out.stderr_text += where + r.model + ": face " + std::to_string(f.face) + (name.empty() ? "" : " (" + name + ")") +
                               " is missing from the mesh: " + f.message + "\n";
            missing += (missing.empty() ? "" : ", ") + std::to_string(f.face);
        }
    for (const auto& l : defect_lines(info, q)) out.stderr_text += where + r.model + ": " + l + "\n";
    if (degraded) {
        if (status == CAPMESH_DEGRADED && q.judged.defects.empty())
            out.stderr_text += where + r.model + ": the mesher says the mesh is degraded: " + message + "\n";
        if (r.strict)
            return failed(kExitMeshingFailed,
                          out.stderr_text + where + r.model + ": the mesh is degraded and the run is strict; nothing written (exit 4)\n");
        out.exit_code = kExitDegraded;
        out.stderr_text += where + r.model + ": the mesh is written, degraded" +
                           (missing.empty() ? "" : " without face(s) " + missing) + " (exit 1)\n";
    }
    return out;
}

RunLines execute_mesh_run(const PluginRegistry& registry, const MeshRun& r, HostServices& services) {
    namespace fs = std::filesystem;
    const std::string where = "capmesh: " + r.source + ": ";
    auto refuse = [](int code, std::string line) { return RunLines{code, "", std::move(line)}; };
    std::error_code ec;
    for (const auto& p : r.pictures) {
        const std::string ext = fs::path(p).extension().string();
        if (ext != ".svg" && ext != ".png") return refuse(kExitBadInput, where + p + ": a picture is .svg or .png\n");
        if (!fs::is_directory(fs::absolute(p).parent_path(), ec))
            return refuse(kExitBadInput, where + p + ": the output folder does not exist\n");
    }
    for (const auto& out : r.outputs)
        if (fs::exists(out.path, ec) && fs::equivalent(out.path, r.model, ec))
            return refuse(kExitBadInput, where + "the output " + out.path + " is the input model\n");
    // Isolated, the child gets the time limit plus a grace period to stop by
    // itself before it is killed (a plugin that never polls cancellation).
    constexpr double kGraceSeconds = 10;
    const RunOutcome outcome =
        r.isolate ? run_isolated([&] { return compute_mesh_run(registry, r, services); }, where,
                                 r.time_limit_s > 0 ? r.time_limit_s + kGraceSeconds : 0)
                  : compute_mesh_run(registry, r, services);
    if (outcome.exit_code != kExitOk && outcome.exit_code != kExitDegraded) return refuse(outcome.exit_code, outcome.stderr_text);
    MeshOutput output{outcome.mesh, outcome.counts, outcome.face_names};
    const auto write_start = std::chrono::steady_clock::now();
    try {
        // Pictures first: a focus that shows nothing fails before any file is written.
        std::vector<std::string> pictures;
        for (const auto& p : r.pictures)
            pictures.push_back(render_picture(outcome.mesh, p, r.picture_focus ? &*r.picture_focus : nullptr));
        for (const auto& out : r.outputs)
            write_file_atomically(out.path, [&](const std::function<void(std::string_view)>& write) {
                MeshOutput with = output;
                with.parametric = out.parametric;
                stream_mesh(with, out.format, write);
            });
        if (!r.report.empty()) write_file_atomically(r.report, outcome.report_text);
        for (size_t i = 0; i < r.pictures.size(); ++i) write_file_atomically(r.pictures[i], pictures[i]);
        spdlog::debug("{}: written in {:.3f} s", r.model,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count());
    } catch (const std::exception& e) {
        return refuse(kExitBadInput, where + e.what() + "\n");
    }
    return RunLines{outcome.exit_code, r.quiet ? "" : outcome.stdout_text, outcome.stderr_text};
}

}  // namespace capmesh::host
