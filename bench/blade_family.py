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

    python3 bench/blade_family.py [--build build] [--count 50] [--seed 1] [--work DIR] [--no-inverted]

With --no-inverted it exits 1 when any mesh failed or has a triangle inverted
against the surface (the CTest blade_family_never_inverted).

The tip is a thin cone: round the tip point the surface spans a total angle
theta (the report's apex_angle_sum_deg), and its fan needs a triangle on each
side of the leading and trailing edges, four at least, so its angles at the
point are at most theta / 4. Where theta is under 100 degrees the goal's 25
degrees cannot be met by any mesh with a node at the tip; such a floor is the
model's, as a sharp corner's is. The table therefore also counts the goal with
that floor: 0 inverted, every angle not at the tip point at least 25, the fan's
angles at least min(25, theta / 4 - 1), and a mean gamma of at least 0.9 over
the triangles without a corner at the point.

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
    # The goal with the tip's own floor (see above).
    theta = min((t["apex_angle_sum_deg"] for t in tips), default=360.0)
    floor_ok = o["inverted"] == 0 and all(
        t["min_angle_away_deg"] >= TIP_MIN_ANGLE and t["apex_min_angle_deg"] >= min(TIP_MIN_ANGLE, t["apex_angle_sum_deg"] / 4 - 1)
        and t["gamma_mean_away"] >= TIP_GAMMA for t in tips)
    away_angle = min((t["min_angle_away_deg"] for t in tips), default=180.0)
    apex_angle = min((t["apex_min_angle_deg"] for t in tips), default=180.0)
    away_gamma = min((t["gamma_mean_away"] for t in tips), default=1.0)
    return (o["inverted"], o["angle_deg"]["min"], o["gamma"]["mean"], tip_angle, tip_gamma, ok, theta, apex_angle,
            away_angle, away_gamma, floor_ok)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--count", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", default=None, help="where models, meshes and reports go (default: a temporary folder)")
    ap.add_argument("--no-inverted", action="store_true", help="exit 1 when a mesh failed or has an inverted triangle")
    args = ap.parse_args()
    capmesh = os.path.join(args.build, "bin", "capmesh")
    to_step = os.path.join(args.build, "bin", "nurbs-to-step")
    work = args.work or tempfile.mkdtemp(prefix="capmesh-blades-")
    os.makedirs(work, exist_ok=True)
    rng = random.Random(args.seed)
    met = {"nurbs": 0, "occ": 0}
    met_floor = {"nurbs": 0, "occ": 0}
    impossible = {"nurbs": 0, "occ": 0}
    bad = []  # (blade, kernel): failed, or with inverted triangles
    runs = {"nurbs": 0, "occ": 0}
    print("| blade | thickness | twist | chord | root | kernel | exit | inverted | min angle | gamma | tip min angle | tip gamma | goal "
          "| tip theta | fan angle | angle away | gamma away | goal with the tip's floor |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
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
                      f"| {r.returncode} | | | | | | no | | | | | no |")
                bad.append((i, kernel))
                continue
            (inv, angle, gamma, tip_angle, tip_gamma, ok, theta, apex_angle, away_angle, away_gamma,
             floor_ok) = judge(json.load(open(report)))
            met[kernel] += ok
            met_floor[kernel] += floor_ok
            if inv:
                bad.append((i, kernel))
            impossible[kernel] += theta / 4 < TIP_MIN_ANGLE
            print(f"| {i} | {p['thickness']:.3f} | {p['twist_deg']:.0f} | {p['chord']:.2f} | {p['root_radius']:.2f} | {kernel} "
                  f"| {r.returncode} | {inv} | {angle:.2f} | {gamma:.4f} | {tip_angle:.2f} | {tip_gamma:.4f} | {'yes' if ok else 'no'} "
                  f"| {theta:.1f} | {apex_angle:.2f} | {away_angle:.2f} | {away_gamma:.4f} | {'yes' if floor_ok else 'no'} |")
    print()
    for kernel in ("nurbs", "occ"):
        print(f"{kernel}: {met[kernel]} of {runs[kernel]} blades meet the goal (0 inverted, tip min angle >= "
              f"{TIP_MIN_ANGLE:g}, tip mean gamma >= {TIP_GAMMA:g}); on {impossible[kernel]} the tip's theta / 4 is under "
              f"{TIP_MIN_ANGLE:g} degrees, so no mesh can; {met_floor[kernel]} meet it with the tip's floor")
    if args.no_inverted and bad:
        print(f"failed or inverted: {', '.join(f'blade {i} ({k})' for i, k in bad)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
