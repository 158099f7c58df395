#include "plugin_registry.h"

#include "json_schema_check.h"

#include <nlohmann/json.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <utility>

namespace capmesh::host {
namespace {

namespace fs = std::filesystem;

// The size of each table as ABI 1.0 froze it (tests/abi/frozen_sizes.c):
// when slots are appended in a later minor, a table this small is still
// acceptable.
constexpr uint32_t kPluginSize_1_0 = CAPMESH_PLUGIN_SIZE_1_0;
constexpr uint32_t kDescriptorSize_1_0 = CAPMESH_PLUGIN_DESCRIPTOR_SIZE_1_0;
constexpr uint32_t kKernelSize_1_0 = CAPMESH_KERNEL_SIZE_1_0;
constexpr uint32_t kMesherSize_1_0 = CAPMESH_MESHER_SIZE_1_0;

// The host's copy of a plugin's table: what the plugin wrote, up to the
// smaller of the two sizes; the slots it did not know are NULL. Its
// struct_size is that smaller size, so that a reader with a newer header
// still tests slots by CAPMESH_HAS_SLOT.
template <class T>
T own_copy(const T* from) {
    T copy{};
    const uint32_t n = std::min<uint32_t>(from->struct_size, static_cast<uint32_t>(sizeof(T)));
    std::memcpy(static_cast<void*>(&copy), from, n);
    copy.struct_size = n;
    return copy;
}

struct OwnTables {
    capmesh_plugin plugin{};
    capmesh_plugin_descriptor descriptor{};
    capmesh_kernel kernel{};
    capmesh_mesher mesher{};
};

bool is_reverse_dns(std::string_view id) {
    if (id.empty() || id.find('.') == std::string_view::npos || id.front() == '.' || id.back() == '.')
        return false;
    return std::all_of(id.begin(), id.end(), [](unsigned char c) {
        return std::islower(c) || std::isdigit(c) || c == '.' || c == '-' || c == '_';
    });
}

bool is_short_name(std::string_view name) {
    return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '-' || c == '_';
    });
}

// Returns the name of the first NULL slot among `slots`, or nullptr.
template <size_t N>
const char* first_null(const std::pair<const char*, const void*> (&slots)[N]) {
    for (const auto& [name, ptr] : slots)
        if (ptr == nullptr) return name;
    return nullptr;
}

#define CAPMESH_SLOT(table, slot) std::pair<const char*, const void*>{#slot, reinterpret_cast<const void*>((table)->slot)}

std::string check_kernel(const capmesh_kernel* k, uint64_t caps) {
    if (k->struct_size < kKernelSize_1_0)
        return "kernel table is " + std::to_string(k->struct_size) + " bytes, ABI 1.0 needs " +
               std::to_string(kKernelSize_1_0);
    const std::pair<const char*, const void*> required[] = {
        CAPMESH_SLOT(k, release_model), CAPMESH_SLOT(k, last_error),   CAPMESH_SLOT(k, count),
        CAPMESH_SLOT(k, adjacent),      CAPMESH_SLOT(k, model_info),   CAPMESH_SLOT(k, face_info),
        CAPMESH_SLOT(k, edge_info),     CAPMESH_SLOT(k, coedge_info),  CAPMESH_SLOT(k, eval_vertex),
        CAPMESH_SLOT(k, eval_edge),     CAPMESH_SLOT(k, eval_face),    CAPMESH_SLOT(k, eval_pcurve),
        CAPMESH_SLOT(k, face_normal),   CAPMESH_SLOT(k, project_face), CAPMESH_SLOT(k, project_edge),
        CAPMESH_SLOT(k, bounding_box),  CAPMESH_SLOT(k, tolerance),    CAPMESH_SLOT(k, get_extension),
    };
    if (const char* slot = first_null(required)) return std::string("required kernel slot '") + slot + "' is NULL";
    if (!k->load_file && !k->load_memory) return "kernel has neither 'load_file' nor 'load_memory'";
    if ((caps & CAPMESH_CAP_KERNEL_LOAD_FILE) && !k->load_file)
        return "capability load-file is declared but 'load_file' is NULL";
    if ((caps & CAPMESH_CAP_KERNEL_LOAD_MEMORY) && !k->load_memory)
        return "capability load-memory is declared but 'load_memory' is NULL";
    if ((caps & CAPMESH_CAP_KERNEL_CURVATURE) && (!k->face_curvature || !k->edge_curvature))
        return "capability curvature is declared but 'face_curvature' or 'edge_curvature' is NULL";
    if (k->thread_safety < CAPMESH_THREAD_SERIAL || k->thread_safety > CAPMESH_THREAD_CONCURRENT_QUERIES)
        return "kernel declares an unknown thread-safety level " + std::to_string(k->thread_safety);
    return {};
}

