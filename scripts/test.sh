#!/usr/bin/env bash
# Builds capmesh and runs the whole test suite through CTest.
#   scripts/test.sh            the full suite, default build (build/)
#   scripts/test.sh asan       the [smoke]-labelled tests, ASan+UBSan build (build-asan/)
#   scripts/test.sh fuzz       the fuzz targets (clang, libFuzzer, build-fuzz/): each replays
#                              its corpus, then fuzzes for CAPMESH_FUZZ_SECONDS (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-default}"
bash scripts/build.sh "$preset"
rc=0
ctest --preset "$preset" || rc=$?
# Tests that could not run here (the shared CAD corpus missing beside the
# checkout) were counted as skipped above; say why, once per reason.
case "$preset" in default) log=build ;; *) log="build-$preset" ;; esac
log="$log/Testing/Temporary/LastTest.log"
if [ -f "$log" ] && grep -q "^SKIPPED: " "$log"; then
  echo "Skipped, and why:"
  grep -h "^SKIPPED: " "$log" | sed "s/^SKIPPED: /  /" | sort -u
fi
exit "$rc"
