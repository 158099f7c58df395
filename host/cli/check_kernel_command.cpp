#include "check_kernel_command.h"

#include "exit_codes.h"

#include <nlohmann/json.hpp>

#include <iomanip>

namespace capmesh::host {

namespace {
const char* status_name(CheckResult::Status s) {
    return s == CheckResult::kPass ? "pass" : s == CheckResult::kFail ? "fail" : "skip";
}
}  // namespace

int report_checks(const LoadedModel& model, const std::string& path, const std::vector<CheckResult>& results,
                  bool json, std::ostream& out) {
    int passed = 0, failed = 0, skipped = 0;
    for (const auto& r : results) {
        passed += r.status == CheckResult::kPass;
        failed += r.status == CheckResult::kFail;
        skipped += r.status == CheckResult::kSkip;
    }
    if (json) {
        nlohmann::json doc = {{"file", path}, {"kernel", std::string(model.plugin().id())}, {"checks", nlohmann::json::array()}};
        for (const auto& r : results) {
            nlohmann::json c = {{"name", r.name},       {"description", r.description}, {"status", status_name(r.status)},
                                {"samples", r.samples}, {"limit", r.limit},             {"unit", r.unit}};
            if (r.status != CheckResult::kSkip) {
                c["worst"] = std::isfinite(r.worst) ? nlohmann::json(r.worst) : nlohmann::json("inf");
                c["where"] = r.where;
            }
            if (!r.note.empty()) c["note"] = r.note;
            doc["checks"].push_back(c);
        }
        doc["passed"] = passed;
        doc["failed"] = failed;
        doc["skipped"] = skipped;
        out << doc.dump(2) << "\n";
    } else {
        out << "check-kernel " << path << " (kernel " << model.plugin().id() << ")\n";
        for (const auto& r : results) {
            out << "  " << (r.status == CheckResult::kPass ? "PASS" : r.status == CheckResult::kFail ? "FAIL" : "skip")
                << "  " << std::left << std::setw(24) << r.name;
            if (r.status == CheckResult::kSkip) {
                out << r.note << "\n";
                continue;
            }
            out << std::setprecision(3) << "worst " << r.worst << " " << r.unit << " (limit " << r.limit << ") at "
                << r.where << ", " << r.samples << " samples\n";
        }
        out << "checks: " << passed << " passed, " << failed << " failed, " << skipped << " skipped\n";
    }
    return failed ? kExitPluginError : kExitOk;
}

}  // namespace capmesh::host
