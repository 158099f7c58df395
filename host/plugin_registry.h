// The plugin registry: loads capmesh plugins from shared libraries, negotiates
// the ABI, validates their tables, and looks them up by id or short name.
// A plugin that fails any check is unloaded and listed with its reason; it
// never stops the others from loading.
#pragma once

#include <capmesh/kernel.h>
#include <capmesh/mesher.h>
#include <capmesh/plugin.h>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace capmesh::host {

// The tables are the registry's own copies of the plugin's, each of this
// host's size: the slots a plugin built for an older minor did not know are
// NULL there, so "NULL" is the one test for "absent" however old the plugin.
struct LoadedPlugin {
    std::filesystem::path path;
    const capmesh_plugin* plugin = nullptr;
    const capmesh_plugin_descriptor* descriptor = nullptr;
    const capmesh_kernel* kernel = nullptr;  // set for kernel plugins
    const capmesh_mesher* mesher = nullptr;  // set for mesher plugins
    void* handle = nullptr;                  // from dlopen, owned by the registry
    std::shared_ptr<const void> tables;      // owns the copies above

    std::string_view id() const { return descriptor->id; }
    std::string_view name() const { return descriptor->name; }
};

struct RejectedPlugin {
    std::filesystem::path path;
    std::string reason;  // one line, no trailing period
};

class PluginRegistry {
public:
    // `host` is handed to every plugin's init(); it must outlive the registry.
    explicit PluginRegistry(const capmesh_host* host);
    ~PluginRegistry();  // deinit() and dlclose() every plugin, last loaded first
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;

    // Loads every `*.so` file of `dir`, in name order. A missing folder is
    // not an error (it is simply empty).
    void load_directory(const std::filesystem::path& dir);
    // Loads one file. Returns true if it was accepted.
    bool load_file(const std::filesystem::path& file);

    const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
    const std::vector<RejectedPlugin>& rejected() const { return rejected_; }

    // By reverse-DNS id or short name; kind 0 matches any kind. nullptr if none.
    const LoadedPlugin* find(std::string_view id_or_name, capmesh_plugin_kind kind = 0) const;
    // The first kernel that lists `extension` (lower case, without dot).
    const LoadedPlugin* kernel_for_extension(std::string_view extension) const;

private:
    std::string try_load(const std::filesystem::path& file, LoadedPlugin& out);

    const capmesh_host* host_;
    std::vector<LoadedPlugin> plugins_;
    std::vector<RejectedPlugin> rejected_;
};

// Human-readable names, for listings.
std::string_view plugin_kind_name(capmesh_plugin_kind kind);
std::vector<std::string> capability_names(capmesh_plugin_kind kind, uint64_t capabilities);

}  // namespace capmesh::host
