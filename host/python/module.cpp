// The `capmesh._capmesh` extension: the host library to Python. Models,
// meshes as numpy arrays, the report as a dict, every writer, and errors as
// capmesh.Error carrying the command line's one-line message and exit code.
// The Python side (capmesh/__init__.py) adds keyword arguments, meshio and
// the progress and Ctrl-C wiring.
#include "exit_codes.h"
#include "host_services.h"
#include "model_inspection.h"
#include "model_loader.h"
#include "plugin_listing.h"
#include "plugin_registry.h"
#include "plugin_search_path.h"
#include "run_job.h"
#include "writers/mesh_formats.h"

#include "atomic_file.h"
#include <capmesh/ext/model_factory.h>
#include "geom/quality.h"

#include <nlohmann/json.hpp>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <dlfcn.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>

namespace py = pybind11;
using namespace capmesh::host;
namespace fs = std::filesystem;

namespace {

// capmesh.Error(message), with .exit_code: set up in PYBIND11_MODULE.
PyObject* g_error = nullptr;

[[noreturn]] void raise(const std::string& lines, int exit_code) {
    std::string message = lines;
    while (!message.empty() && message.back() == '\n') message.pop_back();
    py::object error = py::reinterpret_borrow<py::object>(g_error)(message);
    error.attr("exit_code") = exit_code;
    PyErr_SetObject(g_error, error.ptr());
    throw py::error_already_set();
}

py::object from_json(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// One registry for the process: plugin folders are fixed at first use.
struct Session {
    HostServices services;
    std::unique_ptr<PluginRegistry> registry;
};
// One registry for the process, made at first use from `extra_dirs`, then
// CAPMESH_PLUGIN_PATH, then the bundled plugins; a later open() adds folders
// (a plugin whose id is already loaded is rejected, as on the command line).
Session& session(const std::vector<std::string>& extra_dirs = {}) {
    static Session s;
    if (!s.registry) {
        s.registry = std::make_unique<PluginRegistry>(s.services.table());
        PluginSearchOptions search;
        for (const auto& d : extra_dirs) search.extra_dirs.emplace_back(d);
        search.use_default_dir = false;
        // An installed module's own plugins first, then the build tree's.
        Dl_info self{};
        if (dladdr(reinterpret_cast<void*>(&session), &self) && self.dli_fname) {
            // <prefix>/lib/python3/dist-packages/capmesh/_capmesh.so -> <prefix>
            const fs::path prefix = fs::absolute(self.dli_fname).parent_path().parent_path().parent_path().parent_path().parent_path();
            search.extra_dirs.push_back(prefix / CAPMESH_PLUGIN_INSTALL_DIR);
        }
        search.extra_dirs.emplace_back(CAPMESH_PYTHON_PLUGIN_DIRS);
        for (const auto& dir : plugin_search_path(search))
            if (fs::is_directory(dir)) s.registry->load_directory(dir);
    } else {
        for (const auto& d : extra_dirs) s.registry->load_directory(d);
    }
    return s;
}

// Ctrl-C while the plugins run (without the GIL, where Python cannot see
// it): the handler asks the run to stop, and KeyboardInterrupt follows.
std::atomic<HostServices*> g_interruptible{nullptr};
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) {
    g_interrupted = true;
    if (HostServices* s = g_interruptible.load()) s->request_cancel();
}

struct Model {
    std::shared_ptr<LoadedModel> loaded;
    std::string path, kernel, options;
};

struct Mesh {
    RunOutcome outcome;
    std::string model_path;
};

Model load(const std::string& path, const std::string& kernel, const std::string& options) {
    try {
        return {std::shared_ptr<LoadedModel>(load_model(*session().registry, path, kernel, options)), path, kernel, options};
    } catch (const LoadError& e) {
        raise(std::string("capmesh: ") + e.what(), e.exit_code);
    }
}

Mesh mesh(const Model& model, const std::string& mesher, const std::string& parameters_json, const std::string& sizes_json,
          int threads, bool strict, double max_triangles, double time_limit_s, const std::function<void(double, std::string)>& progress) {
    Session& s = session();
    MeshRun run;
    run.source = "mesh";
    run.model = model.path;
    run.kernel = model.kernel;
    run.kernel_options = model.options;
    run.mesher = mesher;
    run.parameters = nlohmann::json::parse(parameters_json);
    run.sizes = nlohmann::json::parse(sizes_json);
    run.min_size = run.sizes.value("min", 0.0);
    run.threads = threads;
    run.strict = strict;
    run.max_triangles = max_triangles;
    run.time_limit_s = time_limit_s;
    run.quiet = true;
    run.report = "(in memory)";  // asks for the report text
    Mesh m{{}, model.path};
    {
        // The plugins run without the GIL; progress takes it back to call Python.
        s.services.set_progress([&](double fraction, const std::string& stage) {
            if (!progress) return;
            py::gil_scoped_acquire gil;
            try {
                progress(fraction, stage);
            } catch (py::error_already_set&) {
                s.services.request_cancel();  // a raising callback (KeyboardInterrupt) stops the run
            }
        });
        g_interrupted = false;
        g_interruptible = &s.services;
        const auto previous = std::signal(SIGINT, on_interrupt);
        {
            py::gil_scoped_release nogil;
            m.outcome = compute_mesh_run(*s.registry, *model.loaded, run, s.services);
        }
        std::signal(SIGINT, previous);
        g_interruptible = nullptr;
    }
    s.services.set_progress({});
    const bool cancelled = s.services.cancelled();
    s.services.reset_cancel();
    if (g_interrupted) {
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        throw py::error_already_set();
    }
    if (m.outcome.exit_code != kExitOk && m.outcome.exit_code != kExitDegraded)
        raise(m.outcome.stderr_text, cancelled ? kExitInterrupted : m.outcome.exit_code);
    return m;
}

template <class T, size_t N>
py::array_t<T> array2(size_t rows, const std::function<void(size_t, T*)>& fill) {
    py::array_t<T> a({rows, N});
    auto* p = a.mutable_data();
    for (size_t i = 0; i < rows; ++i) fill(i, p + i * N);
    return a;
}

}  // namespace

