#!/usr/bin/env python3
"""Meshes every file of the public corpus at 1/50 of its diagonal, and the
files under 200 faces again at 1/200, and writes the verdicts as a table
(docs/corpus.md by default):

    python3 scripts/corpus_report.py [--build build] [--out docs/corpus.md] [--threads 2] [--no-200]

Per file: faces, triangles, seconds, mean gamma (over all faces and over the
faces at least three sizes wide), minimum angle, the exit code and the
classes of defect the host named, from the report of each run; and the files
that miss the goal (a clean verdict, and a mean gamma of 0.95 on the wide
faces) at each size, one line each with the figure and the reason that
tests/data/corpus_goal_known.tsv gives. --keep DIR keeps every report."""
import argparse
import glob
import json
import os
import subprocess
import sys
import shutil
import tempfile

import corpus_goal
from corpus_goal import GOAL_GAMMA

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
parser = argparse.ArgumentParser()
parser.add_argument("--build", default=os.path.join(root, "build"))
parser.add_argument("--out", default=os.path.join(root, "docs", "corpus.md"))
parser.add_argument("--threads", type=int, default=2)
parser.add_argument("--keep", help="also keep each file's report, as DIR/NAME.json")
parser.add_argument("--no-200", action="store_true", help="skip the pass at 1/200 of the diagonal")
parser.add_argument("--corpus", nargs="*", default=[os.path.join(root, "..", "shared", d) for d in ("geometry", "geometry-wide")])
args = parser.parse_args()
capmesh = os.path.join(args.build, "bin", "capmesh")
files = []
for d in args.corpus:
    for ext in ("brep", "stp", "step", "igs", "iges"):
        files += sorted(glob.glob(os.path.join(d, "*." + ext)))
if not files:
    sys.exit(f"corpus_report.py: no CAD files in {args.corpus}")
known = corpus_goal.read_known()
work = tempfile.mkdtemp(prefix="capmesh-corpus-")


def run(f, size=None, suffix=""):
    """One file's row: (name, faces, triangles, seconds, gamma mean, min angle,
    exit, defects, faces rebuilt, gamma on the wide faces, defect classes,
    what keeps it from the goal)."""
    name = os.path.basename(f)
    msh, rep = os.path.join(work, "m.msh"), os.path.join(work, "r.json")
    for x in (msh, rep):
        if os.path.exists(x):
            os.remove(x)
    cmd = [capmesh, "mesh", f, "-o", msh, "--report", rep, "--threads", str(args.threads), "--time-limit", "300"]
    p = subprocess.run(cmd + (["--size", repr(size)] if size else []), capture_output=True, text=True)
    print(f"{name}{suffix}: exit {p.returncode}", file=sys.stderr)
    if p.returncode in (0, 1) and os.path.exists(rep):
        r = json.load(open(rep))
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            shutil.copyfile(rep, os.path.join(args.keep, (name + suffix).replace("/", "_") + ".json"))
        o = r["overall"]
        found = [f"{d['class']} {d['count']}" + (f" ({d['what']})" if d.get("what") else "") for d in o["defects"]]
        return (name, len(r["faces"]), o["triangles"], r["seconds"], o["gamma"]["mean"], o["angle_deg"]["min"],
                p.returncode, ", ".join(found) or "none", o.get("faces_rebuilt", 0), o["gamma"].get("mean_wide_faces"),
                [d["class"] for d in o["defects"]], corpus_goal.goal_misses(r))
    why = (p.stderr.strip().splitlines() or ["?"])[-1]
    why = why.replace("|", "/")[:160]
    return (name, "", "", "", "", "", p.returncode, why, "", None, [], [why])


rows, classes = [], {}
for f in sorted(files, key=os.path.basename):
    rows.append(run(f))
    for c in rows[-1][10]:
        classes[c] = classes.get(c, 0) + 1
