#include "plugins_command.h"

#include <algorithm>
#include <iomanip>
#include <string>

namespace capmesh::host {

void print_plugins_table(const nlohmann::json& listing, std::ostream& out) {
    const nlohmann::json& plugins = listing.at("plugins");
    auto text = [](const nlohmann::json& entry, const char* key) { return entry.at(key).get<std::string>(); };
    size_t id_width = 2, name_width = 4;
    for (const auto& p : plugins) {
        id_width = std::max(id_width, text(p, "id").size());
        name_width = std::max(name_width, text(p, "name").size());
    }
    if (plugins.empty()) out << "no plugins loaded\n";
    else
        out << std::left << std::setw(int(id_width)) << "ID" << "  " << std::setw(int(name_width)) << "NAME"
            << "  KIND    VERSION  ABI  CAPABILITIES / PATH\n";
    for (const auto& p : plugins) {
        std::string capabilities;
        for (const auto& c : p.at("capabilities")) capabilities += (capabilities.empty() ? "" : ",") + c.get<std::string>();
        out << std::left << std::setw(int(id_width)) << text(p, "id") << "  " << std::setw(int(name_width)) << text(p, "name")
            << "  " << std::setw(6) << text(p, "kind") << "  " << std::setw(7) << text(p, "version") << "  " << std::setw(3)
            << text(p, "abi") << "  " << capabilities << "\n"
            << std::string(id_width + name_width + 30, ' ') << text(p, "path") << "\n";
    }
    if (!listing.at("rejected").empty()) {
        out << "\nrejected:\n";
        for (const auto& r : listing.at("rejected")) out << "  " << text(r, "path") << ": " << text(r, "reason") << "\n";
    }
}

}  // namespace capmesh::host
