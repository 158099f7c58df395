#!/usr/bin/env bash
# Quick start: install what is missing, build everything, and run the main
# job on the embedded default model, the NURBS fighter of examples/models.
# (Meshing it comes with `capmesh run`; until then the job inspects the model
# and checks the kernel's answers on it.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh default
build/bin/capmesh plugins
build/bin/capmesh inspect examples/models/fighter.json
build/bin/capmesh check-kernel examples/models/fighter.json
