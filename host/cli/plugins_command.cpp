#include "plugins_command.h"
#include "plugin_listing.h"

#include "build_info.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>

namespace capmesh::host {

namespace {

std::string join(const std::vector<std::string>& items, const char* sep) {
    std::string text;
    for (const auto& item : items) text += (text.empty() ? "" : sep) + item;
    return text;
}

std::string abi_text(const capmesh_abi_version& v) { return std::to_string(v.major) + "." + std::to_string(v.minor); }

}  // namespace

void print_plugins_table(const PluginRegistry& registry, std::ostream& out) {
    size_t id_width = 2, name_width = 4;
    for (const auto& p : registry.plugins()) {
        id_width = std::max(id_width, p.id().size());
        name_width = std::max(name_width, p.name().size());
    }
    if (registry.plugins().empty()) out << "no plugins loaded\n";
    else
        out << std::left << std::setw(int(id_width)) << "ID" << "  " << std::setw(int(name_width)) << "NAME"
            << "  KIND    VERSION  ABI  CAPABILITIES / PATH\n";
    for (const auto& p : registry.plugins()) {
        const auto* d = p.descriptor;
        out << std::left << std::setw(int(id_width)) << d->id << "  " << std::setw(int(name_width)) << d->name << "  "
            << std::setw(6) << plugin_kind_name(d->kind) << "  " << std::setw(7) << d->version << "  "
            << std::setw(3) << abi_text(p.plugin->abi) << "  " << join(capability_names(d->kind, d->capabilities), ",")
            << "\n" << std::string(id_width + name_width + 30, ' ') << p.path.string() << "\n";
    }
    if (!registry.rejected().empty()) {
        out << "\nrejected:\n";
        for (const auto& r : registry.rejected()) out << "  " << r.path.string() << ": " << r.reason << "\n";
    }
}

void print_plugins_json(const PluginRegistry& registry, std::ostream& out) { out << plugins_json(registry).dump(2) << "\n"; }

}  // namespace capmesh::host
