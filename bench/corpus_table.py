#!/usr/bin/env python3
"""The public corpus side by side: every CAD file of ../shared/geometry and
../shared/geometry-wide meshed at h = diagonal / 50 by capmesh (1 thread) and
by `gmsh -2 -nt 1` with front2d, both measured by the one evaluator
(capmesh-bench-eval), never by the tools' own reports.

    python3 bench/corpus_table.py [--build build] [--time-limit 300] [--files NAME ...]

Per file and tool: triangles, seconds (the whole process), mean gamma,
minimum angle, inverted triangles, and whether the mesh meets the goal by
angle alone: a mesh, 0 inverted and no angle under 10 degrees. (capmesh's own
verdict also excuses the angles a model corner or a strip narrower than half
the minimum size forces, docs/corpus.md; the evaluator has no such notion, so
this goal is the stricter one, the same for both tools.) The table ends with
the count of files each tool meshes to that goal and, per file, capmesh's time
over Gmsh's (the #14 rule: no file over 5 times) and capmesh's triangles per
second over Gmsh's (the two tools do not make as many triangles at one h:
capmesh refines thin strips, short edges and sharp corners).
"""
import argparse
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_tools import Bench  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SMALL_ANGLE = 10.0
TOOLS = ["capmesh 1t", "gmsh front2d"]


def files(folders, wanted):
    out = []
    for d in folders:
        if Path(d).is_dir():
            out += sorted(p for p in Path(d).iterdir() if p.suffix.lower() in (".step", ".stp", ".iges", ".igs", ".brep"))
    if wanted:
        out = [p for p in out if p.name in wanted or p.stem in wanted]
    return sorted(out, key=lambda p: p.name)


def meets(r):
    m = r.measures
    return bool(m) and m["inverted"] == 0 and m["min_angle_deg"] >= SMALL_ANGLE


def cells(r):
    m = r.measures
    if not m:
        return f"{r.status} | | {r.seconds:.2f} | | | | no"
    status = "" if r.status == "ok" else r.status
    return (f"{status} | {m['triangles']} | {r.seconds:.2f} | {m['gamma_mean']:.4f} | {m['min_angle_deg']:.2f} | "
            f"{m['inverted']} | {'yes' if meets(r) else 'no'}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--geometry", nargs="*", default=[str(ROOT.parent / "shared" / d) for d in ("geometry", "geometry-wide")])
    ap.add_argument("--work", default=str(ROOT / "build" / "bench-corpus"))
    ap.add_argument("--files", nargs="*", help="only these (file names, with or without the extension)")
    ap.add_argument("--divisions", type=float, default=50, help="h = diagonal / this")
    ap.add_argument("--time-limit", type=float, default=300, help="seconds per run")
    args = ap.parse_args()
    models = files(args.geometry, args.files)
    if not models:
        raise SystemExit(f"corpus_table: no CAD files in {' '.join(args.geometry)}")
    b = Bench(args.build, args.work, args.time_limit)
    print(f"The corpus at h = diagonal / {args.divisions:g}: capmesh 1 thread and gmsh front2d ({b.gmsh} -2 -nt 1), "
          f"time limit {args.time_limit:g} s, every mesh measured by capmesh-bench-eval.\n")
    print("| file | capmesh status | triangles | s | gamma mean | min angle | inverted | goal "
          "| gmsh status | triangles | s | gamma mean | min angle | inverted | goal | time ratio | tris/s ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    met = {t: 0 for t in TOOLS}
    ratios, slow, throughput = [], [], []
    for path in models:
        try:
            diag, _ = b.diagonal(path)
        except RuntimeError as e:
            print(f"| {path.name} | cannot prepare: {e} |")
            continue
        h = diag / args.divisions
        runs = {t: b.run(t, path, h, path.stem) for t in TOOLS}
        for t in TOOLS:
            met[t] += meets(runs[t])
        c, g = runs["capmesh 1t"], runs["gmsh front2d"]
        ratio = c.seconds / g.seconds if c.measures and g.measures and g.seconds > 0 else None
        tps = (c.measures["triangles"] / c.seconds) / (g.measures["triangles"] / g.seconds) if ratio and c.seconds > 0 else None
        if tps is not None:
            throughput.append(tps)
        if ratio is not None:
            ratios.append(ratio)
            if ratio > 5:
                slow.append(f"{path.name} {ratio:.1f}x")
        print(f"| {path.name} | {cells(c)} | {cells(g)} | {'' if ratio is None else f'{ratio:.2f}'} "
              f"| {'' if tps is None else f'{tps:.2f}'} |", flush=True)
    n = len(models)
    print()
    for t in TOOLS:
        print(f"- {t}: {met[t]} of {n} files meshed with 0 inverted and no angle under {SMALL_ANGLE:g} degrees")
    if ratios:
        print(f"- capmesh's time over Gmsh's, median over {len(ratios)} files: {statistics.median(ratios):.2f}; "
              f"over 5 times: {len(slow)}" + (f" ({', '.join(slow)})" if slow else ""))
    if throughput:
        print(f"- capmesh's triangles per second over Gmsh's, median: {statistics.median(throughput):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