rows_200 = []
if not args.no_200:
    for f in sorted(files, key=os.path.basename):
        try:
            facts = corpus_goal.inspect(capmesh, f)
        except RuntimeError:
            continue
        if facts["counts"]["faces"] >= 200:
            continue
        rows_200.append(run(f, corpus_goal.size_at(facts, 200), " at 1/200"))
clean = sum(1 for r in rows if r[6] == 0)
def meets_goal(r):
    return r[6] == 0 and not r[11]
goal = sum(1 for r in rows if meets_goal(r))
degraded = sum(1 for r in rows if r[6] == 1)
with open(args.out, "w") as out:
    out.write("# The public corpus at 1/50 of the diagonal\n\n")
    out.write("Written by `scripts/corpus_report.py`: every file of `../shared/geometry` and `../shared/geometry-wide`, "
              f"meshed by `capmesh mesh FILE --threads {args.threads}` at the default size; the verdict is the host's "
              "(README, *The verdict*).\n\n")
    out.write(f"{len(rows)} files: {clean} clean (exit 0), {degraded} degraded (exit 1), "
              f"{len(rows) - clean - degraded} without a mesh.\n\n")
    out.write(f"{goal} of {len(rows)} files meet the goal: a clean verdict and a mean gamma of at least {GOAL_GAMMA} "
              "on the faces at least three sizes wide (the report's `mean_wide_faces`). Those that miss it:\n\n")
    def misses(rs, divisions):
        for r in rs:
            if meets_goal(r):
                continue
            why = r[7] if r[6] != 0 else f"mean gamma on the wide faces {r[9]:.4f} < {GOAL_GAMMA}"
            reason = known.get((r[0], divisions), "not in tests/data/corpus_goal_known.tsv: its test fails")
            out.write(f"- {r[0]}: {why}. Why: {reason}\n")
        out.write("\n")
        # Known lines of files that meet the goal by the host's verdict: the
        # second evaluator disagrees (tests/cmake/corpus_verdict.py).
        disagree = [(r[0], known[(r[0], divisions)]) for r in rs if meets_goal(r) and (r[0], divisions) in known]
        if disagree:
            out.write("The host's verdict is clean, but the second evaluator's is not:\n\n")
            for name, reason in disagree:
                out.write(f"- {name}: {reason}\n")
            out.write("\n")
    misses(rows, 50)
    if classes:
        out.write("Files with each class of defect: " + ", ".join(f"{c} {n}" for c, n in sorted(classes.items())) + ".\n\n")
    rebuilt = sum(r[8] for r in rows if r[8] != "")
    out.write(f"Faces built twice (the report's `faces_rebuilt`, each face saying why): {rebuilt}.\n\n")
    def table(rs):
        out.write("| file | faces | triangles | s | gamma mean | gamma wide faces | min angle | exit | defects | rebuilt |\n"
                  "|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rs:
            cells = [r[0], str(r[1]), str(r[2]), f"{r[3]:.2f}" if r[3] != "" else "", f"{r[4]:.4f}" if r[4] != "" else "",
                     f"{r[9]:.4f}" if r[9] is not None else "", f"{r[5]:.2f}" if r[5] != "" else "", str(r[6]), r[7], str(r[8])]
            out.write("| " + " | ".join(cells) + " |\n")
    table(rows)
    if rows_200:
        goal_200 = sum(1 for r in rows_200 if meets_goal(r))
        out.write(f"\n## At 1/200 of the diagonal\n\nThe {len(rows_200)} files under 200 faces, meshed again at 1/200 of "
                  f"their diagonal: {goal_200} meet the goal. Those that miss it:\n\n")
        misses(rows_200, 200)
        table(rows_200)
print(f"{args.out}: {len(rows)} files, {clean} clean, {degraded} degraded, {goal} meet the goal"
      + (f"; at 1/200, {sum(1 for r in rows_200 if meets_goal(r))} of {len(rows_200)}" if rows_200 else ""), file=sys.stderr)