std::string check_mesher(const capmesh_mesher* m) {
    if (m->struct_size < kMesherSize_1_0)
        return "mesher table is " + std::to_string(m->struct_size) + " bytes, ABI 1.0 needs " +
               std::to_string(kMesherSize_1_0);
    const std::pair<const char*, const void*> required[] = {
        CAPMESH_SLOT(m, parameter_schema), CAPMESH_SLOT(m, mesh), CAPMESH_SLOT(m, get_extension)};
    if (const char* slot = first_null(required)) return std::string("required mesher slot '") + slot + "' is NULL";
    // Its parameters are checked against its schema: all of it, or the
    // plugin is refused.
    const char* text = m->parameter_schema();
    const auto schema = nlohmann::json::parse(text ? text : "", nullptr, false);
    if (schema.is_discarded()) return "its parameter schema is not valid JSON";
    if (const auto what = unsupported_keyword(schema))
        return "its parameter schema uses " + *what + ", which capmesh does not check";
    return {};
}

std::string version_text(const capmesh_abi_version& v) {
    return std::to_string(v.major) + "." + std::to_string(v.minor);
}

}  // namespace

PluginRegistry::PluginRegistry(const capmesh_host* host) : host_(host) {}

PluginRegistry::~PluginRegistry() {
    for (auto it = plugins_.rbegin(); it != plugins_.rend(); ++it) {
        it->plugin->deinit();
        dlclose(it->handle);
    }
}

void PluginRegistry::load_directory(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        if (entry.path().extension() == ".so" && !entry.is_directory(ec)) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) load_file(file);
}

bool PluginRegistry::load_file(const fs::path& file) {
    LoadedPlugin loaded;
    std::string reason = try_load(file, loaded);
    if (!reason.empty()) {
        rejected_.push_back({file, std::move(reason)});
        return false;
    }
    plugins_.push_back(std::move(loaded));
    return true;
}

// Every check, in the order a plugin author would want them reported. On
// failure the library is closed again and the reason returned.
std::string PluginRegistry::try_load(const fs::path& file, LoadedPlugin& out) {
    dlerror();
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        std::string text = why ? why : "unknown dlopen error";
        // dlerror() starts with the path; keep only what follows it.
        if (auto pos = text.rfind(": "); pos != std::string::npos) text = text.substr(pos + 2);
        return "not a loadable shared library (" + text + ")";
    }
    auto reject = [&](std::string reason) {
        dlclose(handle);
        return reason;
    };

    void* symbol = dlsym(handle, CAPMESH_ENTRY_SYMBOL);
    if (!symbol) return reject("no entry symbol '" CAPMESH_ENTRY_SYMBOL "'");
    capmesh_entry_fn entry = nullptr;
    static_assert(sizeof(entry) == sizeof(symbol));
    std::memcpy(&entry, &symbol, sizeof(entry));

    const capmesh_abi_version host_abi{CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR};
    const capmesh_plugin* plugin = entry(&host_abi);
    if (!plugin) return reject("the plugin declined this host's ABI " + version_text(host_abi));
    if (plugin->struct_size < kPluginSize_1_0)
        return reject("plugin table is " + std::to_string(plugin->struct_size) + " bytes, ABI 1.0 needs " +
                      std::to_string(kPluginSize_1_0));
    if (plugin->abi.major > CAPMESH_ABI_MAJOR)
        return reject("built for ABI " + version_text(plugin->abi) + ", newer than this host's ABI " +
                      version_text(host_abi));
    if (plugin->abi.major < CAPMESH_ABI_MAJOR)
        return reject("built for ABI " + version_text(plugin->abi) + ", older than this host's ABI " +
                      version_text(host_abi));

    const capmesh_plugin_descriptor* d = plugin->descriptor;
    if (!d) return reject("required slot 'descriptor' is NULL");
    if (d->struct_size < kDescriptorSize_1_0) return reject("descriptor is too small for ABI 1.0");
    if (!d->id) return reject("required descriptor field 'id' is NULL");
    if (!d->name) return reject("required descriptor field 'name' is NULL");
    if (!d->version) return reject("required descriptor field 'version' is NULL");
    if (!is_reverse_dns(d->id))
        return reject(std::string("descriptor id '") + d->id + "' is not a reverse-DNS id like org.example.kernel");
    if (!is_short_name(d->name))
        return reject(std::string("descriptor name '") + d->name +
                      "' is not a short name of letters, digits, '-' and '_'");
    if (!*d->version) return reject("descriptor field 'version' is empty");
    if (d->kind != CAPMESH_PLUGIN_KERNEL && d->kind != CAPMESH_PLUGIN_MESHER)
        return reject("descriptor kind " + std::to_string(d->kind) + " is neither kernel (1) nor mesher (2)");
    const std::pair<const char*, const void*> required[] = {
        CAPMESH_SLOT(plugin, init), CAPMESH_SLOT(plugin, deinit), CAPMESH_SLOT(plugin, get_interface)};
    if (const char* slot = first_null(required)) return reject(std::string("required slot '") + slot + "' is NULL");

    for (const auto& other : plugins_) {
        if (other.id() == d->id)
            return reject(std::string("duplicate id '") + d->id + "', already provided by " + other.path.string());
        if (other.name() == d->name)
            return reject(std::string("duplicate name '") + d->name + "', already used by " + other.path.string());
    }

    char error[512] = "";
    const capmesh_status init = plugin->init(host_, error, sizeof error);
    if (init != CAPMESH_OK) {
        error[sizeof error - 1] = '\0';
        return reject("init failed with status " + std::to_string(init) + (error[0] ? ": " : "") + error);
    }
    auto reject_after_init = [&](std::string reason) {
        plugin->deinit();
        return reject(std::move(reason));
    };

    auto tables = std::make_shared<OwnTables>();
    tables->plugin = own_copy(plugin);
    tables->descriptor = own_copy(d);
    tables->plugin.descriptor = &tables->descriptor;
    out.path = file;
    out.plugin = &tables->plugin;
    out.descriptor = &tables->descriptor;
    out.handle = handle;
    if (d->kind == CAPMESH_PLUGIN_KERNEL) {
        const auto* kernel = static_cast<const capmesh_kernel*>(plugin->get_interface(CAPMESH_KERNEL_INTERFACE));
        if (!kernel) return reject_after_init("kernel plugin has no interface '" CAPMESH_KERNEL_INTERFACE "'");
        tables->kernel = own_copy(kernel);
        if (auto why = check_kernel(&tables->kernel, d->capabilities); !why.empty()) return reject_after_init(why);
        out.kernel = &tables->kernel;
    } else {
        const auto* mesher = static_cast<const capmesh_mesher*>(plugin->get_interface(CAPMESH_MESHER_INTERFACE));
        if (!mesher) return reject_after_init("mesher plugin has no interface '" CAPMESH_MESHER_INTERFACE "'");
        tables->mesher = own_copy(mesher);
        if (auto why = check_mesher(&tables->mesher); !why.empty()) return reject_after_init(why);
        out.mesher = &tables->mesher;
    }
    out.tables = tables;
    return {};
}

