#!/usr/bin/env python3
"""Large faces: capmesh against Gmsh front2d where meshing time matters.

The cone, sphere, torus and blade primitives (written to STEP, so that both
tools read the same geometry; capmesh also reads them through its own NURBS
kernel) and two one-face corpus models, each at the sizes that give about
1e5 and 1e6 triangles (calibrated by a probe run at diagonal / 50). Per run:
wall seconds of the whole process, microseconds per triangle, the mesher's
kernel calls per triangle (capmesh's report), and gamma mean, min angle and
inverted triangles from the one evaluator (capmesh-bench-eval). The last
column is Gmsh front2d's seconds per triangle over the run's: the speed
target is 10.

    python3 bench/large_faces.py                       # everything (about 20-30 min)
    python3 bench/large_faces.py --models cone --targets 1e5
"""
import argparse
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_tools import Bench, timed, tail  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
PRIMITIVES = ["cone", "sphere", "torus", "blade"]
CORPUS = ["geometry-wide/dealii__DTMB-5415_bulbous_bow.iges", "geometry-wide/geomsurf__gen_surf_001.step"]


def models(shared, wanted):
    out = []
    for name in PRIMITIVES:
        out.append((name, ROOT / "examples" / "models" / f"{name}.json"))
    for rel in CORPUS:
        path = Path(shared) / rel
        out.append((path.stem.split("__", 1)[-1], path))
    if wanted:
        out = [m for m in out if m[0] in wanted]
    return out


def kernel_calls_per_triangle(report_path):
    try:
        calls = json.loads(Path(report_path).read_text()).get("kernel_calls") or {}
    except (OSError, ValueError):
        return None
    return calls.get("per_triangle")


def capmesh_run(b, kernel_model, step_model, h, tag, threads):
    """capmesh on `kernel_model` (STEP through OCC, or the NURBS JSON), with
    its report; measured against `step_model` so both kernels are judged on
    the same geometry by the evaluator."""
    slug = f"{tag}.capmesh_{threads}t"
    out, log, report = b.work / f"{slug}.msh", b.work / f"{slug}.log", b.work / f"{slug}.json"
    cmd = [b.capmesh, "mesh", str(kernel_model), "--size", repr(h), "-o", str(out), "--threads", str(threads),
           "-q", "--report", str(report)]
    code, seconds, peak = timed(cmd, b.limit, log)
    if code is None:
        return {"status": f"timeout ({b.limit:g} s)", "seconds": seconds}
    if code not in (0, 1) or not out.exists():
        return {"status": f"failed (exit {code}): {tail(log)}", "seconds": seconds}
    try:
        measures = b.measure(step_model, out, h)
    except RuntimeError as e:
        return {"status": f"unmeasured: {e}", "seconds": seconds}
    out.unlink(missing_ok=True)
    return {"status": "ok" if code == 0 else "degraded", "seconds": seconds, "peak": peak,
            "calls": kernel_calls_per_triangle(report), "measures": measures}


def gmsh_run(b, step_model, h, tag):
    r = b.run("gmsh front2d", step_model, h, tag)
    return {"status": r.status, "seconds": r.seconds, "peak": r.peak_bytes, "calls": None, "measures": r.measures}


def row(model, tool, n_target, r, gmsh_s_per_tri):
    m = r.get("measures")
    if not m:
        return f"| {model} | {tool} | {n_target:.0e} | {r['status']} | | {r['seconds']:.2f} | | | | | | |"
    n = m["triangles"]
    s_per_tri = r["seconds"] / n
    ratio = f"{gmsh_s_per_tri / s_per_tri:.2f}" if gmsh_s_per_tri and not tool.startswith("gmsh") else ""
    calls = f"{r['calls']:.1f}" if r.get("calls") is not None else ""
    status = "" if r["status"] == "ok" else r["status"]
    return (f"| {model} | {tool} | {n_target:.0e} | {status} | {n} | {r['seconds']:.2f} | {1e6 * s_per_tri:.2f} | "
            f"{calls} | {m['gamma_mean']:.4f} | {m['min_angle_deg']:.2f} | {m['inverted']} | {ratio} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "build" / "bench"))
    ap.add_argument("--shared", default=str(ROOT.parent / "shared"))
    ap.add_argument("--models", nargs="*", help="only these (names as in the table)")
    ap.add_argument("--targets", type=float, nargs="*", default=[1e5, 1e6], help="triangle counts to aim at")
    ap.add_argument("--time-limit", type=float, default=600, help="seconds per run")
    args = ap.parse_args()

    b = Bench(args.build, args.work, args.time_limit)
    print("Large faces: wall seconds of the whole process (read, mesh, write), 1 thread unless said;")
    print("calls = the mesher's kernel calls per triangle; every mesh measured by capmesh-bench-eval;")
    print("x gmsh = Gmsh front2d's seconds per triangle over the row's (target: 10).\n")
    print("| model | tool | target | status | triangles | s | us / tri | calls / tri | gamma mean | min angle | "
          "inverted | x gmsh |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, path in models(args.shared, args.models):
        if not path.exists():
            print(f"| {name} | (all) | | missing: {path} |")
            continue
        nurbs = path.suffix == ".json"
        step = b.export_step(path) if nurbs else path
        diag, _ = b.diagonal(step)
        probe = b.run("capmesh 1t", step, diag / 50, f"large-{name}-probe", geometry=False)
        if not probe.measures:
            print(f"| {name} | (all) | | probe failed: {probe.status} {probe.stderr_tail} |")
            continue
        n0 = probe.measures["triangles"]
        for target in args.targets:
            h = diag / 50 * math.sqrt(n0 / target)
            tag = f"large-{name}-{int(target)}"
            g = gmsh_run(b, step, h, tag)
            gmsh_s_per_tri = g["seconds"] / g["measures"]["triangles"] if g.get("measures") else None
            runs = [("capmesh 1t, occ", capmesh_run(b, step, step, h, tag + "-occ", 1)),
                    ("capmesh 2t, occ", capmesh_run(b, step, step, h, tag + "-occ", 2))]
            if nurbs:
                runs += [("capmesh 1t, nurbs", capmesh_run(b, path, step, h, tag + "-nurbs", 1)),
                         ("capmesh 2t, nurbs", capmesh_run(b, path, step, h, tag + "-nurbs", 2))]
            for tool, r in runs + [("gmsh front2d", g)]:
                print(row(name, tool, target, r, gmsh_s_per_tri), flush=True)


if __name__ == "__main__":
    main()
