#include "check.h"

namespace capmesh::mesher {

void check_failed(const char* condition, const char* file, int line, const std::string& message) {
    std::string name = file;
    const size_t slash = name.find_last_of('/');
    if (slash != std::string::npos) name = name.substr(slash + 1);
    throw CheckFailure(name + ":" + std::to_string(line) + ": check failed: " + condition +
                       (message.empty() ? "" : ": " + message));
}

}  // namespace capmesh::mesher
