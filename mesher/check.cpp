#include "check.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace capmesh::mesher {

namespace {
std::atomic<CheckMode> g_mode{CheckMode::kAbort};
}

void set_check_mode(CheckMode mode) { g_mode.store(mode); }
CheckMode check_mode() { return g_mode.load(); }

void check_failed(const char* condition, const char* file, int line, const std::string& message) {
    const std::string text = std::string(file) + ":" + std::to_string(line) + ": check failed: " + condition +
                             (message.empty() ? "" : ": " + message);
    if (g_mode.load() == CheckMode::kThrow) throw CheckFailure(text);
    std::fprintf(stderr, "capmesh mesher: %s\n", text.c_str());
    std::abort();
}

}  // namespace capmesh::mesher
