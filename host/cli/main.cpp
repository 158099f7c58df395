// The `capmesh` command line: parses options and dispatches to one subcommand.
#include "build_info.h"
#include "cli_context.h"
#include "exit_codes.h"
#include "check_kernel_command.h"
#include "inspect_command.h"
#include "make_model_command.h"
#include "mesh_command.h"
#include "option_checks.h"
#include "picture_uv_command.h"
#include "plugins_command.h"
#include "progress_display.h"

#include <capmesh/common.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

using namespace capmesh::host;

namespace {

// Ctrl-C asks the running job to stop (through the cancellation host
// service); a second Ctrl-C kills the process the default way.
capmesh::Session* g_session = nullptr;
extern "C" void on_interrupt(int) {
    if (g_session) g_session->request_cancel();
    std::signal(SIGINT, SIG_DFL);
}

// What a run says, where the command would have said it.
int print_result(const capmesh::RunResult& r) {
    std::fputs(r.summary.c_str(), stdout);
    std::fflush(stdout);
    std::fputs(r.messages.c_str(), stderr);
    return r.exit_code;
}

}  // namespace

int main(int argc, char** argv) {
#if defined(__GLIBC__)
    // Arrays of 1 MB and more are mapped on their own and given back when
    // freed. glibc otherwise raises this threshold after the first such free,
    // and later large arrays come from the heap, whose freed memory stays
    // resident: the peak RSS of one 10^6-triangle run varied between 187 and
    // 215 MB from run to run.
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
    CLI::App app{"capmesh: surface meshing through CAD-kernel and mesher plugins"};
    app.set_version_flag("--version",
                         std::string("capmesh ") + kCapmeshVersion + " (plugin ABI " +
                             std::to_string(CAPMESH_ABI_MAJOR) + "." + std::to_string(CAPMESH_ABI_MINOR) + ")");
    app.require_subcommand(0, 1);
    app.fallthrough();  // global options may also follow the subcommand

    GlobalOptions global;
    app.add_option("--plugin-dir", global.plugin_dirs, "Also load plugins from this folder (repeatable; searched first)");
    app.add_flag("--no-default-plugins", global.no_default_plugins, "Do not load the bundled plugins");
    app.add_flag("-v,--verbose", global.verbosity, "More log output (repeatable)");
    app.add_flag("-q,--quiet", global.quiet, "Only errors; no progress display");
    app.add_option("--log-file", global.log_file, "Also write the full log to this file");
    app.add_flag("--isolate", global.isolate,
                 "mesh and run: do the plugin work in a child process, so a crashing plugin ends the run with exit 3, not the host");

    bool json = false;
    auto* plugins = app.add_subcommand("plugins", "List the loaded plugins and the ones rejected, with reasons");
    plugins->add_flag("--json", json, "Print JSON instead of a table");

    MakeModelOptions make_model;
    auto* make = app.add_subcommand("make-model", "Write one of a kernel's analytic models (e.g. the NURBS primitives)");
    make->add_option("kind", make_model.kind, "The kind of model (see --list)");
    make->add_option("-o,--output", make_model.output, "The model file to write");
    make->add_option("--kernel", make_model.kernel, "The kernel that makes it")->capture_default_str();
    make->add_flag("--list", make_model.list, "List the kinds and their parameters");
    make->allow_extras();  // --NAME VALUE parameters of the kind
    make->fallthrough(false);

    std::string model_path, kernel_name, kernel_options;
    bool inspect_json = false;
    auto* inspect = app.add_subcommand("inspect", "Describe a model's topology, geometry and singularities");
    inspect->add_option("model", model_path, "The model file")->required();
    inspect->add_option("--kernel", kernel_name, "Kernel id or name (default: by the file's extension)");
    inspect->add_option("--kernel-options", kernel_options, "Kernel options as a JSON object, e.g. '{\"heal\": false}'");
    inspect->add_flag("--json", inspect_json, "Print JSON");

    bool check_json = false;
    auto* check = app.add_subcommand("check-kernel", "Run the kernel conformance checks on a model");
    check->add_option("model", model_path, "The model file")->required();
    check->add_option("--kernel", kernel_name, "Kernel id or name (default: by the file's extension)");
    check->add_option("--kernel-options", kernel_options, "Kernel options as a JSON object");
    check->add_flag("--json", check_json, "Print JSON");

    MeshCommandOptions mesh_options;
    auto* mesh = app.add_subcommand("mesh", "Mesh a model file and write the mesh (MSH 4.1/2.2, VTU, STL, OBJ)");
    mesh->add_option("model", mesh_options.model, "The model file")->required();
    mesh->add_option("-o,--output", mesh_options.output, "The mesh file to write (.msh, .vtu, .stl, .obj)")->required();
    mesh->add_option("--format", mesh_options.format,
                     "msh41, msh41-binary, msh22, vtu, stl, stl-ascii or obj (default: from the extension)");
    mesh->add_flag("--msh-parametric", mesh_options.msh_parametric,
                   "MSH 4.1: nodes on edges and faces also carry their parametric coordinates (t, or u v)");
    mesh->add_option("--size", mesh_options.size, "Target element size (default: bounding-box diagonal / 50)")
        ->check(finite_number(0));
    mesh->add_option("--min-size", mesh_options.min_size, "Smallest element size (default: the size / 100)")->check(finite_number(0));
    mesh->add_option("--max-size", mesh_options.max_size, "Largest element size")->check(finite_number(0));
    mesh->add_option("--gradation", mesh_options.gradation, "How fast sizes may grow away from small features (>= 1)")
        ->check(finite_number(1, true));
    mesh->add_option("--threads", mesh_options.threads, "Threads for meshing faces")->capture_default_str()->check(whole_number(1, 1024));
    mesh->add_flag("--strict", mesh_options.strict, "A degraded mesh is a failure: write nothing and exit 4");
    mesh->add_option("--kernel", mesh_options.kernel, "Kernel id or name (default: by the file's extension)");
    mesh->add_option("--kernel-options", mesh_options.kernel_options, "Kernel options as a JSON object");
    mesh->add_option("--mesher", mesh_options.mesher, "Mesher id or name")->capture_default_str();
    mesh->add_option("--mesher-options", mesh_options.mesher_options, "Mesher parameters as a JSON object");
    mesh->add_option("--report", mesh_options.report, "Write the quality report (JSON) to this file");
    mesh->add_option("--max-triangles", mesh_options.max_triangles,
                     "Refuse before meshing when about more triangles would be made")->capture_default_str()->check(finite_number(0));
    mesh->add_option("--time-limit", mesh_options.time_limit_s, "Stop after this many seconds (nothing written, exit 4)")
        ->check(finite_number(0));
    mesh->add_option("--picture", mesh_options.pictures, "Draw the mesh, coloured by quality, to FILE.svg or FILE.png (repeatable)");
    mesh->add_option("--zoom", mesh_options.zoom, "X,Y,Z,R: the pictures show only the triangles within R of (X, Y, Z)")
        ->delimiter(',')
        ->expected(4)
        ->check(finite_number());
    mesh->add_option("--param", mesh_options.params, "One mesher parameter, KEY=VALUE (repeatable)");

    std::string job_path;
    auto* run = app.add_subcommand("run", "Run a JSON job file (schemas/job.schema.json)");
    run->add_option("job", job_path, "The job file")->required();
    auto* validate = app.add_subcommand("validate", "Check a job file without meshing");
    validate->add_option("job", job_path, "The job file")->required();

    PictureUvOptions uv_options;
    auto* uv = app.add_subcommand("picture-uv", "Draw one face's mesh in its parametric plane (SVG)");
    uv->add_option("model", uv_options.model, "The model file")->required();
    uv->add_option("--face", uv_options.face, "The face index")->required();
    uv->add_option("-o,--output", uv_options.output, "The picture to write (.svg)")->required();
    uv->add_option("--size", uv_options.size, "Target element size (default: bounding-box diagonal / 50)")->check(finite_number(0));
    uv->add_option("--kernel", uv_options.kernel, "Kernel id or name (default: by the file's extension)");
    uv->add_option("--kernel-options", uv_options.kernel_options, "Kernel options as a JSON object");
    uv->add_option("--mesher", uv_options.mesher, "Mesher id or name")->capture_default_str();
    uv->add_option("--param", uv_options.params, "One mesher parameter, KEY=VALUE (repeatable)");
    uv->add_option("--window", uv_options.window, "U0,U1,V0,V1: draw only that part of the parametric plane")
        ->delimiter(',')
        ->expected(4)
        ->check(finite_number());

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "capmesh: " << e.what() << " (see capmesh --help)\n";
        return kExitBadInput;
    }

    try {
        configure_logging(global);
        // The library does the work; the developer commands below the
        // library's (check-kernel, picture-uv) use the host directly.
        capmesh::SessionOptions where;
        where.plugin_dirs = global.plugin_dirs;
        where.bundled = !global.no_default_plugins;
        const bool uses_library = plugins->parsed() || make->parsed() || inspect->parsed() || mesh->parsed() ||
                                  run->parsed() || validate->parsed();
        std::optional<capmesh::Session> session;
        if (uses_library) session.emplace(where);
        g_session = session ? &*session : nullptr;
        std::signal(SIGINT, on_interrupt);
        ProgressDisplay progress(!global.quiet && stderr_is_terminal());
        const capmesh::ProgressFn show = [&progress](double f, const std::string& stage) {
            progress.update(f, stage);
            return true;
        };
        if (plugins->parsed()) {
            const auto listing = nlohmann::json::parse(session->plugins_json());
            if (json) std::cout << listing.dump(2) << "\n";
            else print_plugins_table(listing, std::cout);
            return kExitOk;
        }
        if (make->parsed()) {
            make_model.params = make->remaining();
            return run_make_model(*session, make_model);
        }
        if (inspect->parsed()) {
            try {
                const auto report = nlohmann::json::parse(session->load(model_path, kernel_name, kernel_options).inspect_json());
                if (inspect_json) std::cout << report.dump(2) << "\n";
                else print_inspection(report, std::cout);
                return kExitOk;
            } catch (const capmesh::Error& e) {
                std::cerr << e.what() << "\n";
                return e.exit_code();
            }
        }
        if (mesh->parsed()) {
            mesh_options.isolate = global.isolate;
            return print_result(run_mesh(*session, mesh_options, show));
        }
        if (validate->parsed()) return print_result(session->validate_job(job_path));
        if (run->parsed()) {
            capmesh::RunResult result = session->run_job(job_path, show, global.isolate, global.verbosity == 0);
            if (global.quiet) result.summary.clear();  // a job's outputs are its files
            return print_result(result);
        }
        HostServices services;
        if (check->parsed()) {
            auto registry = load_plugins(global, services);
            try {
                auto model = load_model(*registry, model_path, kernel_name, kernel_options);
                const auto results = check_kernel(capmesh::KernelView(model->k(), model->model()));
                return report_checks(*model, model_path, results, check_json, std::cout);
            } catch (const LoadError& e) {
                std::cerr << "capmesh: " << e.what() << "\n";
                return e.exit_code;
            }
        }
        if (uv->parsed()) {
            auto registry = load_plugins(global, services);
            return run_picture_uv(*registry, uv_options, services.table());
        }
        std::cerr << "capmesh: a subcommand is required (see capmesh --help)\n";
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "capmesh: error: " << e.what() << "\n";
        return kExitPluginError;
    }
}
