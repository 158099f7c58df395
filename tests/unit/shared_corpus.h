// The public CAD corpus beside the checkout (../shared/geometry). Test cases
// that read it start with CAPMESH_SKIP_WITHOUT_CORPUS: without it they print
// "SKIPPED: ..." with the reason and end, and CTest counts them as skipped
// (SKIP_REGULAR_EXPRESSION in tests/areas/unit_tests.cmake), so the suite
// passes on a bare clone and says what it did not test.
#pragma once

#include <filesystem>
#include <iostream>

namespace capmesh::test {

inline std::filesystem::path shared_geometry() {
    return std::filesystem::path(CAPMESH_SOURCE_DIR).parent_path() / "shared" / "geometry";
}

}  // namespace capmesh::test

#define CAPMESH_SKIP_WITHOUT(where)                                                                        \
    do {                                                                                                  \
        if (!std::filesystem::exists(where)) {                                                             \
            std::cout << "SKIPPED: needs " << std::filesystem::path(where).string()                        \
                      << " (the shared CAD corpus beside the checkout), which is missing" << std::endl;   \
            return;                                                                                       \
        }                                                                                                 \
    } while (0)

#define CAPMESH_SKIP_WITHOUT_CORPUS() CAPMESH_SKIP_WITHOUT(::capmesh::test::shared_geometry())
