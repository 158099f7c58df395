// `capmesh check-kernel MODEL [--kernel ID] [--json]`: runs the conformance
// suite on a model and exits non-zero (3) when any check fails.
#pragma once

#include "kernel_conformance.h"
#include "model_loader.h"

#include <ostream>

namespace capmesh::host {

// Prints the results; returns the exit code (0 all passed or skipped, 3 otherwise).
int report_checks(const LoadedModel& model, const std::string& path, const std::vector<CheckResult>& results,
                  bool json, std::ostream& out);

}  // namespace capmesh::host
