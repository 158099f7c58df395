// The `capmesh._capmesh` extension: libcapmesh's C++ API
// (host/include/capmesh/host.hpp) to Python, with numpy arrays, the report
// as a dict, and capmesh.Error carrying the command line's message and exit
// code. The Python side (capmesh/__init__.py) adds keyword arguments and
// meshio.
#include <capmesh/host.hpp>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

// capmesh.Error(message), with .exit_code: set up in PYBIND11_MODULE.
PyObject* g_error = nullptr;

[[noreturn]] void raise(const capmesh::Error& e) {
    py::object error = py::reinterpret_borrow<py::object>(g_error)(std::string(e.what()));
    error.attr("exit_code") = e.exit_code();
    PyErr_SetObject(g_error, error.ptr());
    throw py::error_already_set();
}

template <class F>
auto calling(F&& f) {
    try {
        return f();
    } catch (const capmesh::Error& e) {
        raise(e);
    }
}

py::object from_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// One session for the process, opened at first use.
capmesh::Session& session(const std::vector<std::string>& dirs = {}) {
    static std::unique_ptr<capmesh::Session> s;
    if (!s) s = std::make_unique<capmesh::Session>(dirs);
    else
        for (const auto& d : dirs) s->add_plugin_dir(d);
    return *s;
}

// Ctrl-C while the plugins run (without the GIL, where Python cannot see
// it): the handler raises a flag, the next progress report stops the run,
// and KeyboardInterrupt follows.
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

capmesh::Mesh mesh(const capmesh::Model& model, const std::string& mesher, const std::string& parameters_json,
                   const std::string& sizes_json, int threads, bool strict, double max_triangles, double time_limit_s,
                   const std::function<void(double, std::string)>& progress) {
    capmesh::MeshSettings s;
    s.mesher = mesher;
    s.parameters_json = parameters_json;
    s.sizes_json = sizes_json;
    s.threads = threads;
    s.strict = strict;
    s.max_triangles = max_triangles;
    s.time_limit_s = time_limit_s;
    s.progress = [&](double fraction, const std::string& stage) {
        if (g_interrupted) return false;
        if (!progress) return true;
        py::gil_scoped_acquire gil;
        try {
            progress(fraction, stage);
            return true;
        } catch (py::error_already_set&) {
            return false;  // a raising callback stops the run
        }
    };
    g_interrupted = false;
    const auto previous = std::signal(SIGINT, on_interrupt);
    std::optional<capmesh::Mesh> out;
    std::optional<capmesh::Error> error;
    {
        py::gil_scoped_release nogil;
        try {
            out.emplace(session().mesh(model, s));
        } catch (const capmesh::Error& e) {
            error.emplace(e);
        }
    }
    std::signal(SIGINT, previous);
    if (g_interrupted) {
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        throw py::error_already_set();
    }
    if (error) raise(*error);
    return std::move(*out);
}

template <class T>
py::array_t<T> rows(const std::vector<T>& flat, size_t width) {
    const size_t n = width ? flat.size() / width : 0;
    py::array_t<T> a = width == 1 ? py::array_t<T>(n) : py::array_t<T>({n, width});
    std::copy(flat.begin(), flat.end(), a.mutable_data());
    return a;
}

}  // namespace

PYBIND11_MODULE(_capmesh, m) {
    m.doc() = "capmesh: CAD surface meshing through plugins (libcapmesh)";
    g_error = PyErr_NewException("capmesh.Error", PyExc_RuntimeError, nullptr);
    m.attr("Error") = py::handle(g_error);
    m.attr("EXIT_DEGRADED") = 1;
    m.attr("EXIT_BAD_INPUT") = 2;
    m.attr("EXIT_PLUGIN_ERROR") = 3;
    m.attr("EXIT_MESHING_FAILED") = 4;
    m.attr("EXIT_INTERRUPTED") = 130;

    m.def("open", [](const std::vector<std::string>& dirs) { session(dirs); },
          "Load the plugins, from these folders first; after the first use, load these folders too");
    m.def("plugins", [] { return from_json(session().plugins_json()); },
          "The loaded and the rejected plugins, as `capmesh plugins --json`");

    py::class_<capmesh::Model>(m, "Model")
        .def_property_readonly("path", &capmesh::Model::path)
        .def_property_readonly("kernel", &capmesh::Model::kernel)
        .def("inspect", [](const capmesh::Model& x) { return from_json(x.inspect_json()); },
             "What the model holds, as `capmesh inspect --json`");
    m.def("_load", [](const std::string& path, const std::string& kernel, const std::string& options) {
        return calling([&] { return session().load(path, kernel, options); });
    });

    using M = capmesh::Mesh;
    py::class_<M>(m, "Mesh")
        .def_property_readonly("nodes", [](const M& x) { return rows(x.node_xyz(), 3); })
        .def_property_readonly("triangles", [](const M& x) { return rows(x.triangles(), 3); })
        .def_property_readonly("segments", [](const M& x) { return rows(x.segments(), 2); })
        .def_property_readonly("face_of_triangle", [](const M& x) { return rows(x.face_of_triangle(), 1); })
        .def_property_readonly("edge_of_segment", [](const M& x) { return rows(x.edge_of_segment(), 1); })
        .def_property_readonly("node_dim", [](const M& x) { return rows(x.node_dim(), 1); },
                               "0, 1 or 2: the node lies on a model vertex, edge or face")
        .def_property_readonly("node_entity", [](const M& x) { return rows(x.node_entity(), 1); },
                               "the index of that vertex, edge or face")
        .def_property_readonly("node_param", [](const M& x) { return rows(x.node_param(), 2); },
                               "t on an edge (second column 0), (u, v) on a face, unused on a vertex")
        .def_property_readonly("gamma", [](const M& x) { return rows(x.gamma(), 1); },
                               "each triangle's gamma (2 inradius / circumradius, 1 for equilateral)")
        .def_property_readonly("report", [](const M& x) { return from_json(x.report_json()); })
        .def_property_readonly("degraded", &M::degraded)
        .def_property_readonly("messages", &M::messages,
                               "what the command line would say on stderr (defects, missing faces, the verdict)")
        .def("write",
             [](const M& x, const fs::path& path, const std::string& format, bool parametric) {
                 calling([&] {
                     x.write(path.string(), format, parametric);
                     return 0;
                 });
             },
             py::arg("path"), py::arg("format") = "", py::arg("parametric") = false,
             "Write the mesh atomically; the format from the extension or by name");
    m.def("_mesh", &mesh);
    m.def("_make_model_text", [](const std::string& kind, const std::string& params_json, const std::string& kernel) {
        return py::bytes(calling([&] { return session().make_model_text(kind, params_json, kernel); }));
    });
}
