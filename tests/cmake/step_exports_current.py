#!/usr/bin/env python3
"""step_exports_current.py CAPMESH NURBS_TO_STEP SOURCE_DIR WORKDIR

The STEP exports shipped in examples/models/step/ are those nurbs-to-step
makes of today's examples/models/*.json: one per model, and each read back
by the occ kernel as the fresh export is (counts, faces, bounding box, the
singularities `capmesh inspect --json` reports). When one differs, run
scripts/make_step_exports.sh."""
import glob
import json
import os
import subprocess
import sys

capmesh, to_step, src, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
models = sorted(glob.glob(os.path.join(src, "examples/models/*.json")))
problems = []


def inspect(path):
    p = subprocess.run([capmesh, "inspect", path, "--json"], capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        problems.append(f"{path}: capmesh inspect failed: {p.stderr.strip()}")
        return None
    doc = json.loads(p.stdout)
    for key in ("file", "path", "model"):
        doc.pop(key, None)
    return doc


for model in models:
    name = os.path.splitext(os.path.basename(model))[0]
    shipped = os.path.join(src, "examples/models/step", name + ".step")
    if not os.path.exists(shipped):
        problems.append(f"{shipped}: missing (run scripts/make_step_exports.sh)")
        continue
    fresh = os.path.join(work, name + ".step")
    p = subprocess.run([to_step, model, fresh], capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        problems.append(f"{model}: nurbs-to-step failed: {p.stderr.strip()}")
        continue
    a, b = inspect(shipped), inspect(fresh)
    if a is not None and b is not None and a != b:
        keys = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
        problems.append(f"{shipped}: differs from a fresh export in {', '.join(keys)} (run scripts/make_step_exports.sh)")
    else:
        print(f"{name}.step: current")
for extra in sorted(glob.glob(os.path.join(src, "examples/models/step/*.step"))):
    if not os.path.exists(os.path.join(src, "examples/models", os.path.basename(extra)[:-5] + ".json")):
        problems.append(f"{extra}: no examples/models/*.json makes it")
for p in problems:
    print("FAIL:", p)
sys.exit(1 if problems else 0)
