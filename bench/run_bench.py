#!/usr/bin/env python3
"""capmesh against Gmsh, side by side, at a matched target size.

Models: the NURBS primitives of examples/models exported to STEP (so that both
tools read the same geometry) and every CAD file of ../shared/geometry. Each
is meshed at h = bounding-box diagonal / 50 (--divisions) by capmesh on 1
thread and on all threads, and by `gmsh -2 -nt 1` with front2d, meshadapt and
del2d. One evaluator (capmesh-bench-eval) measures every mesh; the tools' own
reports are not used. A failed or timed-out run is a row of its own.

    python3 bench/run_bench.py                   # everything (about 10-20 min)
    python3 bench/run_bench.py --models torus Cone_1 --time-limit 60
"""
import argparse
import os
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_tools import Bench  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
PRIMITIVES = ["plane", "cylinder", "torus", "cone", "sphere", "octant", "triangle", "blade", "fighter"]


def corpus(geometry, wanted):
    models = [(name, ROOT / "examples" / "models" / f"{name}.json", True) for name in PRIMITIVES]
    only_primitives = wanted and set(wanted) <= set(PRIMITIVES)
    if not Path(geometry).is_dir():
        if not only_primitives:
            raise SystemExit(f"bench: the geometry corpus is missing: expected CAD files in {geometry} (give --geometry)")
        files = []
    else:
        files = sorted(p for p in Path(geometry).iterdir() if p.suffix.lower() in (".step", ".stp", ".iges", ".igs", ".brep"))
    if not files and not only_primitives:
        raise SystemExit(f"bench: no CAD files in {geometry} (give --geometry)")
    models += [(p.stem.split("__", 1)[-1], p, False) for p in files]
    if wanted:
        models = [m for m in models if m[0] in wanted]
        missing = set(wanted) - {m[0] for m in models}
        if missing:
            raise SystemExit(f"bench: unknown model(s): {', '.join(sorted(missing))}")
    return models


