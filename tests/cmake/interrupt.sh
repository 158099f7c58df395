#!/bin/sh
# interrupt.sh CAPMESH MODEL OUT SIZE: Ctrl-C (SIGINT) during a run must stop
# it cleanly: exit code 130, one line saying so, and no output file. SIZE
# makes the run last well over the second before the signal.
capmesh=$1 model=$2 out=$3 size=$4
rm -f "$out"
"$capmesh" mesh "$model" --size "$size" -o "$out" 2> "$out.stderr" &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
cat "$out.stderr"
[ "$rc" -eq 130 ] || { echo "exit code $rc, expected 130"; exit 1; }
[ ! -e "$out" ] || { echo "$out was written"; exit 1; }
grep -q "interrupted; nothing written" "$out.stderr" || { echo "no interruption message"; exit 1; }