PYBIND11_MODULE(_capmesh, m) {
    m.doc() = "capmesh: CAD surface meshing through plugins (the host library)";
    g_error = PyErr_NewException("capmesh.Error", PyExc_RuntimeError, nullptr);
    m.attr("Error") = py::handle(g_error);
    m.attr("EXIT_DEGRADED") = static_cast<int>(kExitDegraded);
    m.attr("EXIT_BAD_INPUT") = static_cast<int>(kExitBadInput);
    m.attr("EXIT_PLUGIN_ERROR") = static_cast<int>(kExitPluginError);
    m.attr("EXIT_MESHING_FAILED") = static_cast<int>(kExitMeshingFailed);
    m.attr("EXIT_INTERRUPTED") = static_cast<int>(kExitInterrupted);

    m.def("open", [](const std::vector<std::string>& dirs) { session(dirs); },
          "Load the plugins, from these folders first; after the first use, load these folders too");
    m.def("plugins", [] { return from_json(plugins_json(*session().registry)); },
          "The loaded and the rejected plugins, as `capmesh plugins --json`");

    py::class_<Model>(m, "Model")
        .def_readonly("path", &Model::path)
        .def_property_readonly("kernel", [](const Model& x) { return std::string(x.loaded->plugin().id()); })
        .def("inspect", [](const Model& x) { return from_json(inspect_model(*x.loaded, x.path)); },
             "What the model holds, as `capmesh inspect --json`");
    m.def("_load", &load);

    py::class_<Mesh>(m, "Mesh")
        .def_property_readonly("nodes", [](const Mesh& x) {
            const auto& n = x.outcome.mesh.nodes;
            return array2<double, 3>(n.size(), [&](size_t i, double* o) { std::copy(n[i].p, n[i].p + 3, o); });
        })
        .def_property_readonly("triangles", [](const Mesh& x) {
            const auto& t = x.outcome.mesh.triangles;
            return array2<int64_t, 3>(t.size(), [&](size_t i, int64_t* o) { std::copy(t[i].nodes, t[i].nodes + 3, o); });
        })
        .def_property_readonly("segments", [](const Mesh& x) {
            const auto& t = x.outcome.mesh.segments;
            return array2<int64_t, 2>(t.size(), [&](size_t i, int64_t* o) { std::copy(t[i].nodes, t[i].nodes + 2, o); });
        })
        .def_property_readonly("face_of_triangle", [](const Mesh& x) {
            const auto& t = x.outcome.mesh.triangles;
            py::array_t<int32_t> a(t.size());
            for (size_t i = 0; i < t.size(); ++i) a.mutable_data()[i] = t[i].face;
            return a;
        })
        .def_property_readonly("edge_of_segment", [](const Mesh& x) {
            const auto& t = x.outcome.mesh.segments;
            py::array_t<int32_t> a(t.size());
            for (size_t i = 0; i < t.size(); ++i) a.mutable_data()[i] = t[i].edge;
            return a;
        })
        .def_property_readonly("node_dim", [](const Mesh& x) {
            const auto& n = x.outcome.mesh.nodes;
            py::array_t<int32_t> a(n.size());
            for (size_t i = 0; i < n.size(); ++i)
                a.mutable_data()[i] = n[i].dim == CAPMESH_VERTEX ? 0 : n[i].dim == CAPMESH_EDGE ? 1 : 2;
            return a;
        }, "0, 1 or 2: the node lies on a model vertex, edge or face")
        .def_property_readonly("node_entity", [](const Mesh& x) {
            const auto& n = x.outcome.mesh.nodes;
            py::array_t<int32_t> a(n.size());
            for (size_t i = 0; i < n.size(); ++i) a.mutable_data()[i] = n[i].entity;
            return a;
        }, "the index of that vertex, edge or face")
        .def_property_readonly("node_param", [](const Mesh& x) {
            const auto& n = x.outcome.mesh.nodes;
            return array2<double, 2>(n.size(), [&](size_t i, double* o) { std::copy(n[i].param, n[i].param + 2, o); });
        }, "t on an edge (second column 0), (u, v) on a face, unused on a vertex")
        .def_property_readonly("gamma", [](const Mesh& x) {
            const auto& t = x.outcome.mesh.triangles;
            const auto& n = x.outcome.mesh.nodes;
            py::array_t<double> a(t.size());
            auto at = [&](int64_t i) {
                const auto& p = n[static_cast<size_t>(i)].p;
                return capmesh::geom::P3{p[0], p[1], p[2]};
            };
            for (size_t i = 0; i < t.size(); ++i)
                a.mutable_data()[i] = capmesh::geom::gamma_quality(at(t[i].nodes[0]), at(t[i].nodes[1]), at(t[i].nodes[2]));
            return a;
        }, "each triangle's gamma (2 inradius / circumradius, 1 for equilateral)")
        .def_property_readonly("report", [](const Mesh& x) { return from_json(nlohmann::json::parse(x.outcome.report_text)); })
        .def_property_readonly("degraded", [](const Mesh& x) { return x.outcome.exit_code == kExitDegraded; })
        .def_property_readonly("messages", [](const Mesh& x) { return x.outcome.stderr_text; },
                               "what the command line would say on stderr (defects, missing faces, the verdict)")
        .def("write", [](const Mesh& x, const fs::path& path, const std::string& format, bool parametric) {
            const auto f = format.empty() ? format_from_extension(path.string()) : format_from_name(format);
            if (!f)
                raise("capmesh: " + path.string() + ": cannot tell the format (give format=, one of " + format_names() + ")",
                      kExitBadInput);
            if (parametric && *f != MeshFormat::msh41 && *f != MeshFormat::msh41_binary)
                raise("capmesh: " + path.string() + ": only MSH 4.1 carries parametric coordinates, not " + format_name(*f),
                      kExitBadInput);
            MeshOutput out{x.outcome.mesh, x.outcome.counts, x.outcome.face_names};
            out.parametric = parametric;
            try {
                write_file_atomically(path, [&](const std::function<void(std::string_view)>& write) { stream_mesh(out, *f, write); });
            } catch (const std::exception& e) {
                raise(std::string("capmesh: ") + e.what(), kExitBadInput);
            }
        }, py::arg("path"), py::arg("format") = "", py::arg("parametric") = false,
           "Write the mesh atomically; the format from the extension or by name");
    m.def("_mesh", &mesh);
    m.def("_make_model_text", [](const std::string& kind, const std::string& params_json, const std::string& kernel) {
        const LoadedPlugin* k = session().registry->find(kernel, CAPMESH_PLUGIN_KERNEL);
        if (!k) raise("capmesh: make-model: no kernel plugin '" + kernel + "' is loaded (see capmesh plugins)", kExitPluginError);
        const auto* factory = static_cast<const capmesh_kernel_model_factory*>(k->kernel->get_extension(CAPMESH_EXT_MODEL_FACTORY));
        if (!factory) raise("capmesh: make-model: kernel '" + kernel + "' cannot make models", kExitPluginError);
        const char* text = nullptr;
        size_t size = 0;
        const capmesh_status status = factory->make(kind.c_str(), params_json.c_str(), &text, &size);
        if (status != CAPMESH_OK)
            raise(std::string("capmesh: make-model: ") + k->kernel->last_error(),
                  status == CAPMESH_BAD_INPUT ? kExitBadInput : kExitPluginError);
        return py::bytes(text, size);
    });
}
