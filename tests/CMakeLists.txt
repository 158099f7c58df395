find_package(Catch2 2 REQUIRED)
include(Catch)

set(TEST_PLUGIN_ROOT "${CMAKE_BINARY_DIR}/tests/plugins")
set(RUN_AND_MATCH "${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_and_match.cmake")
# The schema checks use Debian's python3 (which has python3-jsonschema).
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

# The tests, by area (tests/areas/); each file keeps this folder's scope,
# so CMAKE_CURRENT_SOURCE_DIR is tests/ throughout.
include(areas/abi_headers.cmake)
include(areas/test_plugins.cmake)
include(areas/abi_evolution.cmake)
include(areas/unit_tests.cmake)
include(areas/cli_runs.cmake)
include(areas/nurbs_primitives.cmake)
include(areas/occ_kernel.cmake)
include(areas/mesh_command.cmake)
include(areas/jobs.cmake)
include(areas/reliability.cmake)
include(areas/bench_tools.cmake)
include(areas/formats.cmake)
include(areas/quality.cmake)
include(areas/corpus_verdicts.cmake)
include(areas/second_mesher.cmake)
include(areas/third_parties.cmake)
include(areas/fuzz_replay.cmake)
include(areas/python.cmake)
include(areas/shared_corpus.cmake)
