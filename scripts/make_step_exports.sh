#!/bin/sh
# make_step_exports.sh [BUILD_DIR]: writes examples/models/step/NAME.step from
# every examples/models/NAME.json with nurbs-to-step (bench/), so that the
# OpenCASCADE kernel's tests and examples have curved CAD without the
# shared corpus. Run it after changing a NURBS example; the test
# step_exports_current says when one is out of date.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/build}
tool="$build/bin/nurbs-to-step"
[ -x "$tool" ] || { echo "make_step_exports.sh: $tool is missing (build with OpenCASCADE first)" >&2; exit 2; }
mkdir -p "$src/examples/models/step"
for model in "$src"/examples/models/*.json; do
    name=$(basename "$model" .json)
    "$tool" "$model" "$src/examples/models/step/$name.step"
    echo "examples/models/step/$name.step"
done
