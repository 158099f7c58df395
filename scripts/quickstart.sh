#!/usr/bin/env bash
# Quick start: install what is missing, build everything, and run the main
# job on the embedded default model, the NURBS fighter of examples/models:
# list the plugins, describe the model, and mesh it to build/fighter.msh.
# (Job files come with `capmesh run`; until then the job is these commands.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh default
build/bin/capmesh plugins
build/bin/capmesh inspect examples/models/fighter.json
build/bin/capmesh mesh examples/models/fighter.json -o build/fighter.msh --threads "$(nproc)"
