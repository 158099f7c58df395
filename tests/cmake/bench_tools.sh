#!/bin/sh
# bench_tools.sh BIN_DIR MODELS_DIR WORKDIR
# The benchmark's tools keep working: the STEP export keeps the topology, the
# evaluator agrees with the host's own measure and catches a flipped
# triangle, bad mesh files get one line and exit 2, and run_bench.py prints
# its table with every tool's row.
set -u
bin=$1 models=$2 work=$3
src=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# 1. NURBS -> STEP: the same topology through the occ kernel.
"$bin/nurbs-to-step" "$models/fighter.json" fighter.step || fail "nurbs-to-step failed"
[ -s fighter.step ] && [ ! -e fighter.step.part ] || fail "no STEP written, or a .part left behind"
a=$("$bin/capmesh" inspect "$models/fighter.json" | sed -n 2,3p)
b=$("$bin/capmesh" inspect fighter.step | sed -n 2,3p)
[ "$a" = "$b" ] || fail "topology differs: json '$a' step '$b'"
"$bin/nurbs-to-step" "$models/no-such.json" x.step 2>err.txt
[ $? -eq 2 ] && [ "$(wc -l < err.txt)" -eq 1 ] || fail "a missing model is not one line and exit 2: $(cat err.txt)"

# 2. The evaluator agrees with the host's measure on a capmesh mesh.
"$bin/capmesh" mesh "$models/sphere.json" -o sphere.msh -q > mesh.txt || fail "capmesh mesh failed"
h=$(python3 -c "import math; print(math.dist([-1,-1,-1],[1,1,1])/50)")
"$bin/capmesh-bench-eval" "$models/sphere.json" sphere.msh --size "$h" > eval.json || fail "evaluator failed"
python3 - <<'PY' || exit 1
import json, re
e = json.load(open("eval.json"))
line = open("mesh.txt").read()
m = re.search(r"(\d+) triangles, (\d+) nodes .*min angle ([\d.]+) deg, gamma mean ([\d.]+) min ([\d.]+); (\d+) inverted", line)
tri, nodes, angle, gmean, gmin, inv = m.groups()
problems = []
if e["triangles"] != int(tri) or e["nodes"] != int(nodes): problems.append("counts")
if abs(e["min_angle_deg"] - float(angle)) > 0.01: problems.append("min angle")
if abs(e["gamma_mean"] - float(gmean)) > 1e-4 or abs(e["gamma_min"] - float(gmin)) > 1e-4: problems.append("gamma")
if e["inverted"] != int(inv) or e["open_edges"] != 0 or e["reversed_surfaces"] != 0: problems.append("inverted/open/reversed")
if problems: raise SystemExit(f"FAIL: evaluator vs host: {problems}: {e} / {line}")
PY

# 3. One triangle flipped in the file: the evaluator counts it.
python3 - <<'PY' || exit 1
lines = open("sphere.msh").read().split("\n")
i = lines.index("$Elements")
j = i + 1
# Skip to the first triangle block (type 2) and flip its first element.
k = j + 1
while k < len(lines):
    head = lines[k].split()
    if len(head) == 4 and head[2] == "2":
        t = lines[k + 1].split()
        t[2], t[3] = t[3], t[2]
        lines[k + 1] = " ".join(t)
        break
    k += 1 + int(head[3])
open("flipped.msh", "w").write("\n".join(lines))
PY
"$bin/capmesh-bench-eval" "$models/sphere.json" flipped.msh --size "$h" > flipped.json || fail "evaluator failed on flipped.msh"
grep -q '"inverted":1,' flipped.json || fail "the flipped triangle is not counted: $(cat flipped.json)"

# 4. A truncated file: one line, naming the file and line, exit 2.
head -c 2000 sphere.msh > truncated.msh
"$bin/capmesh-bench-eval" "$models/sphere.json" truncated.msh --size "$h" > /dev/null 2> err.txt
rc=$?
[ $rc -eq 2 ] || fail "truncated.msh: exit $rc, expected 2"
[ "$(wc -l < err.txt)" -eq 1 ] && grep -q 'truncated.msh:[0-9]*: ' err.txt || fail "truncated.msh: $(cat err.txt)"

# 5. The blade through STEP (its tip is a thin airfoil collapsing to a point):
# the tip keeps its layers, and neither the host nor the evaluator counts a
# good triangle whose centroid is nearer the blade's other side as inverted.
"$bin/nurbs-to-step" "$models/blade.json" blade.step || fail "nurbs-to-step failed on the blade"
bh=$("$bin/capmesh" inspect --json blade.step | python3 -c "import json, math, sys; b = json.load(sys.stdin)['bbox']; print(math.dist(b[:3], b[3:]) / 50)")
"$bin/capmesh" mesh blade.step --size "$bh" -o blade.msh > blade.txt || fail "capmesh mesh blade.step failed: $(cat blade.txt)"
"$bin/capmesh-bench-eval" blade.step blade.msh --size "$bh" > blade.json || fail "evaluator failed on blade.msh"
python3 - <<'PY' || exit 1
import json, re
e = json.load(open("blade.json"))
text = open("blade.txt").read()
layers = int(re.search(r"layers built: (\d+)", text).group(1))
if layers < 1: raise SystemExit(f"FAIL: blade.step: no layers at the tip: {text}")
if e["inverted"] != 0 or e["min_angle_deg"] < 20:
    raise SystemExit(f"FAIL: blade.step: inverted {e['inverted']}, min angle {e['min_angle_deg']:.2f}: {text}")
PY

# 6. The benchmark itself, on two small models.
python3 "$src/bench/run_bench.py" --build "$(dirname "$bin")" --work "$work/bench" --models plane triangle \
    --time-limit 120 > table.md || fail "run_bench.py failed: $(tail -3 table.md)"
cat table.md
rows=$(grep -c '^| \(plane\|triangle\) |' table.md)
[ "$rows" -eq 10 ] || fail "expected 10 table rows, got $rows"
grep -q 'triangles per second, median ratio over 2 models' table.md || fail "no targets summary"
echo "bench tools OK"
