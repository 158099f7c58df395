#include "host_services.h"

#include "build_info.h"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace capmesh::host {

HostServices::HostServices() {
    table_.struct_size = sizeof(capmesh_host);
    table_.abi = {CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR};
    table_.host_name = "capmesh";
    table_.host_version = kCapmeshVersion;
    table_.host_data = this;
    table_.log = &log_slot;
    table_.progress = &progress_slot;
    table_.is_cancelled = &is_cancelled_slot;
}

void HostServices::log_slot(const capmesh_host*, capmesh_log_level level, const char* message) {
    if (!message) return;
    switch (level) {
        case CAPMESH_LOG_TRACE: spdlog::trace("{}", message); break;
        case CAPMESH_LOG_DEBUG: spdlog::debug("{}", message); break;
        case CAPMESH_LOG_INFO: spdlog::info("{}", message); break;
        case CAPMESH_LOG_WARN: spdlog::warn("{}", message); break;
        default: spdlog::error("{}", message); break;
    }
}

void HostServices::progress_slot(const capmesh_host* host, double fraction, const char* stage) {
    auto* self = static_cast<HostServices*>(host->host_data);
    if (!self->progress_) return;
    if (!(fraction >= 0)) fraction = 0;  // also catches NaN
    self->progress_(std::min(fraction, 1.0), stage ? stage : "");
}

int32_t HostServices::is_cancelled_slot(const capmesh_host* host) {
    return static_cast<const HostServices*>(host->host_data)->cancelled() ? 1 : 0;
}

}  // namespace capmesh::host
