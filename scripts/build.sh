#!/usr/bin/env bash
# Configures and builds capmesh with a CMake preset (default: "default", into
# build/; "asan" builds with AddressSanitizer and UBSan into build-asan/).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-default}"
bash scripts/install-deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
