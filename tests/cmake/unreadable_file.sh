#!/bin/sh
# An unreadable model file must give a one-line error and exit code 2.
# Root reads every file whatever its mode, so as root the check runs as nobody.
# usage: unreadable_file.sh CAPMESH SOURCE_FILE SCRATCH_DIR
set -eu
capmesh=$1 source=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch" && chmod 755 "$scratch"
cp "$source" "$scratch/locked.step" && chmod 000 "$scratch/locked.step"
if [ "$(id -u)" -eq 0 ]; then
  run() { setpriv --reuid=65534 --regid=65534 --clear-groups "$@"; }
else
  run() { "$@"; }
fi
set +e
err=$(run "$capmesh" inspect "$scratch/locked.step" 2>&1 >/dev/null)
rc=$?
set -e
echo "exit $rc: $err"
[ "$rc" -eq 2 ] || { echo "expected exit code 2"; exit 1; }
case "$err" in
  "capmesh: $scratch/locked.step: cannot open the file (permission denied?)") ;;
  *) echo "unexpected message"; exit 1 ;;
esac
