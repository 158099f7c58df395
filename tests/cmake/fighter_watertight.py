#!/usr/bin/env python3
"""fighter_watertight.py CAPMESH WORKDIR [NURBS_TO_STEP]

The generic fighter (make-model fighter) is one closed solid across its
parameter ranges: for every combination of length / fuselage_radius (8 to
30), wing_span / fuselage_radius (5 to 30) and two scales the model passes
check-kernel (a closed shell of positive volume among the checks), has 13
faces in one shell and no free edge, and its mesh at the default size is
watertight (no open edge, no crack, no free edge) with no inverted triangle.
Out of range it is refused with one line and exit 2. With NURBS_TO_STEP the
default fighter's STEP export is read by the occ kernel as the same closed
solid (check-kernel passes, volume within 0.1 %) and meshes watertight too."""
import json
import os
import subprocess
import sys

capmesh, work = sys.argv[1], sys.argv[2]
to_step = sys.argv[3] if len(sys.argv) > 3 else None
os.makedirs(work, exist_ok=True)
problems = []


def run(*args):
    return subprocess.run([capmesh, *args], capture_output=True, text=True, timeout=600)


def shell_volume_ratio(model, tag):
    p = run("check-kernel", model, "--json")
    doc = json.loads(p.stdout) if p.stdout.strip() else {"checks": []}
    failed = [c["name"] for c in doc["checks"] if c["status"] == "fail"]
    if p.returncode != 0 or failed:
        problems.append(f"{tag}: check-kernel fails {failed or p.stderr.strip()}")
    volume = [c for c in doc["checks"] if c["name"] == "closed-shell-volume"]
    return -volume[0]["worst"] if volume else None


def check_topology(model, tag):
    counts = json.loads(run("inspect", model, "--json").stdout)["counts"]
    if counts["free_edges"] != 0 or counts["faces"] != 13 or counts["shells"] != 1:
        problems.append(f"{tag}: {counts['faces']} faces, {counts['shells']} shells, {counts['free_edges']} free edges")


def check_mesh(model, tag, *extra):
    stem = os.path.join(work, tag.replace(" ", "_").replace("=", ""))
    p = run("mesh", model, "-o", stem + ".msh", "--report", stem + ".report.json", "--threads", "2", *extra)
    if p.returncode not in (0, 1):
        problems.append(f"{tag}: meshing failed (exit {p.returncode}): {p.stderr.strip()}")
        return None
    o = json.load(open(stem + ".report.json"))["overall"]
    bad = {k: o[k] for k in ("open_edges", "cracks", "free_edges", "inverted", "missing_faces") if o[k]}
    if bad:
        problems.append(f"{tag}: the mesh is not watertight and valid: {bad}")
    return p.returncode


for scale in (1.0, 0.1):
    for length_ratio in (8, 16, 30):
        for span_ratio in (5, 12, 30):
            if scale != 1.0 and (length_ratio, span_ratio) != (16, 12):
                continue
            tag = f"L={length_ratio * scale:g} R={scale:g} span={span_ratio * scale:g}"
            model = os.path.join(work, f"fighter_{length_ratio}_{span_ratio}_{scale:g}.json")
            p = run("make-model", "fighter", "--length", str(length_ratio * scale), "--fuselage_radius", str(scale),
                    "--wing_span", str(span_ratio * scale), "-o", model)
            if p.returncode != 0:
                problems.append(f"{tag}: make-model failed: {p.stderr.strip()}")
                continue
            ratio = shell_volume_ratio(model, tag)
            check_topology(model, tag)
            code = check_mesh(model, tag)
            print(f"{tag}: closed, volume/bbox {ratio:.5f}, mesh exit {code}")

for args, why in ((["--length", "5", "--fuselage_radius", "1"], "8 to 30 times"),
                  (["--wing_span", "2"], "at least 5 times")):
    p = run("make-model", "fighter", *args, "-o", os.path.join(work, "refused.json"))
    if p.returncode != 2 or why not in p.stderr or p.stderr.count("\n") != 1:
        problems.append(f"make-model fighter {' '.join(args)}: expected one line and exit 2, got {p.returncode}: {p.stderr}")

if to_step:
    model = os.path.join(work, "fighter.json")
    step = os.path.join(work, "fighter.step")
    run("make-model", "fighter", "-o", model)
    p = subprocess.run([to_step, model, step], capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        problems.append(f"nurbs-to-step failed: {p.stderr.strip()}")
    else:
        ours, occ = shell_volume_ratio(model, "fighter.json"), shell_volume_ratio(step, "fighter.step")
        check_topology(step, "fighter.step")
        if ours and occ and abs(occ - ours) > 1e-3 * ours:
            problems.append(f"the occ kernel's volume of the STEP differs from ours by more than 0.1 %: {occ} vs {ours}")
        print(f"fighter.step through occ: volume/bbox {occ:.9f}, ours {ours:.9f}")
        check_mesh(step, "fighter step occ")

for p in problems:
    print("FAIL:", p)
sys.exit(1 if problems else 0)
