// Process exit codes of the `capmesh` CLI. Documented in README.md; scripts rely on them.
#pragma once

namespace capmesh::host {

enum ExitCode : int {
    kExitOk = 0,              // success
    kExitDegraded = 1,        // a mesh was written but is degraded or incomplete
    kExitBadInput = 2,        // bad command line, job, model or option
    kExitPluginError = 3,     // a plugin is missing, failed to load or crashed
    kExitMeshingFailed = 4,   // the mesher produced no usable mesh
    kExitNotImplemented = 64, // the subcommand exists but is not implemented yet
    kExitInterrupted = 130,   // SIGINT or a cancellation
};

}  // namespace capmesh::host
