// The quality report of one meshing run (schemas/report.schema.json): what was
// meshed, with what, how long it took, and the quality overall and per face,
// measured by the host's own evaluator.
#pragma once

#include "kernel_call_counter.h"
#include "mesh_quality.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace capmesh::host {

struct RunInfo {
    std::string model, kernel, mesher;
    double size = 0;        // the global target size
    double seconds = 0;     // wall time of the mesher
    int threads = 1;
    std::string status;     // "ok", "degraded" or "failed"
    std::string message;    // the mesher's summary
    std::vector<std::string> face_names;  // the kernel's, by face index ("" where it has none)
    std::vector<std::string> sizes_ignored;  // keys of the sizes block the mesher does not honour ("sizes.min")
    std::optional<KernelCallCounts> kernel_calls;          // the mesher's, when they were counted
    std::optional<KernelCallCounts> verdict_kernel_calls;  // the host's measure's
};

// `singularities`: what the kernel reports (null when it reports none); each
// entry gets the number of semi-structured layers the mesher built there.
nlohmann::json make_report(const RunInfo& run, const MeshQuality& q, const MeshData& mesh,
                           const nlohmann::json& singularities = nullptr);

// One line per class of defect: count, name, the worst place (face and
// point) and its figure, e.g. "3 inverted triangles, the worst at face 2
// (wing) (1, 0, 0.5): 171.2 deg against the surface normal".
std::vector<std::string> defect_lines(const RunInfo& run, const MeshQuality& q);

// "kernel calls per triangle: ..." by kind, for -vv.
std::string kernel_calls_line(const KernelCallCounts& c, size_t triangles);

// The short table the CLI prints at the end of a run.
std::string summary_table(const RunInfo& run, const MeshQuality& q);

}  // namespace capmesh::host
