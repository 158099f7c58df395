// Fuzz target: the job reader. Any text must give a job or one JobError line
// naming the job file; nothing else may escape, crash or hang.
#include "fuzz_registry.h"
#include "job.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)capmesh::host::load_job_text(text, CAPMESH_FUZZ_JOB_PATH, capmesh::fuzz::registry());
    } catch (const capmesh::host::JobError& e) {
        const std::string what = e.what();
        if (what.find('\n') != std::string::npos || what.rfind(CAPMESH_FUZZ_JOB_PATH ": ", 0) != 0) {
            std::fprintf(stderr, "a job error is not one line naming the job: %s\n", e.what());
            std::abort();
        }
    }
    return 0;
}
