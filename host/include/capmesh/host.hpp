// capmesh as a C++ library (libcapmesh): open the plugins, load a model,
// inspect it, mesh it, read the mesh as arrays, judge it, write it. The
// `capmesh` command and the Python module run the same code.
//
//     capmesh::Session session;                        // the bundled plugins, CAPMESH_PLUGIN_PATH
//     capmesh::Model model = session.load("part.step");
//     capmesh::MeshSettings settings;
//     settings.sizes_json = R"({"global": 2.0})";
//     capmesh::Mesh mesh = session.mesh(model, settings);
//     mesh.write("part.vtu");
//
// Errors throw capmesh::Error with the command line's one-line message and
// exit code (2 bad input, 3 plugin, 4 meshing failed, 130 interrupted). A
// degraded mesh is returned (degraded() is true, messages() says why)
// unless `strict`. Thread rule: one Session, and what it returns, is used
// from one thread at a time; the meshing itself uses `threads`.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(_WIN32)
#define CAPMESH_CXX_API __declspec(dllexport)
#else
#define CAPMESH_CXX_API __attribute__((visibility("default")))
#endif

namespace capmesh {

class CAPMESH_CXX_API Error : public std::runtime_error {
public:
    Error(const std::string& message, int exit_code) : std::runtime_error(message), exit_code_(exit_code) {}
    int exit_code() const { return exit_code_; }

private:
    int exit_code_;
};

// Called as a run goes (fraction in [0, 1], the stage), from any thread, one
// call at a time; returning false stops the run (Error, or exit code 130).
using ProgressFn = std::function<bool(double fraction, const std::string& stage)>;

struct MeshSettings {
    std::string mesher = "afront";     // plugin id or short name
    std::string parameters_json = "{}";  // the mesher's own parameters
    std::string sizes_json = "{}";       // the job's sizes block: {"global": h, "min": ..., "faces": ...}
    int threads = 1;
    bool strict = false;                 // a degraded mesh throws instead
    double max_triangles = 50e6;         // refused before meshing above this estimate
    double time_limit_s = 0;             // > 0: stop after this long (Error, exit code 4)
    ProgressFn progress;
};

class CAPMESH_CXX_API Model {
public:
    const std::string& path() const;
    std::string kernel() const;        // the kernel plugin's id
    std::string inspect_json() const;  // as `capmesh inspect --json`

    struct Impl;
    explicit Model(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
    const std::shared_ptr<Impl>& impl() const { return impl_; }

private:
    std::shared_ptr<Impl> impl_;
};

// Node classification: on a model vertex (0), edge (1) or face (2).
class CAPMESH_CXX_API Mesh {
public:
    size_t node_count() const;
    size_t triangle_count() const;
    size_t segment_count() const;
    std::vector<double> node_xyz() const;            // 3 per node
    std::vector<int32_t> node_dim() const;           // 0, 1, 2
    std::vector<int32_t> node_entity() const;        // the vertex, edge or face index
    std::vector<double> node_param() const;          // 2 per node: t (and 0) on an edge, u v on a face
    std::vector<int64_t> triangles() const;          // 3 node indices per triangle
    std::vector<int32_t> face_of_triangle() const;
    std::vector<int64_t> segments() const;           // 2 node indices per segment
    std::vector<int32_t> edge_of_segment() const;
    std::vector<double> gamma() const;               // per triangle, 2 inradius / circumradius
    const std::string& report_json() const;          // the run's report, as `--report`
    bool degraded() const;
    const std::string& messages() const;             // the lines the command would print on stderr
    // Atomically; the format from the extension or by name (msh41,
    // msh41-binary, msh22, vtu, stl, stl-ascii, obj); `parametric` adds
    // MSH 4.1's parametric coordinates.
    void write(const std::string& path, const std::string& format = "", bool parametric = false) const;

    struct Impl;
    explicit Mesh(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

private:
    std::shared_ptr<Impl> impl_;
};

// Where a session finds its plugins, searched in this order.
struct SessionOptions {
    std::vector<std::string> plugin_dirs;  // first
    bool environment = true;               // then the folders of CAPMESH_PLUGIN_PATH (':'-separated)
    bool bundled = true;                   // then the plugins installed beside the library
};

// One file a run writes; `format` by name, or empty for the extension's.
struct RunOutput {
    std::string path;
    std::string format;
    bool parametric = false;  // MSH 4.1 only
};

// A whole run, as `capmesh mesh` does it: load, mesh, judge, and write
// every output, report and picture atomically (all or, on failure, none).
struct RunRequest {
    std::string model, kernel, kernel_options;  // kernel: id, name, or empty (by extension)
    MeshSettings settings;
    std::vector<RunOutput> outputs;
    std::string report;                 // the quality report (JSON) file, or empty
    std::vector<std::string> pictures;  // .svg or .png pictures coloured by quality
    std::vector<double> zoom;           // empty, or X Y Z R: the pictures show that ball only
    bool isolate = false;               // the plugin work in a child process: a crash is exit 3
};

// How a run ended, as the command would say it: the exit code, the summary
// (stdout) and one line per problem, the last saying why it failed (stderr).
struct RunResult {
    int exit_code = 0;
    std::string summary, messages;
};

class CAPMESH_CXX_API Session {
public:
    // Plugins from `plugin_dirs`, then CAPMESH_PLUGIN_PATH, then the ones
    // installed beside the library.
    explicit Session(const std::vector<std::string>& plugin_dirs = {});
    explicit Session(const SessionOptions& options);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    void add_plugin_dir(const std::string& dir);
    std::string plugins_json() const;  // as `capmesh plugins --json`
    Model load(const std::string& path, const std::string& kernel = "", const std::string& options_json = "");
    Mesh mesh(const Model& model, const MeshSettings& settings = {});
    // A kernel's analytic model (`capmesh make-model`): the model text.
    std::string make_model_text(const std::string& kind, const std::string& parameters_json = "{}",
                                const std::string& kernel = "nurbs");
    // The kernel's analytic models: [{"kind", "description", "parameters"}].
    std::string model_catalog_json(const std::string& kernel = "nurbs");

    // A run or a job file (schemas/job.schema.json) from start to written
    // files. A run's problems do not throw: they are in the result. A job's
    // own log level applies unless `job_log_level` is false; `isolate` adds
    // to the job's.
    RunResult run(const RunRequest& request);
    RunResult run_job(const std::string& job_path, const ProgressFn& progress = {}, bool isolate = false,
                      bool job_log_level = true);
    // The job checked against the schema, the plugins and its model, without
    // meshing: summary "<job>: valid (N outputs)".
    RunResult validate_job(const std::string& job_path);
    // Stops the run in progress (Error or exit code 130). Safe from a signal
    // handler and from any thread; a run started later sees it too, until
    // it has ended.
    void request_cancel();

private:
    class ProgressScope;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace capmesh
