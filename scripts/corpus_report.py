#!/usr/bin/env python3
"""Meshes every file of the public corpus at 1/50 of its diagonal and writes
the verdicts as a table (docs/corpus.md by default):

    python3 scripts/corpus_report.py [--build build] [--out docs/corpus.md] [--threads 2]

Per file: faces, triangles, seconds, mean gamma, minimum angle, the exit code
and the classes of defect the host named, from the report of each run."""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
parser = argparse.ArgumentParser()
parser.add_argument("--build", default=os.path.join(root, "build"))
parser.add_argument("--out", default=os.path.join(root, "docs", "corpus.md"))
parser.add_argument("--threads", type=int, default=2)
parser.add_argument("--corpus", nargs="*", default=[os.path.join(root, "..", "shared", d) for d in ("geometry", "geometry-wide")])
args = parser.parse_args()
capmesh = os.path.join(args.build, "bin", "capmesh")
files = []
for d in args.corpus:
    for ext in ("brep", "stp", "step", "igs", "iges"):
        files += sorted(glob.glob(os.path.join(d, "*." + ext)))
if not files:
    sys.exit(f"corpus_report.py: no CAD files in {args.corpus}")
rows, classes = [], {}
work = tempfile.mkdtemp(prefix="capmesh-corpus-")
for f in sorted(files, key=os.path.basename):
    name = os.path.basename(f)
    msh, rep = os.path.join(work, "m.msh"), os.path.join(work, "r.json")
    for x in (msh, rep):
        if os.path.exists(x):
            os.remove(x)
    p = subprocess.run([capmesh, "mesh", f, "-o", msh, "--report", rep, "--threads", str(args.threads), "--time-limit", "300"],
                       capture_output=True, text=True)
    if p.returncode in (0, 1) and os.path.exists(rep):
        r = json.load(open(rep))
        o = r["overall"]
        found = [f"{d['class']} {d['count']}" for d in o["defects"]]
        for d in o["defects"]:
            classes[d["class"]] = classes.get(d["class"], 0) + 1
        rows.append((name, len(r["faces"]), o["triangles"], r["seconds"], o["gamma"]["mean"], o["angle_deg"]["min"],
                     p.returncode, ", ".join(found) or "none", o.get("faces_rebuilt", 0)))
    else:
        why = (p.stderr.strip().splitlines() or ["?"])[-1]
        rows.append((name, "", "", "", "", "", p.returncode, why.replace("|", "/")[:160], ""))
    print(f"{name}: exit {p.returncode}", file=sys.stderr)
clean = sum(1 for r in rows if r[6] == 0)
degraded = sum(1 for r in rows if r[6] == 1)
with open(args.out, "w") as out:
    out.write("# The public corpus at 1/50 of the diagonal\n\n")
    out.write("Written by `scripts/corpus_report.py`: every file of `../shared/geometry` and `../shared/geometry-wide`, "
              f"meshed by `capmesh mesh FILE --threads {args.threads}` at the default size; the verdict is the host's "
              "(README, *The verdict*).\n\n")
    out.write(f"{len(rows)} files: {clean} clean (exit 0), {degraded} degraded (exit 1), "
              f"{len(rows) - clean - degraded} without a mesh.\n\n")
    if classes:
        out.write("Files with each class of defect: " + ", ".join(f"{c} {n}" for c, n in sorted(classes.items())) + ".\n\n")
    rebuilt = sum(r[8] for r in rows if r[8] != "")
    out.write(f"Faces built twice (the report's `faces_rebuilt`, each face saying why): {rebuilt}.\n\n")
    out.write("| file | faces | triangles | s | gamma mean | min angle | exit | defects | rebuilt |\n|---|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        cells = [r[0], str(r[1]), str(r[2]), f"{r[3]:.2f}" if r[3] != "" else "", f"{r[4]:.4f}" if r[4] != "" else "",
                 f"{r[5]:.2f}" if r[5] != "" else "", str(r[6]), r[7], str(r[8])]
        out.write("| " + " | ".join(cells) + " |\n")
print(f"{args.out}: {len(rows)} files, {clean} clean, {degraded} degraded", file=sys.stderr)
