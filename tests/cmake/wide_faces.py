#!/usr/bin/env python3
"""wide_faces.py CAPMESH SQUARE_MODEL WORKDIR: the report's face widths and
the wide faces whose mean gamma the report gives apart. The unit square is
4 area / perimeter = 1 wide: a wide face at h = 0.25 (4 sizes), not at
h = 0.4 (2.5 sizes), where that mean is null."""
import json
import subprocess
import sys
from pathlib import Path

capmesh, model, work = sys.argv[1], sys.argv[2], Path(sys.argv[3])
work.mkdir(parents=True, exist_ok=True)
reports = {}
for h in (0.25, 0.4):
    out, rep = work / f"square_{h}.msh", work / f"square_{h}.json"
    subprocess.run([capmesh, "mesh", model, "--size", str(h), "-q", "-o", str(out), "--report", str(rep)], check=True)
    reports[h] = json.loads(rep.read_text())
wide, narrow = reports[0.25], reports[0.4]
assert abs(wide["faces"][0]["width"] - 1) < 1e-9, wide["faces"][0]
assert wide["overall"]["wide_faces"] == 1, wide["overall"]
assert wide["overall"]["gamma"]["mean_wide_faces"] == wide["overall"]["gamma"]["mean"], wide["overall"]["gamma"]
assert abs(narrow["faces"][0]["width"] - 1) < 1e-9, narrow["faces"][0]
assert narrow["overall"]["wide_faces"] == 0, narrow["overall"]
assert narrow["overall"]["gamma"]["mean_wide_faces"] is None, narrow["overall"]["gamma"]
print("square: 1 wide; a wide face at h = 0.25, none at h = 0.4")
