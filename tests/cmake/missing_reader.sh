#!/bin/sh
# The occ kernel opens its STEP and IGES readers (occ-readers/ beside occ.so)
# only when such a file is read: a BREP file still reads without them, and a
# STEP file gets one line naming the missing reader, exit code 3 (plugin
# error), and no mesh file.
# usage: missing_reader.sh CAPMESH PLUGIN_DIR STEP_FILE BREP_FILE SCRATCH_DIR
set -eu
capmesh=$1 plugins=$2 step=$3 brep=$4 scratch=$5
rm -rf "$scratch" && mkdir -p "$scratch/plugins"
cp "$plugins/occ.so" "$plugins/afront.so" "$scratch/plugins/"
run() { "$capmesh" --no-default-plugins --plugin-dir "$scratch/plugins" "$@"; }
run mesh "$brep" -o "$scratch/brep.msh" -q > "$scratch/brep.txt" || { echo "BREP without the readers failed"; cat "$scratch/brep.txt"; exit 1; }
[ -s "$scratch/brep.msh" ] || { echo "no BREP mesh"; exit 1; }
set +e
err=$(run mesh "$step" -o "$scratch/step.msh" -q 2>&1 >/dev/null)
rc=$?
set -e
echo "exit $rc: $err"
[ "$rc" -eq 3 ] || { echo "expected exit code 3"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "expected one line"; exit 1; }
case "$err" in
  *"$step"*occ-readers/occ_step.so*"cannot be loaded"*) ;;
  *) echo "unexpected message"; exit 1 ;;
esac
[ ! -e "$scratch/step.msh" ] || { echo "a mesh was written"; exit 1; }
echo "missing reader OK"
