// The capmesh_host table the host hands to plugins: logging through spdlog,
// progress to a callback, and cancellation from a flag (set by SIGINT or a limit).
#pragma once

#include <capmesh/host.h>

#include <atomic>
#include <functional>
#include <string>

namespace capmesh::host {

class HostServices {
public:
    using ProgressFn = std::function<void(double fraction, const std::string& stage)>;

    HostServices();
    HostServices(const HostServices&) = delete;
    HostServices& operator=(const HostServices&) = delete;

    const capmesh_host* table() const { return &table_; }

    void set_progress(ProgressFn fn) { progress_ = std::move(fn); }
    void request_cancel() { cancelled_.store(true, std::memory_order_relaxed); }
    bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
    // For a caller that runs again after a cancelled run (the Python module).
    void reset_cancel() { cancelled_.store(false, std::memory_order_relaxed); }

private:
    static void log_slot(const capmesh_host* host, capmesh_log_level level, const char* message);
    static void progress_slot(const capmesh_host* host, double fraction, const char* stage);
    static int32_t is_cancelled_slot(const capmesh_host* host);

    capmesh_host table_{};
    ProgressFn progress_;
    std::atomic<bool> cancelled_{false};
};

}  // namespace capmesh::host
