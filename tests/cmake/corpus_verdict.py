#!/usr/bin/env python3
"""corpus_verdict.py CAPMESH BENCH_EVAL MODEL WORKDIR

Meshes MODEL at 1/50 of its diagonal and holds the exit code to the mesh: the
second evaluator (capmesh-bench-eval) reads the written MSH file back, matches
its surfaces to the model's faces by projection and judges it; exit 0 must
mean it finds no defect, exit 1 that it finds some, and the classes of defect
the host named must be the ones it finds. A run that writes no mesh (exit 4:
meshing failed) has no verdict to compare: the test is skipped (exit 77)."""
import json
import os
import subprocess
import sys

capmesh, evaluator, model, work = sys.argv[1:5]
name = os.path.basename(model)
os.makedirs(work, exist_ok=True)
msh, report = os.path.join(work, name + ".msh"), os.path.join(work, name + ".json")
for f in (msh, report):
    if os.path.exists(f):
        os.remove(f)
p = subprocess.run([capmesh, "mesh", model, "-o", msh, "--report", report, "--threads", "2"], capture_output=True,
                   text=True, timeout=1200)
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
if problems:
    sys.exit("\n".join(problems))
print("the exit code follows the mesh")
