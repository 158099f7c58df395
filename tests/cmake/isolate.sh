#!/bin/sh
# isolate.sh CAPMESH FAULTY_PLUGIN_DIR MODEL.faulty SPHERE.json WORKDIR
# --isolate: a plugin that segfaults ends the run with exit 3 and a clear
# line, the host survives and writes nothing; a healthy run gives the very
# same bytes as without --isolate; a job can ask for isolation too.
set -u
capmesh=$1 plugins=$2 model=$3 sphere=$4 work=$5
mkdir -p "$work" && cd "$work" || exit 1
rm -f crash.msh plain.msh isolated.msh crash.err job.msh
"$capmesh" --isolate --plugin-dir "$plugins" mesh "$model" -o crash.msh --kernel-options '{"crash_face": 3}' 2>crash.err
rc=$?
cat crash.err
[ "$rc" -eq 3 ] || { echo "expected exit 3, got $rc"; exit 1; }
# Under AddressSanitizer the child reports the SEGV, then exits or aborts (abort_on_error).
grep -Eq 'capmesh: mesh: (a plugin crashed in the isolated process \(signal [0-9]+|the isolated plugin process ended \(exit status [0-9]+\) without a result)' crash.err ||
    { echo "no crash line"; exit 1; }
[ ! -e crash.msh ] || { echo "crash.msh written"; exit 1; }
"$capmesh" -q mesh "$sphere" -o plain.msh || exit 1
"$capmesh" -q --isolate mesh "$sphere" -o isolated.msh || exit 1
cmp plain.msh isolated.msh || { echo "isolated run differs"; exit 1; }
cat > crash.job.json <<JOB
{"capmesh_job": 1, "model": {"path": "$model", "kernel": "faulty", "options": {"crash_face": 3}},
 "outputs": [{"path": "job.msh"}], "limits": {"isolate": true}}
JOB
"$capmesh" --plugin-dir "$plugins" run crash.job.json 2>crash.err
rc=$?
cat crash.err
[ "$rc" -eq 3 ] || { echo "job: expected exit 3, got $rc"; exit 1; }
[ ! -e job.msh ] || { echo "job.msh written"; exit 1; }
echo ok
