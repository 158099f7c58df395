// The mesher's invariants: CAPMESH_CHECK throws CheckFailure when one is
// broken. Inside a face's meshing that fails the face with the message (the
// plugin catches every exception at its C boundary), never the host.
#pragma once

#include <stdexcept>
#include <string>

namespace capmesh::mesher {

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
