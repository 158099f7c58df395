#!/usr/bin/env python3
"""A family of twisted blades built like the paper's propeller wing, meshed
through the NURBS kernel and, written to STEP, through OpenCASCADE.

Each blade is the NURBS kernel's `blade` primitive (one B-spline face wrapped
over its sharp trailing edge, which is its seam, the tip row collapsed to a
point) with random, seeded parameters: thickness 2-12 % of the chord, twist
0-90 degrees, chord and root radius. Every mesh is at 1/50 of its diagonal and
is held to the goal for such blades: 0 triangles inverted, and within 3 sizes
of the tip a minimum angle of at least 25 degrees and a mean gamma of at
least 0.9 (the report's singular neighbourhood). Prints one row per blade and
kernel and the count that meet the goal:

    python3 bench/blade_family.py [--build build] [--count 50] [--seed 1] [--work DIR]

The primitive's section is clamped and of fixed degree, and its chord tapers
linearly: degree, taper law and periodic sections are not varied yet.
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TIP_MIN_ANGLE, TIP_GAMMA = 25.0, 0.9


def blade_parameters(rng):
    return {"thickness": rng.uniform(0.02, 0.12), "twist_deg": rng.uniform(0, 90), "chord": rng.uniform(0.15, 0.5),
            "root_radius": rng.uniform(0.05, 0.3)}


def judge(report):
    o = report["overall"]
    tips = [s["near"] for s in report.get("singularities", []) if s.get("near")]
    tip_angle = min((t["min_angle_deg"] for t in tips), default=180.0)
    tip_gamma = min((t["gamma_mean"] for t in tips), default=1.0)
    ok = o["inverted"] == 0 and tip_angle >= TIP_MIN_ANGLE and tip_gamma >= TIP_GAMMA
    return o["inverted"], o["angle_deg"]["min"], o["gamma"]["mean"], tip_angle, tip_gamma, ok


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--count", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", default=None, help="where models, meshes and reports go (default: a temporary folder)")
    args = ap.parse_args()
    capmesh = os.path.join(args.build, "bin", "capmesh")
    to_step = os.path.join(args.build, "bin", "nurbs-to-step")
    work = args.work or tempfile.mkdtemp(prefix="capmesh-blades-")
    os.makedirs(work, exist_ok=True)
    rng = random.Random(args.seed)
    met = {"nurbs": 0, "occ": 0}
    runs = {"nurbs": 0, "occ": 0}
    print("| blade | thickness | twist | chord | root | kernel | exit | inverted | min angle | gamma | tip min angle | tip gamma | goal |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for i in range(args.count):
        p = blade_parameters(rng)
        model = os.path.join(work, f"blade{i}.json")
        cmd = [capmesh, "make-model", "blade", "-o", model]
        for k, v in p.items():
            cmd += [f"--{k}", repr(v)]
        subprocess.run(cmd, check=True, capture_output=True)
        step = os.path.join(work, f"blade{i}.step")
        subprocess.run([to_step, model, step], check=True, capture_output=True)
        for kernel, path in (("nurbs", model), ("occ", step)):
            report = os.path.join(work, f"blade{i}.{kernel}.report.json")
            if os.path.exists(report):
                os.remove(report)
            r = subprocess.run([capmesh, "mesh", path, "-o", os.path.join(work, f"blade{i}.{kernel}.msh"), "--report", report,
                                "--threads", "1"], capture_output=True, text=True)
            runs[kernel] += 1
            if r.returncode not in (0, 1) or not os.path.exists(report):
                print(f"| {i} | {p['thickness']:.3f} | {p['twist_deg']:.0f} | {p['chord']:.2f} | {p['root_radius']:.2f} | {kernel} "
                      f"| {r.returncode} | | | | | | no |")
                continue
            inv, angle, gamma, tip_angle, tip_gamma, ok = judge(json.load(open(report)))
            met[kernel] += ok
            print(f"| {i} | {p['thickness']:.3f} | {p['twist_deg']:.0f} | {p['chord']:.2f} | {p['root_radius']:.2f} | {kernel} "
                  f"| {r.returncode} | {inv} | {angle:.2f} | {gamma:.4f} | {tip_angle:.2f} | {tip_gamma:.4f} | {'yes' if ok else 'no'} |")
    print()
    for kernel in ("nurbs", "occ"):
        print(f"{kernel}: {met[kernel]} of {runs[kernel]} blades meet the goal (0 inverted, tip min angle >= "
              f"{TIP_MIN_ANGLE:g}, tip mean gamma >= {TIP_GAMMA:g})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
