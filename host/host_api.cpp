// libcapmesh: the public C++ API (include/capmesh/host.hpp) over the host.
#include "capmesh/host.hpp"

#include "atomic_file.h"
#include "exit_codes.h"
#include "geom/quality.h"
#include "host_services.h"
#include "job.h"
#include "model_factory.h"
#include "model_inspection.h"
#include "model_loader.h"
#include "plugin_listing.h"
#include "plugin_registry.h"
#include "plugin_search_path.h"
#include "run_job.h"
#include "writers/mesh_formats.h"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <dlfcn.h>

#include <filesystem>

namespace capmesh {

namespace fs = std::filesystem;
using namespace capmesh::host;

namespace {

[[noreturn]] void fail(std::string lines, int exit_code) {
    while (!lines.empty() && lines.back() == '\n') lines.pop_back();
    // Several lines (a strict run's defects, then its verdict): the last says why.
    throw Error(lines, exit_code);
}

// <prefix>/<libdir>/libcapmesh.so -> <prefix>/<libdir>/capmesh/plugins, the
// bundled plugins of the build tree or of an install.
fs::path plugins_beside_library() {
    Dl_info self{};
    if (!dladdr(reinterpret_cast<void*>(&plugins_beside_library), &self) || !self.dli_fname) return {};
    std::error_code ec;
    const fs::path library = fs::weakly_canonical(fs::absolute(self.dli_fname), ec);
    return (ec ? fs::absolute(self.dli_fname) : library).parent_path() / "capmesh" / "plugins";
}

}  // namespace

struct Model::Impl {
    std::shared_ptr<LoadedModel> loaded;
    std::string path, kernel, options;
};

struct Mesh::Impl {
    RunOutcome outcome;
};

struct Session::Impl {
    HostServices services;
    PluginRegistry registry{services.table()};
};

Session::Session(const std::vector<std::string>& plugin_dirs) : Session(SessionOptions{plugin_dirs}) {}

Session::Session(const SessionOptions& options) : impl_(std::make_unique<Impl>()) {
    PluginSearchOptions search;
    for (const auto& d : options.plugin_dirs) search.extra_dirs.emplace_back(d);
    search.use_environment = options.environment;
    search.use_default_dir = false;  // the executable's: a program linking the library has its own
    std::vector<fs::path> dirs = plugin_search_path(search);
    if (const fs::path beside = plugins_beside_library(); options.bundled && !beside.empty()) dirs.push_back(beside);
    std::error_code ec;
    for (const auto& dir : dirs)
        if (fs::is_directory(dir, ec)) {
            spdlog::debug("scanning plugin folder {}", dir.string());
            impl_->registry.load_directory(dir);
        }
    for (const auto& r : impl_->registry.rejected()) spdlog::info("plugin {} rejected: {}", r.path.string(), r.reason);
}

Session::~Session() = default;

void Session::add_plugin_dir(const std::string& dir) { impl_->registry.load_directory(dir); }

std::string Session::plugins_json() const { return host::plugins_json(impl_->registry).dump(2); }

Model Session::load(const std::string& path, const std::string& kernel, const std::string& options_json) {
    try {
        auto m = std::make_shared<Model::Impl>();
        m->loaded = std::shared_ptr<LoadedModel>(load_model(impl_->registry, path, kernel, options_json));
        m->path = path;
        m->kernel = kernel;
        m->options = options_json;
        return Model(std::move(m));
    } catch (const LoadError& e) {
        fail(std::string("capmesh: ") + e.what(), e.exit_code);
    }
}

namespace {

// The settings' part of a run; the problem, or nothing.
std::optional<std::string> apply_settings(const MeshSettings& s, MeshRun& run) {
    run.mesher = s.mesher;
    run.parameters = nlohmann::json::parse(s.parameters_json.empty() ? "{}" : s.parameters_json, nullptr, false);
    run.sizes = nlohmann::json::parse(s.sizes_json.empty() ? "{}" : s.sizes_json, nullptr, false);
    if (!run.parameters.is_object()) return "the mesher parameters are not a JSON object";
    if (!run.sizes.is_object()) return "the sizes are not a JSON object";
    const auto min = run.sizes.find("min");
    run.min_size = min != run.sizes.end() && min->is_number() ? min->get<double>() : 0.0;
    run.threads = std::max(1, s.threads);
    run.strict = s.strict;
    run.max_triangles = s.max_triangles;
    run.time_limit_s = s.time_limit_s;
    return std::nullopt;
}

}  // namespace

// The settings' progress callback for one run; a false answer cancels it.
class Session::ProgressScope {
public:
    ProgressScope(HostServices& services, const MeshSettings& s) : services_(services) {
        services.set_progress([this, &s](double fraction, const std::string& stage) {
            if (s.progress && !s.progress(fraction, stage)) {
                stopped_ = true;
                services_.request_cancel();
            }
        });
    }
    ~ProgressScope() {
        services_.set_progress({});
        services_.reset_cancel();
    }
    bool stopped() const { return stopped_; }

private:
    HostServices& services_;
    bool stopped_ = false;
};

Mesh Session::mesh(const Model& model, const MeshSettings& s) {
    MeshRun run;
    run.source = "mesh";
    run.model = model.impl()->path;
    run.kernel = model.impl()->kernel;
    run.kernel_options = model.impl()->options;
    if (const auto wrong = apply_settings(s, run)) fail("capmesh: mesh: " + *wrong, kExitBadInput);
    run.quiet = true;
    run.report = "(in memory)";  // asks for the report text
    HostServices& services = impl_->services;
    auto m = std::make_shared<Mesh::Impl>();
    bool cancelled = false, stopped = false;
    {
        ProgressScope scope(services, s);
        m->outcome = compute_mesh_run(impl_->registry, *model.impl()->loaded, run, services);
        cancelled = services.cancelled();
        stopped = scope.stopped();
    }
    const int code = m->outcome.exit_code;
    if (code != kExitOk && code != kExitDegraded)
        fail(m->outcome.stderr_text, cancelled && (stopped || code == kExitInterrupted) ? kExitInterrupted : code);
    return Mesh(std::move(m));
}

RunResult Session::run(const RunRequest& q) {
    auto refuse = [](const std::string& line) { return RunResult{kExitBadInput, "", "capmesh: mesh: " + line + "\n"}; };
    MeshRun run;
    run.source = "mesh";
    run.model = q.model;
    run.kernel = q.kernel;
    run.kernel_options = q.kernel_options;
    if (const auto wrong = apply_settings(q.settings, run)) return refuse(*wrong);
    for (const RunOutput& o : q.outputs) {
        const auto f = o.format.empty() ? format_from_extension(o.path) : format_from_name(o.format);
        if (!f) return refuse(o.path + ": unknown format '" + o.format + "' (known: " + format_names() + ")");
        if (o.parametric && *f != MeshFormat::msh41 && *f != MeshFormat::msh41_binary)
            return refuse(o.path + ": only MSH 4.1 carries parametric coordinates, not " + format_name(*f));
        run.outputs.push_back({o.path, *f, o.parametric});
    }
    run.report = q.report;
    run.pictures = q.pictures;
    if (!q.zoom.empty()) {
        if (q.zoom.size() != 4 || !(q.zoom[3] > 0)) return refuse("zoom: expected X, Y, Z, R (a centre and a positive radius)");
        run.picture_focus = Focus{{q.zoom[0], q.zoom[1], q.zoom[2]}, q.zoom[3]};
    }
    run.isolate = q.isolate;
    ProgressScope scope(impl_->services, q.settings);
    const host::RunLines r = execute_mesh_run(impl_->registry, run, impl_->services);
    return RunResult{r.exit_code, r.stdout_text, r.stderr_text};
}

RunResult Session::run_job(const std::string& job_path, const ProgressFn& progress, bool isolate, bool job_log_level) {
    try {
        Job job = load_job(job_path, impl_->registry);
        if (job_log_level && !job.log_level.empty()) spdlog::set_level(spdlog::level::from_str(job.log_level));
        job.run.isolate = job.run.isolate || isolate;
        MeshSettings settings;
        settings.progress = progress;
        ProgressScope scope(impl_->services, settings);
        const host::RunLines r = execute_mesh_run(impl_->registry, job.run, impl_->services);
        return RunResult{r.exit_code, r.stdout_text, r.stderr_text};
    } catch (const JobError& e) {
        return RunResult{e.exit_code, "", std::string("capmesh: ") + e.what() + "\n"};
    }
}

RunResult Session::validate_job(const std::string& job_path) {
    try {
        const Job job = load_job(job_path, impl_->registry);
        try {
            auto model = load_model(impl_->registry, job.run.model, job.run.kernel, job.run.kernel_options);
            if (const auto problem = over_triangle_limit(capmesh::KernelView(model->k(), model->model()), job.run))
                return RunResult{kExitBadInput, "", "capmesh: " + job_path + ": /model/path: " + *problem + "\n"};
        } catch (const LoadError& e) {
            return RunResult{e.exit_code, "", "capmesh: " + job_path + ": /model: " + e.what() + "\n"};
        }
        const size_t outputs = job.run.outputs.size() + !job.run.report.empty() + job.run.pictures.size();
        return RunResult{kExitOk, job_path + ": valid (" + std::to_string(outputs) + (outputs == 1 ? " output" : " outputs") + ")\n", ""};
    } catch (const JobError& e) {
        return RunResult{e.exit_code, "", std::string("capmesh: ") + e.what() + "\n"};
    }
}

void Session::request_cancel() { impl_->services.request_cancel(); }

std::string Session::make_model_text(const std::string& kind, const std::string& parameters_json, const std::string& kernel) {
    try {
        return host::make_model_text(impl_->registry, kernel, kind, parameters_json);
    } catch (const LoadError& e) {
        fail(std::string("capmesh: ") + e.what(), e.exit_code);
    }
}

std::string Session::model_catalog_json(const std::string& kernel) {
    try {
        return model_factory(impl_->registry, kernel).catalog();
    } catch (const LoadError& e) {
        fail(std::string("capmesh: ") + e.what(), e.exit_code);
    }
}

const std::string& Model::path() const { return impl_->path; }
std::string Model::kernel() const { return std::string(impl_->loaded->plugin().id()); }
std::string Model::inspect_json() const { return inspect_model(*impl_->loaded, impl_->path).dump(2); }

size_t Mesh::node_count() const { return impl_->outcome.mesh.nodes.size(); }
size_t Mesh::triangle_count() const { return impl_->outcome.mesh.triangles.size(); }
size_t Mesh::segment_count() const { return impl_->outcome.mesh.segments.size(); }

std::vector<double> Mesh::node_xyz() const {
    std::vector<double> out;
    out.reserve(3 * node_count());
    for (const auto& n : impl_->outcome.mesh.nodes) out.insert(out.end(), n.p, n.p + 3);
    return out;
}
std::vector<int32_t> Mesh::node_dim() const {
    std::vector<int32_t> out;
    for (const auto& n : impl_->outcome.mesh.nodes) out.push_back(n.dim == CAPMESH_VERTEX ? 0 : n.dim == CAPMESH_EDGE ? 1 : 2);
    return out;
}
std::vector<int32_t> Mesh::node_entity() const {
    std::vector<int32_t> out;
    for (const auto& n : impl_->outcome.mesh.nodes) out.push_back(n.entity);
    return out;
}
std::vector<double> Mesh::node_param() const {
    std::vector<double> out;
    for (const auto& n : impl_->outcome.mesh.nodes) out.insert(out.end(), n.param, n.param + 2);
    return out;
}
std::vector<int64_t> Mesh::triangles() const {
    std::vector<int64_t> out;
    out.reserve(3 * triangle_count());
    for (const auto& t : impl_->outcome.mesh.triangles) out.insert(out.end(), t.nodes, t.nodes + 3);
    return out;
}
std::vector<int32_t> Mesh::face_of_triangle() const {
    std::vector<int32_t> out;
    for (const auto& t : impl_->outcome.mesh.triangles) out.push_back(t.face);
    return out;
}
std::vector<int64_t> Mesh::segments() const {
    std::vector<int64_t> out;
    for (const auto& s : impl_->outcome.mesh.segments) out.insert(out.end(), s.nodes, s.nodes + 2);
    return out;
}
std::vector<int32_t> Mesh::edge_of_segment() const {
    std::vector<int32_t> out;
    for (const auto& s : impl_->outcome.mesh.segments) out.push_back(s.edge);
    return out;
}
std::vector<double> Mesh::gamma() const {
    const auto& nodes = impl_->outcome.mesh.nodes;
    auto at = [&](int64_t i) {
        const auto& p = nodes[static_cast<size_t>(i)].p;
        return geom::P3{p[0], p[1], p[2]};
    };
    std::vector<double> out;
    for (const auto& t : impl_->outcome.mesh.triangles)
        out.push_back(geom::gamma_quality(at(t.nodes[0]), at(t.nodes[1]), at(t.nodes[2])));
    return out;
}
const std::string& Mesh::report_json() const { return impl_->outcome.report_text; }
bool Mesh::degraded() const { return impl_->outcome.exit_code == kExitDegraded; }
const std::string& Mesh::messages() const { return impl_->outcome.stderr_text; }

void Mesh::write(const std::string& path, const std::string& format, bool parametric) const {
    const auto f = format.empty() ? format_from_extension(path) : format_from_name(format);
    if (!f) fail("capmesh: " + path + ": cannot tell the format (one of " + format_names() + ")", kExitBadInput);
    if (parametric && *f != MeshFormat::msh41 && *f != MeshFormat::msh41_binary)
        fail("capmesh: " + path + ": only MSH 4.1 carries parametric coordinates, not " + format_name(*f), kExitBadInput);
    const RunOutcome& o = impl_->outcome;
    MeshOutput out{o.mesh, o.counts, o.face_names};
    out.parametric = parametric;
    try {
        write_file_atomically(path, [&](const std::function<void(std::string_view)>& w) { stream_mesh(out, *f, w); });
    } catch (const std::exception& e) {
        fail(std::string("capmesh: ") + e.what(), kExitBadInput);
    }
}

}  // namespace capmesh
