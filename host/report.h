// The quality report of one meshing run (schemas/report.schema.json): what was
// meshed, with what, how long it took, and the quality overall and per face,
// measured by the host's own evaluator.
#pragma once

#include "mesh_quality.h"

#include <nlohmann/json.hpp>

#include <string>

namespace capmesh::host {

struct RunInfo {
    std::string model, kernel, mesher;
    double size = 0;        // the global target size
    double seconds = 0;     // wall time of the mesher
    int threads = 1;
    std::string status;     // "ok", "degraded" or "failed"
    std::string message;    // the mesher's summary
};

// `singularities`: what the kernel reports (null when it reports none); each
// entry gets the number of semi-structured layers the mesher built there.
nlohmann::json make_report(const RunInfo& run, const MeshQuality& q, const MeshData& mesh,
                           const nlohmann::json& singularities = nullptr);

// The short table the CLI prints at the end of a run.
std::string summary_table(const RunInfo& run, const MeshQuality& q);

}  // namespace capmesh::host
