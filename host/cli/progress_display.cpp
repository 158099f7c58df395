#include "progress_display.h"

#include <cstdio>
#include <unistd.h>

namespace capmesh::host {

bool stderr_is_terminal() { return isatty(STDERR_FILENO) != 0; }

ProgressDisplay::ProgressDisplay(bool enabled) : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

ProgressDisplay::~ProgressDisplay() {
    if (drawn_) std::fprintf(stderr, "\r\033[K");
}

void ProgressDisplay::update(double fraction, const std::string& stage) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1)) return;
    if (stage == last_stage_ && now - last_ < std::chrono::milliseconds(100) && fraction < 1) return;
    last_ = now;
    last_stage_ = stage;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth + 0.5);
    std::string bar(static_cast<size_t>(kWidth), ' ');
    for (int i = 0; i < filled && i < kWidth; ++i) bar[static_cast<size_t>(i)] = '#';
    std::fprintf(stderr, "\r\033[K%-16s %3d%% [%s]", stage.c_str(), static_cast<int>(fraction * 100 + 0.5), bar.c_str());
    std::fflush(stderr);
    drawn_ = true;
}

}  // namespace capmesh::host
