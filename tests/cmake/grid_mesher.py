#!/usr/bin/env python3
"""grid_mesher.py CAPMESH GRID_PLUGIN_DIR MODELS_DIR WORKDIR

The second mesher (tests/grid_mesher, plain C, node ids of its own) through
the CLI, a job, the report and --isolate, and the host's verdict on meshes
that are wrong in known ways:
  - the unit square on a grid, edge segments on nodes of their own: its whole
    boundary is free (on the model's free edges), no crack, exit 0;
  - the plate with a hole, cells kept by their centre: a staircase around the
    hole, so cracks, boundary edges off the model's edges and a mesh area 2 %
    above the face's, each named, exit 1; with --strict exit 4, nothing written;
  - the plate covered whole, hole and all: the hole's edges are followed by no
    mesh edge and the area is too large, exit 1;
  - the standard sizes block: what a mesher does not honour is said and
    reported, and the mesher built for ABI 1.0 still loads and meshes."""
import json
import os
import subprocess
import sys

capmesh, plugins, models, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
problems = []


def run(args, name):
    out = os.path.join(work, name + ".msh")
    report = os.path.join(work, name + ".json")
    for f in (out, report):
        if os.path.exists(f):
            os.remove(f)
    p = subprocess.run([capmesh, "--plugin-dir", plugins] + args + ["-o", out, "--report", report],
                       capture_output=True, text=True, timeout=300)
    print(f"--- {name}: exit {p.returncode}\n{p.stdout}{p.stderr}")
    r = json.load(open(report)) if os.path.exists(report) else None
    return p, r, out


def expect(cond, what):
    if not cond:
        problems.append(what)


# 1. A one-face model whose segments share no node with the triangles.
p, r, _ = run(["mesh", os.path.join(models, "square.json"), "--mesher", "grid", "--param", 'segments="own"'], "square")
o = r["overall"]
expect(p.returncode == 0, f"square: exit {p.returncode}, not 0")
expect(o["cracks"] == 0, f"square: {o['cracks']} cracks, not 0: its free boundary is not a crack")
expect(o["open_edges"] == 32 and o["free_edges"] == 32, f"square: {o['open_edges']} open, {o['free_edges']} free, not 32 and 32")
expect(o["defects"] == [] and r["status"] == "ok", f"square: {r['status']} with {o['defects']}")
expect(r["mesher"] == "org.example.grid", f"square: meshed by {r['mesher']}")

# 2. A staircase around the hole.
p, r, out = run(["mesh", os.path.join(models, "plane.json"), "--mesher", "grid", "--param", 'trim="cells"',
                 "--param", "divisions=10"], "staircase")
o = r["overall"]
classes = {d["class"]: d for d in o["defects"]}
expect(p.returncode == 1, f"staircase: exit {p.returncode}, not 1")
expect(r["status"] == "degraded", f"staircase: status {r['status']}")
for c in ("crack", "boundary", "area"):
    expect(c in classes, f"staircase: no {c} defect in {sorted(classes)}")
    expect(f"capmesh: mesh: " in p.stderr and c in classes and str(classes[c]["count"]) in p.stderr,
           f"staircase: no line on stderr for {c}")
face = r["faces"][0]
expect(face["mesh_area"] > 1.015 * face["model_area"], f"staircase: mesh area {face['mesh_area']} vs face {face['model_area']}")
expect(o["boundary_edges_off_model_edges"] > 0, "staircase: no boundary edge off the model's edges")
expect(os.path.exists(out), "staircase: the degraded mesh was not written")
p, r, out = run(["mesh", os.path.join(models, "plane.json"), "--mesher", "grid", "--param", 'trim="cells"',
                 "--param", "divisions=10", "--strict"], "staircase_strict")
expect(p.returncode == 4, f"staircase --strict: exit {p.returncode}, not 4")
expect(not os.path.exists(out) and r is None, "staircase --strict: something was written")
expect("nothing written (exit 4)" in p.stderr, "staircase --strict: no line says nothing was written")

# 3. The hole covered over.
p, r, _ = run(["mesh", os.path.join(models, "plane.json"), "--mesher", "grid", "--param", "divisions=10"], "covered")
o = r["overall"]
classes = {d["class"] for d in o["defects"]}
expect(p.returncode == 1, f"covered: exit {p.returncode}, not 1")
expect({"boundary", "area"} <= classes, f"covered: defects {sorted(classes)}")
expect(o["model_edge_samples_uncovered"] > 0, "covered: the hole's edges count as followed")

