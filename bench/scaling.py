#!/usr/bin/env python3
"""Scaling run: one model meshed by capmesh on 1 thread at sizes giving about
1e4 to 1e6 triangles; wall time and peak memory per triangle, and time against
n log n. With --gmsh, gmsh front2d at the same sizes, side by side.

    python3 bench/scaling.py                        # the OCC torus of ../shared/geometry
    python3 bench/scaling.py --model examples/models/torus.json --gmsh
"""
import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_tools import Bench  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TARGETS = [1e4, 3e4, 1e5, 3e5, 1e6]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "build" / "bench"))
    ap.add_argument("--model", default=str(ROOT.parent / "shared" / "geometry" / "gmsh__Torus_1.brep"))
    ap.add_argument("--targets", type=float, nargs="*", default=TARGETS, help="triangle counts to aim at")
    ap.add_argument("--time-limit", type=float, default=900)
    ap.add_argument("--gmsh", action="store_true", help="also gmsh -algo front2d at each size")
    args = ap.parse_args()

    b = Bench(args.build, args.work, args.time_limit)
    model = Path(args.model)
    if not model.exists():
        raise SystemExit(f"scaling: {model} not found (give --model)")
    if model.suffix == ".json":
        model = b.export_step(model)  # both tools read the same STEP
    diag, _ = b.diagonal(model)
    # Calibrate: triangles grow as 1 / h^2.
    h0 = diag / 50
    probe = b.run("capmesh 1t", model, h0, "scaling-probe", geometry=False)
    if not probe.measures:
        raise SystemExit(f"scaling: the probe run failed: {probe.status} {probe.stderr_tail}")
    n0 = probe.measures["triangles"]
    tools = ["capmesh 1t"] + (["gmsh front2d"] if args.gmsh else [])
    print(f"Scaling on {model.name} (diagonal {diag:.4g}); wall seconds of the whole process; peak RSS.\n")
    print("| tool | h | triangles | s | us / triangle | s / (n log2 n), relative | peak MB | bytes / triangle | gamma mean | min angle |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    first = {}
    for target in args.targets:
        h = h0 * math.sqrt(n0 / target)
        for tool in tools:
            r = b.run(tool, model, h, f"scaling-{int(target)}", geometry=False)
            if not r.measures:
                print(f"| {tool} | {h:.4g} | {r.status} | {r.seconds:.1f} | | | {r.peak_bytes / 2**20:.0f} | | | |", flush=True)
                continue
            n = r.measures["triangles"]
            nlogn = r.seconds / (n * math.log2(n))
            first.setdefault(tool, nlogn)
            print(f"| {tool} | {h:.4g} | {n} | {r.seconds:.2f} | {1e6 * r.seconds / n:.1f} | {nlogn / first[tool]:.2f} | "
                  f"{r.peak_bytes / 2**20:.0f} | {r.peak_bytes / n:.0f} | {r.measures['gamma_mean']:.4f} | "
                  f"{r.measures['min_angle_deg']:.2f} |", flush=True)
    print("\nTargets: time no faster than n log n (the relative column stays near 1 or falls);"
          " under 200 bytes of peak memory per triangle at 1e6 triangles.")


if __name__ == "__main__":
    main()
