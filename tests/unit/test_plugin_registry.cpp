#include "host_services.h"
#include "plugin_registry.h"

#include <catch2/catch.hpp>

#include <filesystem>

using capmesh::host::HostServices;
using capmesh::host::PluginRegistry;
namespace fs = std::filesystem;

namespace {
fs::path plugin_dir(const char* name) { return fs::path(CAPMESH_TEST_PLUGIN_ROOT) / name; }

// Loads one folder and returns the single rejection reason it must produce.
std::string only_rejection(const char* folder) {
    HostServices services;
    PluginRegistry registry(services.table());
    registry.load_directory(plugin_dir(folder));
    REQUIRE(registry.rejected().size() == 1);
    return registry.rejected().front().reason;
}
}  // namespace

TEST_CASE("a valid C kernel plugin is loaded and found by id, name and extension", "[smoke][registry]") {
    HostServices services;
    PluginRegistry registry(services.table());
    registry.load_directory(plugin_dir("sphere"));
    REQUIRE(registry.rejected().empty());
    REQUIRE(registry.plugins().size() == 1);
    const auto* by_id = registry.find("org.example.sphere");
    REQUIRE(by_id != nullptr);
    CHECK(registry.find("sphere", CAPMESH_PLUGIN_KERNEL) == by_id);
    CHECK(registry.find("sphere", CAPMESH_PLUGIN_MESHER) == nullptr);
    CHECK(registry.find("nope") == nullptr);
    CHECK(registry.kernel_for_extension("sphere") == by_id);
    CHECK(registry.kernel_for_extension("step") == nullptr);
    CHECK(by_id->kernel != nullptr);
    CHECK(by_id->mesher == nullptr);
    CHECK(by_id->kernel->thread_safety == CAPMESH_THREAD_CONCURRENT_QUERIES);
}

TEST_CASE("bad plugins are rejected with a precise reason", "[smoke][registry]") {
    CHECK_THAT(only_rejection("not_a_library"), Catch::StartsWith("not a loadable shared library ("));
    CHECK(only_rejection("no_entry") == "no entry symbol 'capmesh_plugin_entry'");
    CHECK(only_rejection("future_abi") == "built for ABI 99.0, newer than this host's ABI 1." + std::to_string(CAPMESH_ABI_MINOR));
    CHECK(only_rejection("null_descriptor_field") == "required descriptor field 'id' is NULL");
    CHECK(only_rejection("null_plugin_slot") == "required slot 'deinit' is NULL");
    CHECK(only_rejection("null_kernel_slot") == "required kernel slot 'eval_face' is NULL");
    CHECK(only_rejection("schema_keyword") ==
          "its parameter schema uses the keyword \"if\" at /if, which capmesh does not check");
    CHECK(only_rejection("init_fails") == "init failed with status 2: license server unreachable");
}

TEST_CASE("of two plugins with one id the first wins", "[smoke][registry]") {
    HostServices services;
    PluginRegistry registry(services.table());
    registry.load_directory(plugin_dir("duplicate"));
    REQUIRE(registry.plugins().size() == 1);
    CHECK(registry.plugins()[0].path.filename() == "a_first.so");
    REQUIRE(registry.rejected().size() == 1);
    CHECK(registry.rejected()[0].path.filename() == "b_second.so");
    CHECK_THAT(registry.rejected()[0].reason,
               Catch::StartsWith("duplicate id 'org.capmesh.test.duplicate', already provided by ") &&
                   Catch::EndsWith("a_first.so"));
}

TEST_CASE("broken files never stop the good plugins of a folder", "[smoke][registry]") {
    HostServices services;
    PluginRegistry registry(services.table());
    registry.load_directory(plugin_dir("mixed"));
    REQUIRE(registry.plugins().size() == 1);
    CHECK(registry.plugins()[0].id() == "org.example.sphere");
    CHECK(registry.rejected().size() == 3);
}

TEST_CASE("a missing plugin folder is simply empty", "[registry]") {
    HostServices services;
    PluginRegistry registry(services.table());
    registry.load_directory(plugin_dir("does_not_exist"));
    CHECK(registry.plugins().empty());
    CHECK(registry.rejected().empty());
}

TEST_CASE("host services clamp progress and report cancellation", "[smoke][host]") {
    HostServices services;
    double last = -1;
    services.set_progress([&](double f, const std::string&) { last = f; });
    const capmesh_host* host = services.table();
    host->progress(host, 1.5, "stage");
    CHECK(last == 1.0);
    host->progress(host, -0.1, "stage");
    CHECK(last == 0.0);
    CHECK(host->is_cancelled(host) == 0);
    services.request_cancel();
    CHECK(host->is_cancelled(host) == 1);
    host->log(host, CAPMESH_LOG_DEBUG, "a log line from a plugin");
}
