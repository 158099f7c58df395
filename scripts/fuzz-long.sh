#!/usr/bin/env bash
# Fuzzes every target (or the ones named) with a fresh seed for a given time,
# beside CI's short fixed-seed run:
#   scripts/fuzz-long.sh SECONDS [-j JOBS] [TARGET...]
# TARGET is nurbs_model, job, projection or mesher (default: all four); JOBS
# targets run at once (default 1). Builds the "fuzz" preset first. New inputs
# go to build-fuzz/fuzz-long/TARGET/corpus, findings (crashes, timeouts, the
# mesher's invalid meshes) to build-fuzz/fuzz-long/TARGET/findings; once the
# cause is fixed, a finding goes into tests/fuzz/corpus/TARGET. Prints, per
# target: the seed, executions, new corpus inputs and findings.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: scripts/fuzz-long.sh SECONDS [-j JOBS] [TARGET...]" >&2; exit 2; }
seconds=$1; shift
jobs=1
if [ "${1:-}" = "-j" ]; then jobs=$2; shift 2; fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(nurbs_model job projection mesher)
case "$seconds" in ''|*[!0-9]*) echo "fuzz-long.sh: SECONDS must be a whole number, not '$seconds'" >&2; exit 2;; esac
bash scripts/build.sh fuzz >/dev/null
root=build-fuzz/fuzz-long
run_one() {
    local t=$1 dir=$root/$1
    mkdir -p "$dir/corpus" "$dir/findings"
    local seed=$(( ( $(date +%s%N) / 1000 + RANDOM ) % 2147483647 + 1 ))
    local before=$(ls "$dir/corpus" | wc -l)
    # -fork: a finding is saved and the run goes on, so one bug does not end it.
    build-fuzz/bin/fuzz_$t -seed=$seed -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
        -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -print_final_stats=1 \
        -artifact_prefix="$dir/findings/" "$dir/corpus" "tests/fuzz/corpus/$t" >"$dir/log.txt" 2>&1 || true
    local execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/log.txt" | tail -1 | grep -o '[0-9]*$' || true)
    [ -n "$execs" ] || execs=$(grep -o 'exec/s\|#[0-9]*' "$dir/log.txt" | grep -o '[0-9]*' | sort -n | tail -1 || echo "?")
    local found=$(ls "$dir/findings" | wc -l)
    local added=$(( $(ls "$dir/corpus" | wc -l) - before ))
    printf '%-12s seed %-10s %10s executions  %6s new inputs  %4s findings (%s)\n' "$t" "$seed" "$execs" "$added" "$found" "$dir/findings"
}
export -f run_one
export root seconds
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'
