// What a meshing run computed before anything is written: the mesh, the
// report text and the lines to print. Everything that calls plugin code ends
// in one of these, so `--isolate` can compute it in a child process and hand
// it to the parent as bytes; writing it out needs no plugin.
#pragma once

#include "mesh_data.h"
#include "writers/mesh_output.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace capmesh::host {

struct RunOutcome {
    // kExitOk or kExitDegraded: outputs are to be written. Anything else: the
    // run failed before writing, and its reason was already printed.
    int exit_code = 0;
    MeshData mesh;
    ModelCounts counts;
    std::vector<std::string> face_names;
    std::string report_text;   // the report JSON, when the run asks for one
    std::string stdout_text;   // the summary, printed after the outputs are written
    std::string stderr_text;   // failed faces and the degraded line, printed after the summary
};

// A flat byte image of an outcome, and back. decode returns nothing when the
// bytes are truncated or malformed (a child that died while writing).
std::string encode_outcome(const RunOutcome& outcome);
std::optional<RunOutcome> decode_outcome(const std::string& bytes);

}  // namespace capmesh::host
