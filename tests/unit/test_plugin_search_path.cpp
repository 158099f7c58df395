#include "plugin_search_path.h"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace capmesh::host;

TEST_CASE("plugin search path: --plugin-dir first, then the environment, then beside the executable",
          "[smoke][host]") {
    ::setenv("CAPMESH_PLUGIN_PATH", "/tmp/capmesh-env-a::/tmp/capmesh-env-b", 1);
    PluginSearchOptions options;
    options.extra_dirs = {"/tmp/capmesh-cli", "/tmp/capmesh-env-a"};
    const auto path = plugin_search_path(options);
    ::unsetenv("CAPMESH_PLUGIN_PATH");
    REQUIRE(path.size() == 4);  // the duplicate /tmp/capmesh-env-a appears once
    CHECK(path[0] == "/tmp/capmesh-cli");
    CHECK(path[1] == "/tmp/capmesh-env-a");
    CHECK(path[2] == "/tmp/capmesh-env-b");
    CHECK(path[3] == default_plugin_dir());
    CHECK(default_plugin_dir().filename() == "plugins");
}

TEST_CASE("plugin search path without the defaults", "[host]") {
    PluginSearchOptions options;
    options.use_default_dir = false;
    options.use_environment = false;
    CHECK(plugin_search_path(options).empty());
}
