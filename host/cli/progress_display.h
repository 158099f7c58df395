// The progress line on a terminal: "meshing faces  42% [########        ]",
// redrawn in place on stderr at most ten times a second, shown only once a
// run has lasted a second, and only when stderr is a terminal and -q is off.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace capmesh::host {

class ProgressDisplay {
public:
    explicit ProgressDisplay(bool enabled);
    ~ProgressDisplay();  // clears the line
    void update(double fraction, const std::string& stage);

private:
    bool enabled_;
    bool drawn_ = false;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_, last_;
    std::string last_stage_;
};

// True when stderr is a terminal.
bool stderr_is_terminal();

}  // namespace capmesh::host
