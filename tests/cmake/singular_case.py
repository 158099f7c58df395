#!/usr/bin/env python3
"""singular_case.py CAPMESH JOB MIN_ANGLE GAMMA_MEAN MAX_CLOSE_PAIRS MAX_INVERTED[/MAX_INVERTED_WITHOUT_LAYERS] LAYERS

Runs a singularity example job twice, with its layering as given and with
layering off, and checks the first: around every singular point (the
triangles with a node within 3h of it, the report's "near") no inverted
triangle (at most MAX_INVERTED where the TSV row says why), a minimum angle of at least MIN_ANGLE degrees, a mean gamma of at
least GAMMA_MEAN, and at most MAX_CLOSE_PAIRS pairs of nodes closer than h/4.
The run without layers must mesh too, with no more inverted triangles (or at
most MAX_INVERTED_WITHOUT_LAYERS where the row gives it: the plain front's
failure the layers exist to fix); both are printed side by side. Every
singular place must get a number of layers within LAYERS ("LO-HI")."""
import json
import os
import subprocess
import sys

if os.environ.get("CAPMESH_MISSING"):
    print(f"SKIPPED: needs the geometry corpus at {os.environ['CAPMESH_MISSING']}, which is missing")
    sys.exit(77)
capmesh, job_path, min_angle, gamma_mean, max_close = (sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]),
                                                       int(sys.argv[5]))
# MAX_INVERTED may be "ON/OFF": the bounds with layers and without.
max_inverted, _, max_inverted_off = sys.argv[6].partition("/")
max_inverted = int(max_inverted)
max_inverted_off = int(max_inverted_off) if max_inverted_off else None
min_layers, max_layers = (int(x) for x in sys.argv[7].split("-"))
job_dir = os.path.dirname(os.path.abspath(job_path))
job = json.load(open(job_path))


def run(layers):
    variant = dict(job)
    variant["singularities"] = dict(job.get("singularities", {}), layers=layers)
    tag = "on" if layers else "off"
    stem = os.path.basename(job_path).replace(".job.json", "") + "." + tag
    variant["outputs"] = [{"path": stem + ".msh"}, {"path": stem + ".report.json"}]
    path = os.path.join(job_dir, stem + ".job.json")
    json.dump(variant, open(path, "w"), indent=1)
    p = subprocess.run([capmesh, "run", path], capture_output=True, text=True, timeout=1800)
    print(f"--- layers {tag}: exit {p.returncode}\n{p.stdout}{p.stderr}")
    # A degraded mesh (exit 1) is still measured: without layers it often is.
    if p.returncode not in (0, 1):
        sys.exit(f"capmesh run {path} failed")
    report = json.load(open(os.path.join(job_dir, stem + ".report.json")))
    if (p.returncode == 1) != (report["status"] == "degraded"):
        sys.exit(f"capmesh run {path}: exit {p.returncode} but the report says {report['status']}")
    return report


def table(report):
    rows = []
    for s in report["singularities"] or []:
        n = s.get("near", {})
        rows.append((s["face"], s["kind"], s["layers"], n.get("triangles", 0), n.get("inverted", 0),
                     n.get("min_angle_deg", 0), n.get("gamma_mean", 0), n.get("close_pairs", 0)))
    return rows


on, off = run(True), run(False)
print(f"{'face':>4} {'kind':<16} {'layers':>6} {'tris':>5} {'inv':>3} {'min deg':>8} {'gamma':>7} {'close':>5}   | without layers")
for a, b in zip(table(on), table(off)):
    print(f"{a[0]:>4} {a[1]:<16} {a[2]:>6} {a[3]:>5} {a[4]:>3} {a[5]:>8.2f} {a[6]:>7.4f} {a[7]:>5}   | "
          f"{b[3]:>5} {b[4]:>3} {b[5]:>8.2f} {b[6]:>7.4f} {b[7]:>5}")
print(f"overall: {on['overall']['triangles']} triangles, gamma {on['overall']['gamma']['mean']:.4f} | "
      f"without layers {off['overall']['triangles']}, {off['overall']['gamma']['mean']:.4f}")
problems = []
if not on["singularities"]:
    problems.append("no singularity reported")
for r in table(on):
    where = f"face {r[0]} {r[1]}"
    if r[4] > max_inverted: problems.append(f"{where}: {r[4]} inverted")
    if r[5] < min_angle: problems.append(f"{where}: min angle {r[5]:.2f} < {min_angle}")
    if r[6] < gamma_mean: problems.append(f"{where}: gamma mean {r[6]:.4f} < {gamma_mean}")
    if r[7] > max_close: problems.append(f"{where}: {r[7]} node pairs closer than h/4 > {max_close}")
    if not min_layers <= r[2] <= max_layers: problems.append(f"{where}: {r[2]} layers, not in {min_layers}-{max_layers}")
# With layers, the whole mesh must be clean by the host's verdict.
if on["status"] != "ok":
    problems.append("with layers the mesh is degraded: " + ", ".join(f"{d['count']} {d['class']}" for d in on["overall"]["defects"]))
if on["overall"]["inverted"] > max_inverted:
    problems.append(f"{on['overall']['inverted']} inverted triangles in the mesh")
if max_inverted_off is not None:
    if off["overall"]["inverted"] > max_inverted_off:
        problems.append(f"without layers, {off['overall']['inverted']} inverted triangles in the mesh > {max_inverted_off}")
elif off["overall"]["inverted"] > max(max_inverted, on["overall"]["inverted"]) and max_inverted == 0:
    problems.append(f"without layers, {off['overall']['inverted']} inverted triangles in the mesh")
if problems:
    sys.exit("\n".join(problems))
print("ok")
