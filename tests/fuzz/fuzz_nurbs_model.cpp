// Fuzz target: the NURBS model reader. Any text must be either a valid model
// or one ModelError line; nothing else may escape, crash or hang.
#include "model_io.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const capmesh::nurbs::Model m = capmesh::nurbs::read_model(text, "fuzz.json");
        // A model that was accepted must survive a write and read back.
        (void)capmesh::nurbs::read_model(capmesh::nurbs::write_model(m).dump(), "rewritten.json");
    } catch (const capmesh::nurbs::ModelError& e) {
        const std::string what = e.what();
        if (what.find('\n') != std::string::npos || what.rfind("fuzz.json: ", 0) != 0) {
            std::fprintf(stderr, "a model error is not one line naming the file: %s\n", e.what());
            std::abort();
        }
    }
    return 0;
}
