"""read_back_with_meshio.py CAPMESH MODEL WORKDIR

Every format capmesh writes, read back by the readers users have: meshio
(Debian python3-meshio) for all of them, and Gmsh's own API (python3-gmsh)
for the MSH files, with and without parametric coordinates. Counts must
match what capmesh printed, and each MSH element block must carry its
physical group."""
import os
import re
import subprocess
import sys

import gmsh
import meshio
import numpy as np

capmesh, model, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
problems = []


def expect(cond, what):
    if not cond:
        problems.append(what)
        print("FAIL:", what)


def mesh(fmt, ext, extra=()):
    out = os.path.join(work, f"{fmt}{'_param' if extra else ''}.{ext}")
    p = subprocess.run([capmesh, "mesh", model, "-o", out, "--format", fmt, *extra], capture_output=True, text=True,
                       timeout=600)
    m = re.search(r": (\d+) triangles, (\d+) nodes", p.stdout)
    if p.returncode not in (0, 1) or not m:
        sys.exit(f"capmesh mesh --format {fmt}: exit {p.returncode}\n{p.stdout}{p.stderr}")
    return out, int(m.group(1)), int(m.group(2))


formats = [("msh41", "msh"), ("msh41-binary", "msh"), ("msh22", "msh"), ("vtu", "vtu"), ("stl", "stl"),
           ("stl-ascii", "stl"), ("obj", "obj")]
for fmt, ext in formats:
    path, triangles, nodes = mesh(fmt, ext)
    try:
        m = meshio.read(path)
    except Exception as e:  # noqa: BLE001 - any reader failure is the finding
        expect(False, f"meshio cannot read {fmt}: {e}")
        continue
    got = sum(len(c.data) for c in m.cells if c.type == "triangle")
    print(f"meshio {fmt}: {len(m.points)} points, {got} triangles (capmesh: {nodes}, {triangles})")
    expect(got == triangles, f"meshio {fmt}: {got} triangles, capmesh wrote {triangles}")
    expect(len(m.points) == nodes, f"meshio {fmt}: {len(m.points)} points, capmesh wrote {nodes}")
    if fmt.startswith("msh"):
        tags = m.cell_data.get("gmsh:physical")
        expect(tags is not None and len(tags) == len(m.cells), f"meshio {fmt}: not every element block has a physical tag")
        triangles_named = sum(len(c.data) for c, t in zip(m.cells, tags or []) if c.type == "triangle" and np.all(t > 0))
        expect(triangles_named == triangles, f"meshio {fmt}: {triangles_named} of {triangles} triangles in a physical group")

# Gmsh's API on the MSH files; the parametric one keeps (u, v) on face nodes.
# (meshio 7.0 refuses parametric nodes, and exits: it is not tried on them.)
gmsh.initialize(["-noenv"])
gmsh.option.setNumber("General.Terminal", 0)
for fmt, extra in [("msh41", ()), ("msh41-binary", ()), ("msh22", ()), ("msh41", ("--msh-parametric",)),
                   ("msh41-binary", ("--msh-parametric",))]:
    path, triangles, nodes = mesh(fmt, "msh", extra)
    gmsh.clear()
    gmsh.open(path)
    tags, _, _ = gmsh.model.mesh.getNodes()
    types, elements, _ = gmsh.model.mesh.getElements(2)
    got = sum(len(e) for t, e in zip(types, elements) if t == 2)
    print(f"gmsh {fmt} {' '.join(extra)}: {len(tags)} nodes, {got} triangles")
    expect(len(tags) == nodes, f"gmsh {fmt} {extra}: {len(tags)} nodes, capmesh wrote {nodes}")
    expect(got == triangles, f"gmsh {fmt} {extra}: {got} triangles, capmesh wrote {triangles}")
    names = [gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups(2)]
    expect(len(names) > 0 and all(names), f"gmsh {fmt} {extra}: the faces' physical groups have no names")
    if extra:
        face_nodes, _, uv = gmsh.model.mesh.getNodes(2, -1, False, True)
        expect(len(face_nodes) > 0 and len(uv) == 2 * len(face_nodes),
               f"gmsh {fmt} --msh-parametric: {len(uv)} parametric values for {len(face_nodes)} face nodes")
gmsh.finalize()

if problems:
    sys.exit("\n".join(problems))
print("ok")
