// `--isolate`: run a run's plugin work in a forked child process, so that a
// plugin that crashes, aborts or hangs costs the run but not the host.
#pragma once

#include "run_outcome.h"

#include <functional>
#include <string>

namespace capmesh::host {

// Forks, runs `work` in the child and returns the outcome it sent back. When
// the child dies (a signal, an exit without a result) the returned outcome
// has exit code kExitPluginError; when it outlives `deadline_s` (> 0) it is
// killed and the exit code is kExitMeshingFailed. In both cases one line
// starting with `where` has been printed on stderr.
RunOutcome run_isolated(const std::function<RunOutcome()>& work, const std::string& where, double deadline_s);

}  // namespace capmesh::host
