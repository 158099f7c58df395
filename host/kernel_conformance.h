// The kernel conformance suite behind `capmesh check-kernel`: checks that a
// kernel plugin's answers on one model honour the kernel contract
// (api/README.md). Each check reports pass, fail or skip, with the worst
// deviation seen and where it occurred.
#pragma once

#include "geom/kernel_view.h"

#include <string>
#include <vector>

namespace capmesh::host {

struct CheckResult {
    std::string name;         // e.g. "pcurve-on-edge"
    std::string description;  // what it checks, one line
    enum Status { kPass, kFail, kSkip } status = kPass;
    double worst = 0;         // the worst deviation, in the unit `unit` says
    double limit = 0;         // what a pass allows
    std::string unit;         // "relative", "model units", "uv"...
    std::string where;        // the entity and parameters of the worst case
    size_t samples = 0;       // how many cases were checked
    std::string note;         // why skipped, or a detail
};

std::vector<CheckResult> check_kernel(const KernelView& k);

}  // namespace capmesh::host
