#!/usr/bin/env bash
# Quick start: install what is missing, build everything, and run the main
# job on the embedded default model, the NURBS fighter of examples/models:
# list the plugins, describe the model, and run examples/jobs/fighter.job.json,
# which writes fighter.msh, fighter.vtu, fighter.report.json and fighter.png
# beside the job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh default
build/bin/capmesh plugins
build/bin/capmesh inspect examples/models/fighter.json
build/bin/capmesh run examples/jobs/fighter.job.json
