#include "plugin_listing.h"

#include "build_info.h"

#include <nlohmann/json.hpp>

namespace capmesh::host {

namespace {

std::string abi_text(const capmesh_abi_version& v) { return std::to_string(v.major) + "." + std::to_string(v.minor); }

}  // namespace

nlohmann::json plugins_json(const PluginRegistry& registry) {
    nlohmann::json doc;
    doc["host"] = {{"version", kCapmeshVersion}, {"abi", abi_text({CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR})}};
    doc["plugins"] = nlohmann::json::array();
    for (const auto& p : registry.plugins()) {
        const auto* d = p.descriptor;
        nlohmann::json entry = {
            {"id", d->id},
            {"name", d->name},
            {"kind", plugin_kind_name(d->kind)},
            {"version", d->version},
            {"description", d->description ? d->description : ""},
            {"abi", abi_text(p.plugin->abi)},
            {"capabilities", capability_names(d->kind, d->capabilities)},
            {"path", p.path.string()},
        };
        if (p.kernel) {
            std::vector<std::string> extensions;
            if (p.kernel->file_extensions)
                for (const char* const* e = p.kernel->file_extensions; *e; ++e) extensions.emplace_back(*e);
            entry["file_extensions"] = extensions;
            static const char* levels[] = {"serial", "per-model", "concurrent-queries"};
            entry["thread_safety"] = levels[p.kernel->thread_safety];
        }
        doc["plugins"].push_back(std::move(entry));
    }
    doc["rejected"] = nlohmann::json::array();
    for (const auto& r : registry.rejected())
        doc["rejected"].push_back({{"path", r.path.string()}, {"reason", r.reason}});
    return doc;
}

}  // namespace capmesh::host
