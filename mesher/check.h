// Internal consistency checks of the mesher, with a switchable outcome: abort
// (the default, for production runs that must not continue on a broken
// invariant) or throw (tests, which want to see the failure as an exception).
#pragma once

#include <stdexcept>
#include <string>

namespace capmesh::mesher {

enum class CheckMode { kAbort, kThrow };

void set_check_mode(CheckMode mode);
CheckMode check_mode();

class CheckFailure : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

[[noreturn]] void check_failed(const char* condition, const char* file, int line, const std::string& message);

}  // namespace capmesh::mesher

// An invariant that always holds, cheap enough to test in release builds.
#define CAPMESH_CHECK(condition, message)                                                           \
    do {                                                                                            \
        if (!(condition)) ::capmesh::mesher::check_failed(#condition, __FILE__, __LINE__, (message)); \
    } while (false)
