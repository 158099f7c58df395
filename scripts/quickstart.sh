#!/usr/bin/env bash
# Quick start: install what is missing, build everything, run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh default
build/bin/capmesh plugins
