#!/usr/bin/env python3
"""threads_report.py CAPMESH MODEL WORKDIR: the report (and mesh) of a run on
1 thread and on 3 threads are the same but for timings and the thread count:
meshing and the host's measure both run in parallel."""
import json
import subprocess
import sys
from pathlib import Path

capmesh, model, work = sys.argv[1], sys.argv[2], Path(sys.argv[3])
work.mkdir(parents=True, exist_ok=True)
reports = []
for threads in (1, 3):
    out, rep = work / f"t{threads}.msh", work / f"t{threads}.json"
    subprocess.run([capmesh, "mesh", model, "-o", str(out), "--report", str(rep), "--threads", str(threads), "-q"],
                   check=True, stdout=subprocess.DEVNULL)
    reports.append(json.loads(rep.read_text()))


def strip(d):
    if isinstance(d, dict):
        return {k: strip(v) for k, v in d.items() if "second" not in k and k != "threads"}
    if isinstance(d, list):
        return [strip(x) for x in d]
    return d


a, b = (strip(r) for r in reports)
if a != b:
    diff = [k for k in a if a.get(k) != b.get(k)]
    raise SystemExit(f"FAIL: the reports differ in {diff}")
if (work / "t1.msh").read_bytes() != (work / "t3.msh").read_bytes():
    raise SystemExit("FAIL: the meshes differ")
print(f"same report and mesh on 1 and 3 threads ({a['overall']['triangles']} triangles)")