# 4. A job, and 5. --isolate: byte for byte the same files.
job = {"capmesh_job": 1, "model": {"path": os.path.join(models, "square.json")},
       "mesher": {"plugin": "grid", "parameters": {"divisions": 4}},
       "outputs": [{"path": "job.msh"}, {"path": "job.report.json"}]}
job_path = os.path.join(work, "grid.job.json")
json.dump(job, open(job_path, "w"))
for isolate in ([], ["--isolate"]):
    p = subprocess.run([capmesh, "--plugin-dir", plugins] + isolate + ["run", job_path], capture_output=True, text=True,
                       timeout=300)
    print(f"--- job {isolate}: exit {p.returncode}\n{p.stdout}{p.stderr}")
    expect(p.returncode == 0, f"job {isolate}: exit {p.returncode}")
    data = open(os.path.join(work, "job.msh"), "rb").read()
    if not isolate:
        first = data
    else:
        expect(data == first, "job --isolate: the mesh differs from the run without it")
report = json.load(open(os.path.join(work, "job.report.json")))
expect(report["overall"]["triangles"] == 32, f"job: {report['overall']['triangles']} triangles, not 32")

# 6. The sizes block goes to every mesher; the keys one does not honour are
# said on stderr and listed in the report. afront honours them all.
p, r, _ = run(["mesh", os.path.join(models, "square.json"), "--mesher", "grid", "--size", "0.1", "--min-size", "0.01"], "sized")
expect(p.returncode == 0, f"sized: exit {p.returncode}")
expect("the mesher 'grid' ignores sizes.global, sizes.min" in p.stderr, "sized: no line saying which sizes grid ignores")
expect(r["sizes_ignored"] == ["sizes.global", "sizes.min"], f"sized: sizes_ignored {r['sizes_ignored']}")
p, r, _ = run(["mesh", os.path.join(models, "square.json"), "--size", "0.1", "--min-size", "0.01"], "sized_afront")
expect(p.returncode == 0 and r["sizes_ignored"] == [] and "ignores" not in p.stderr,
       f"sized_afront: exit {p.returncode}, sizes_ignored {r['sizes_ignored'] if r else None}")
expect(r["size"] == 0.1, f"sized_afront: measured against size {r['size']}, not 0.1")

# 7. The same mesher built for ABI 1.0 (no sizes_honoured, no sizes block
# read) loads on this host and meshes; its sizes are said to be ignored.
plugins_1_0 = os.path.join(os.path.dirname(plugins), "grid_1_0")
p = subprocess.run([capmesh, "--plugin-dir", plugins_1_0, "mesh", os.path.join(models, "square.json"), "--mesher", "grid",
                    "--size", "0.1", "-o", os.path.join(work, "grid_1_0.msh")], capture_output=True, text=True, timeout=300)
print(f"--- grid 1.0: exit {p.returncode}\n{p.stdout}{p.stderr}")
expect(p.returncode == 0, f"grid 1.0: exit {p.returncode}")
expect("the mesher 'grid' ignores sizes.global" in p.stderr, "grid 1.0: no line saying it ignores sizes.global")
p = subprocess.run([capmesh, "--plugin-dir", plugins_1_0, "plugins"], capture_output=True, text=True, timeout=60)
expect("org.example.grid" in p.stdout and " 1.0 " in p.stdout, "grid 1.0: not listed as an ABI 1.0 plugin")

# 8. A job's singularities block is the mesher's `singularities` parameter;
# grid's schema has none, so the job is refused and says why.
job["singularities"] = {"layers": False}
json.dump(job, open(job_path, "w"))
p = subprocess.run([capmesh, "--plugin-dir", plugins, "run", job_path], capture_output=True, text=True, timeout=300)
print(f"--- job with singularities: exit {p.returncode}\n{p.stdout}{p.stderr}")
expect(p.returncode == 2 and "/singularities: the mesher 'grid' does not take these singularity options" in p.stderr,
       f"job with singularities: exit {p.returncode}, not 2 with the reason")


if problems:
    sys.exit("\n".join(problems))
print("ok")
