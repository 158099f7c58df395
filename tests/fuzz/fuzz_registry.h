// The plugins the fuzz targets drive, loaded once from the build's plugin
// folder and kept for the whole run (never destroyed: plugins stay loaded).
#pragma once

#include "host_services.h"
#include "plugin_registry.h"

namespace capmesh::fuzz {

inline host::PluginRegistry& registry() {
    static auto* services = new host::HostServices;
    static auto* r = [] {
        auto* reg = new host::PluginRegistry(services->table());
        reg->load_directory(CAPMESH_FUZZ_PLUGIN_DIR);
        return reg;
    }();
    return *r;
}

}  // namespace capmesh::fuzz
