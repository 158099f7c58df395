// Job files (schemas/job.schema.json): reading one, checking it against the
// schema and against what is loaded (plugins, files, folders), and turning
// it into a MeshRun. Every problem is one line naming the job file and the
// JSON pointer of the offending value.
#pragma once

#include "plugin_registry.h"
#include "run_job.h"

#include <stdexcept>
#include <string>

namespace capmesh::host {

class JobError : public std::runtime_error {
public:
    JobError(int code, const std::string& what) : std::runtime_error(what), exit_code(code) {}
    int exit_code;
};

struct Job {
    MeshRun run;
    std::string log_level;  // empty: the command line's
};

// Throws JobError ("<job>: <pointer>: <what>").
Job load_job(const std::string& path, const PluginRegistry& registry);
// The same for a job's text; `path` names it and anchors its relative paths.
Job load_job_text(const std::string& text, const std::string& path, const PluginRegistry& registry);

}  // namespace capmesh::host
