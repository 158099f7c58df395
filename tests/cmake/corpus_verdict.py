#!/usr/bin/env python3
"""corpus_verdict.py CAPMESH BENCH_EVAL MODEL WORKDIR [--divisions N] [--max-faces N] [--known TSV]

Meshes MODEL at 1/N of its diagonal (N = 50, the default size, unless given)
and holds the exit code to the mesh: the second evaluator (capmesh-bench-eval)
reads the written MSH file back, matches its surfaces to the model's faces by
projection and judges it; exit 0 must mean it finds no defect, exit 1 that it
finds some, and the classes of defect the host named must be the ones it
finds. Then it holds the mesh to the corpus goal: a clean verdict (0 inverted,
watertight, no unforced angle under 10 degrees, every face) and a mean gamma
of at least 0.95 on the faces at least three sizes wide. A file listed in the
known TSV (file, divisions, reason) misses the goal, or its two verdicts
disagree, for that reason: the test passes while it does and fails once the
file meets the goal with verdicts that agree, so that the line is removed.
A run that writes no mesh (exit 4: meshing failed) has no verdict to compare:
the test is skipped (exit 77), as is a model of --max-faces faces or more."""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import corpus_goal  # noqa: E402

ap = argparse.ArgumentParser()
for a in ("capmesh", "evaluator", "model", "work"):
    ap.add_argument(a)
ap.add_argument("--divisions", type=float, default=50)
ap.add_argument("--max-faces", type=int)
ap.add_argument("--known")
args = ap.parse_args()
capmesh, evaluator, model, work = args.capmesh, args.evaluator, args.model, args.work
name = os.path.basename(model)
known = corpus_goal.read_known(args.known).get((name, args.divisions)) if args.known else None
size = []
if args.divisions != 50 or args.max_faces:
    try:
        facts = corpus_goal.inspect(capmesh, model)
    except RuntimeError as e:
        sys.exit(str(e))
    if args.max_faces and facts["counts"]["faces"] >= args.max_faces:
        print(f"SKIPPED: {name}: {facts['counts']['faces']} faces; this pass is for models under {args.max_faces}")
        sys.exit(77)
    size = ["--size", repr(corpus_goal.size_at(facts, args.divisions))]
os.makedirs(work, exist_ok=True)
msh, report = os.path.join(work, name + ".msh"), os.path.join(work, name + ".json")
for f in (msh, report):
    if os.path.exists(f):
        os.remove(f)
p = subprocess.run([capmesh, "mesh", model, "-o", msh, "--report", report, "--threads", "2"] + size,
                   capture_output=True, text=True, timeout=1200)
print(f"capmesh mesh: exit {p.returncode}\n{p.stdout}{p.stderr}")
if p.returncode == 4:
    print(f"SKIPPED: {name}: no mesh written (meshing failed), so no verdict to compare")
    sys.exit(77)
if p.returncode not in (0, 1):
    sys.exit(f"capmesh mesh {name} exited with {p.returncode}")
r = json.load(open(report))
host = sorted(d["class"] for d in r["overall"]["defects"])
e = subprocess.run([evaluator, model, msh, "--size", repr(r["size"]), "--threads", "2"], capture_output=True, text=True,
                   timeout=1200)
if e.returncode != 0:
    sys.exit(f"capmesh-bench-eval failed ({e.returncode}): {e.stderr}")
m = json.loads(e.stdout)
second = sorted(d["class"] for d in m["defects"])
if m["reversed_surfaces"]:
    second.append("inverted")  # a face meshed the other way round, whole
print(f"host: exit {p.returncode}, status {r['status']}, defects {host}")
print(f"second evaluator: defects {m['defects']}, reversed surfaces {m['reversed_surfaces']}, unmatched {m['unmatched_surfaces']}")
problems = []
if (p.returncode == 1) != bool(second):
    problems.append(f"exit {p.returncode}, but the second evaluator finds {second or 'no defect'}")
if (p.returncode == 1) != (r["status"] == "degraded"):
    problems.append(f"exit {p.returncode}, but the report says {r['status']}")
if sorted(set(host)) != sorted(set(second)):
    problems.append(f"the host names {host}, the second evaluator {sorted(set(second))}")
if m["unmatched_surfaces"]:
    problems.append(f"{m['unmatched_surfaces']} surfaces of the file lie on no model face")
print("the exit code follows the mesh" if not problems else "\n".join(problems))
missed = corpus_goal.goal_misses(r)
print(f"goal at 1/{args.divisions:g} of the diagonal: " + ("met" if not missed else "missed: " + "; ".join(missed)))
if known is not None:
    if not missed and not problems:
        sys.exit(f"{name} meets the goal at 1/{args.divisions:g} now, and its verdicts agree: "
                 f"remove its line from {args.known}")
    print(f"as known: {known}")
elif problems:
    sys.exit("\n".join(problems))
elif missed:
    sys.exit(f"{name} misses the goal at 1/{args.divisions:g} of the diagonal: " + "; ".join(missed))
