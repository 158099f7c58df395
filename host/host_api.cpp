// libcapmesh: the public C++ API (include/capmesh/host.hpp) over the host.
#include "capmesh/host.hpp"

#include "atomic_file.h"
#include "exit_codes.h"
#include "geom/quality.h"
#include "host_services.h"
#include "model_factory.h"
#include "model_inspection.h"
#include "model_loader.h"
#include "plugin_listing.h"
#include "plugin_registry.h"
#include "plugin_search_path.h"
#include "run_job.h"
#include "writers/mesh_formats.h"

#include <nlohmann/json.hpp>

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
    return fs::absolute(self.dli_fname).parent_path() / "capmesh" / "plugins";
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

Session::Session(const std::vector<std::string>& plugin_dirs) : impl_(std::make_unique<Impl>()) {
    PluginSearchOptions search;
    for (const auto& d : plugin_dirs) search.extra_dirs.emplace_back(d);
    search.use_default_dir = false;
    if (const fs::path beside = plugins_beside_library(); !beside.empty()) search.extra_dirs.push_back(beside);
    std::error_code ec;
    for (const auto& dir : plugin_search_path(search))
        if (fs::is_directory(dir, ec)) impl_->registry.load_directory(dir);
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

Mesh Session::mesh(const Model& model, const MeshSettings& s) {
    MeshRun run;
    run.source = "mesh";
    run.model = model.impl()->path;
    run.kernel = model.impl()->kernel;
    run.kernel_options = model.impl()->options;
    run.mesher = s.mesher;
    run.parameters = nlohmann::json::parse(s.parameters_json.empty() ? "{}" : s.parameters_json, nullptr, false);
    run.sizes = nlohmann::json::parse(s.sizes_json.empty() ? "{}" : s.sizes_json, nullptr, false);
    if (!run.parameters.is_object()) fail("capmesh: mesh: the mesher parameters are not a JSON object", kExitBadInput);
    if (!run.sizes.is_object()) fail("capmesh: mesh: the sizes are not a JSON object", kExitBadInput);
    run.min_size = run.sizes.value("min", 0.0);
    run.threads = std::max(1, s.threads);
    run.strict = s.strict;
    run.max_triangles = s.max_triangles;
    run.time_limit_s = s.time_limit_s;
    run.quiet = true;
    run.report = "(in memory)";  // asks for the report text
    HostServices& services = impl_->services;
    bool stopped = false;
    services.set_progress([&](double fraction, const std::string& stage) {
        if (s.progress && !s.progress(fraction, stage)) {
            stopped = true;
            services.request_cancel();
        }
    });
    auto m = std::make_shared<Mesh::Impl>();
    m->outcome = compute_mesh_run(impl_->registry, *model.impl()->loaded, run, services);
    services.set_progress({});
    const bool cancelled = services.cancelled();
    services.reset_cancel();
    const int code = m->outcome.exit_code;
    if (code != kExitOk && code != kExitDegraded)
        fail(m->outcome.stderr_text, cancelled && (stopped || code == kExitInterrupted) ? kExitInterrupted : code);
    return Mesh(std::move(m));
}

std::string Session::make_model_text(const std::string& kind, const std::string& parameters_json, const std::string& kernel) {
    try {
        return host::make_model_text(impl_->registry, kernel, kind, parameters_json);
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