def row(model, r, h):
    m = r.measures
    if not m:
        return f"| {model} | {r.tool} | {r.status} | | {r.seconds:.2f} | | | | | | | {r.peak_bytes / 2**20:.0f} |"
    tps = m["triangles"] / r.seconds if r.seconds > 0 else 0
    status = r.status if r.status != "ok" else ""
    return (f"| {model} | {r.tool} | {status} | {m['triangles']} | {r.seconds:.2f} | {tps:,.0f} | "
            f"{m['gamma_mean']:.4f} | {m['gamma_min']:.3f} | {m['min_angle_deg']:.2f} | "
            f"{100 * m['band_share']:.1f} | {m['inverted']} | {r.peak_bytes / 2**20:.0f} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(ROOT / "build"), help="the build folder (default: build)")
    ap.add_argument("--geometry", default=str(ROOT.parent / "shared" / "geometry"))
    ap.add_argument("--work", default=str(ROOT / "build" / "bench"), help="where meshes and logs go")
    ap.add_argument("--models", nargs="*", help="only these (names as in the table)")
    ap.add_argument("--divisions", type=float, default=50, help="h = diagonal / this")
    ap.add_argument("--time-limit", type=float, default=300, help="seconds per run")
    ap.add_argument("--threads", type=int, default=os.cpu_count(), help="'all threads' for capmesh")
    args = ap.parse_args()

    b = Bench(args.build, args.work, args.time_limit)
    tools = ["capmesh 1t", f"capmesh {args.threads}t", "gmsh front2d", "gmsh meshadapt", "gmsh del2d"]
    print(f"capmesh vs Gmsh ({b.gmsh} -2 -nt 1), h = diagonal / {args.divisions:g}, time limit {args.time_limit:g} s;")
    print("wall seconds of the whole process (read, mesh, write); every mesh measured by capmesh-bench-eval.\n")
    print("| model | tool | status | triangles | s | tris/s | gamma mean | gamma min | min angle | band % | inverted | peak MB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    results = {}
    for name, path, is_nurbs in corpus(args.geometry, args.models):
        try:
            model = b.export_step(path) if is_nurbs else path
            diag, faces = b.diagonal(model)
        except RuntimeError as e:
            print(f"| {name} | (all) | cannot prepare: {e} |")
            continue
        h = diag / args.divisions
        runs = {}
        for tool in tools:
            r = b.run(tool, model, h, name)
            runs[tool] = r
            print(row(name, r, h), flush=True)
        pair = b.side_by_side(model, h, name) if faces > 1 else None
        results[name] = (runs, faces, pair)
    summary(results, tools)


def tps(r):
    return r.measures["triangles"] / r.seconds if r.measures and r.seconds > 0 else None


def summary(results, tools):
    one, many = tools[0], tools[1]
    ratios, gamma_ok, angle_ok, speedups = [], [], [], []
    mesh_ratios, ceilings, amdahl = [], [], []
    machine = []
    for name, (runs, faces, pair) in results.items():
        c, g = runs[one], runs["gmsh front2d"]
        if tps(c) and tps(g):
            ratios.append(tps(c) / tps(g))
            if c.mesh_seconds > 0 and g.mesh_seconds > 0:
                mesh_ratios.append(g.mesh_seconds / c.mesh_seconds * c.measures["triangles"] / g.measures["triangles"])
            outside = c.seconds - c.mesh_seconds
            if c.mesh_seconds > 0 and outside > 0:
                # With a mesher taking no time at all, capmesh would still
                # spend `outside` starting, reading and writing.
                ceilings.append(g.seconds / outside * c.measures["triangles"] / g.measures["triangles"])
            gamma_ok.append((name, c.measures["gamma_mean"] - g.measures["gamma_mean"]))
            angle_ok.append((name, c.measures["min_angle_deg"] - g.measures["min_angle_deg"]))
        if faces > 1 and tps(c) and tps(runs[many]):
            speedups.append(runs[one].seconds / runs[many].seconds)
            if pair:
                machine.append(2 * c.seconds / pair)
            if c.mesh_seconds > 0:
                # Amdahl: only the meshing runs on the threads.
                n = int(many.split()[1].rstrip("t"))
                amdahl.append(c.seconds / (c.seconds - c.mesh_seconds + c.mesh_seconds / n))
    print("\nTargets (capmesh 1t against gmsh front2d, models both meshed):")
    if ratios:
        med = statistics.median(ratios)
        print(f"- triangles per second, median ratio over {len(ratios)} models: {med:.2f}x "
              f"(target >= 10x: {'met' if med >= 10 else 'missed'})")
        if mesh_ratios:
            print(f"  - meshing alone (each tool's own timing of its edge and face meshing; start-up, reading and "
                  f"writing left out): median {statistics.median(mesh_ratios):.2f}x")
        if ceilings:
            print(f"  - the most a mesher taking no time could reach, front2d's whole run over capmesh's time outside "
                  f"meshing: median {statistics.median(ceilings):.2f}x")
        bad_g = [f"{n} {d:+.4f}" for n, d in gamma_ok if d < -0.01]
        print(f"- mean gamma no worse than front2d - 0.01: {len(gamma_ok) - len(bad_g)}/{len(gamma_ok)} models"
              + (f"; missed on {', '.join(bad_g)}" if bad_g else ""))
        bad_a = [f"{n} {d:+.2f} deg" for n, d in angle_ok if d < 0]
        print(f"- minimum angle no worse than front2d: {len(angle_ok) - len(bad_a)}/{len(angle_ok)} models"
              + (f"; missed on {', '.join(bad_a)}" if bad_a else ""))
    if speedups:
        med = statistics.median(speedups)
        print(f"- speed-up {many} over {one} on multi-face models, median over {len(speedups)}: {med:.2f}x "
              f"(target >= 1.7x: {'met' if med >= 1.7 else 'missed'})")
        if amdahl:
            print(f"  - the most it could be with only the meshing on threads (Amdahl, from the 1t run): "
                  f"median {statistics.median(amdahl):.2f}x")
        if machine:
            print(f"  - what this machine gives to two such runs: two independent 1t runs side by side do "
                  f"median {statistics.median(machine):.2f}x the work of one in the same time")
    failed = [f"{n}/{t}: {r.status}" for n, (runs, _, _) in results.items() for t, r in runs.items() if not r.measures]
    print(f"- runs without a measured mesh: {len(failed)}" + (f" ({'; '.join(failed)})" if failed else ""))


if __name__ == "__main__":
    main()
