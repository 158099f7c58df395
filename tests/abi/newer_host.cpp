// The plugin registry built against the headers of the next minor, with one
// kernel slot appended (made by tests/areas/abi_evolution.cmake): a plugin
// built for this minor, whose kernel table has the 1.0 size, still loads,
// and the slot it never knew reads as NULL in the registry's copy of its
// table; a plugin built for the next minor loads with its slot.
//   abi_newer_host PLUGIN_DIR_1_0 PLUGIN_DIR_1_1
#include "plugin_registry.h"

#include <cstdio>

namespace {

int failures = 0;
void expect(bool ok, const char* what) {
    std::printf("%s  %s\n", ok ? "ok  " : "FAIL", what);
    failures += !ok;
}

void log_line(const capmesh_host*, capmesh_log_level, const char*) {}
void progress(const capmesh_host*, double, const char*) {}
int32_t not_cancelled(const capmesh_host*) { return 0; }

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: abi_newer_host PLUGIN_DIR_1_0 PLUGIN_DIR_1_1\n");
        return 2;
    }
    static_assert(CAPMESH_ABI_MINOR == CAPMESH_NEXT_ABI_MINOR, "built against the header with the appended slot");
    static_assert(sizeof(capmesh_kernel) > CAPMESH_KERNEL_SIZE_1_0, "the appended slot grew the table");
    capmesh_host host{};
    host.struct_size = sizeof host;
    host.abi = {CAPMESH_ABI_MAJOR, CAPMESH_ABI_MINOR};
    host.host_name = "abi_newer_host";
    host.host_version = "0";
    host.log = log_line;
    host.progress = progress;
    host.is_cancelled = not_cancelled;

    capmesh::host::PluginRegistry older(&host);
    older.load_directory(argv[1]);
    const auto* a = older.find("sphere", CAPMESH_PLUGIN_KERNEL);
    expect(a != nullptr, "a plugin of this minor loads on a host of the next");
    if (a) {
        expect(a->kernel->struct_size == CAPMESH_KERNEL_SIZE_1_0, "its table's copy says the 1.0 size");
        expect(!CAPMESH_HAS_SLOT(a->kernel, capmesh_kernel, appended_slot), "CAPMESH_HAS_SLOT says the appended slot is absent");
        expect(a->kernel->appended_slot == nullptr, "the slot it never knew is NULL in the registry's copy");
        expect(a->kernel->count != nullptr, "its 1.0 slots are there");
    }
    for (const auto& r : older.rejected()) std::printf("rejected %s: %s\n", r.path.c_str(), r.reason.c_str());

    capmesh::host::PluginRegistry newer(&host);
    newer.load_directory(argv[2]);
    const auto* b = newer.find("sphere", CAPMESH_PLUGIN_KERNEL);
    expect(b != nullptr, "a plugin built for the next minor loads on its host");
    if (b) {
        expect(CAPMESH_HAS_SLOT(b->kernel, capmesh_kernel, appended_slot), "CAPMESH_HAS_SLOT finds its appended slot");
        expect(b->kernel->appended_slot && b->kernel->appended_slot(nullptr) == 42, "and the slot answers");
    }
    for (const auto& r : newer.rejected()) std::printf("rejected %s: %s\n", r.path.c_str(), r.reason.c_str());
    return failures == 0 ? 0 : 1;
}