const LoadedPlugin* PluginRegistry::find(std::string_view id_or_name, capmesh_plugin_kind kind) const {
    for (const auto& p : plugins_) {
        if (kind != 0 && p.descriptor->kind != kind) continue;
        if (p.id() == id_or_name || p.name() == id_or_name) return &p;
    }
    return nullptr;
}

const LoadedPlugin* PluginRegistry::kernel_for_extension(std::string_view extension) const {
    for (const auto& p : plugins_) {
        if (!p.kernel || !p.kernel->file_extensions) continue;
        for (const char* const* e = p.kernel->file_extensions; *e; ++e)
            if (extension == *e) return &p;
    }
    return nullptr;
}

std::string_view plugin_kind_name(capmesh_plugin_kind kind) {
    switch (kind) {
        case CAPMESH_PLUGIN_KERNEL: return "kernel";
        case CAPMESH_PLUGIN_MESHER: return "mesher";
        default: return "unknown";
    }
}

std::vector<std::string> capability_names(capmesh_plugin_kind kind, uint64_t caps) {
    static const std::pair<uint64_t, const char*> kernel_names[] = {
        {CAPMESH_CAP_KERNEL_LOAD_FILE, "load-file"},
        {CAPMESH_CAP_KERNEL_LOAD_MEMORY, "load-memory"},
        {CAPMESH_CAP_KERNEL_SECOND_DERIV, "second-derivatives"},
        {CAPMESH_CAP_KERNEL_SEEDED_PROJECT, "seeded-projection"},
        {CAPMESH_CAP_KERNEL_CURVATURE, "curvature"},
        {CAPMESH_CAP_KERNEL_SINGULARITIES, "singularities"},
        {CAPMESH_CAP_KERNEL_REGIONS, "regions"},
    };
    static const std::pair<uint64_t, const char*> mesher_names[] = {
        {CAPMESH_CAP_MESHER_SURFACE, "surface"},
        {CAPMESH_CAP_MESHER_PARALLEL, "parallel"},
        {CAPMESH_CAP_MESHER_SINGULARITIES, "singularities"},
    };
    std::vector<std::string> names;
    uint64_t known = 0;
    auto collect = [&](const auto& table) {
        for (const auto& [bit, name] : table) {
            known |= bit;
            if (caps & bit) names.emplace_back(name);
        }
    };
    if (kind == CAPMESH_PLUGIN_KERNEL) collect(kernel_names);
    if (kind == CAPMESH_PLUGIN_MESHER) collect(mesher_names);
    for (int bit = 0; bit < 64; ++bit)
        if ((caps & ~known) & (UINT64_C(1) << bit)) names.push_back("bit" + std::to_string(bit));
    return names;
}

}  // namespace capmesh::host
