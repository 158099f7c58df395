"""capmesh: CAD surface meshing through kernel and mesher plugins.

    import capmesh
    model = capmesh.load("part.step")      # or a NURBS .json, or any kernel's file
    mesh = capmesh.mesh(model, size=2.0, threads=2)
    mesh.nodes, mesh.triangles, mesh.face_of_triangle   # numpy arrays
    mesh.report["overall"]["gamma"], mesh.write("part.vtu"), mesh.to_meshio()

Errors raise capmesh.Error, whose message is the command line's one line
and whose exit_code is its exit code (2 bad input, 3 plugin, 4 meshing
failed, 130 interrupted). A degraded mesh is returned, with mesh.degraded
True and mesh.messages saying why, unless strict=True, which raises.
"""
import builtins as _builtins
import json as _json

from ._capmesh import (  # noqa: F401
    EXIT_BAD_INPUT, EXIT_DEGRADED, EXIT_INTERRUPTED, EXIT_MESHING_FAILED, EXIT_PLUGIN_ERROR, Error, Mesh, Model,
    plugins)
from . import _capmesh

__all__ = ["Error", "Mesh", "Model", "load", "mesh", "plugins", "open", "make_model"]


def open(plugin_dirs=()):  # noqa: A001 - the registry is opened, as a file is
    """Load the plugins, from `plugin_dirs` first, then CAPMESH_PLUGIN_PATH and
    the bundled ones. Optional: the first call of anything else does it; a
    later call loads `plugin_dirs` too."""
    _capmesh.open([str(d) for d in plugin_dirs])


def load(path, kernel=None, options=None):
    """Load a model: the kernel follows from the extension unless named (an
    id or a short name); `options` is a dict of kernel options."""
    return _capmesh._load(str(path), kernel or "", _json.dumps(options) if options else "")


def mesh(model, size=None, min_size=None, max_size=None, gradation=None, curvature=None, face_sizes=None,
         edge_sizes=None, boxes=None, threads=1, mesher="afront", parameters=None, singularities=None, strict=False,
         max_triangles=50e6, time_limit=0.0, progress=None):
    """Mesh a model (a Model, or a path to load). The sizes are the job's
    standard sizes block (README: sizes); `parameters` are the mesher's own;
    `singularities` is the job's block ({"layers": bool, "max_layers": n}).
    `progress(fraction, stage)` is called as the run advances; raising from
    it, or Ctrl-C, stops the run (capmesh.Error, exit code 130, or
    KeyboardInterrupt)."""
    if not isinstance(model, Model):
        model = load(model)
    sizes = {}
    for key, value in (("global", size), ("min", min_size), ("max", max_size), ("gradation", gradation),
                       ("curvature", curvature), ("faces", face_sizes), ("edges", edge_sizes), ("boxes", boxes)):
        if value is not None:
            sizes[key] = value
    params = dict(parameters or {})
    if singularities is not None:
        params["singularities"] = singularities
    return _capmesh._mesh(model, mesher, _json.dumps(params), _json.dumps(sizes), int(threads), bool(strict),
                          float(max_triangles), float(time_limit), progress)


def _to_meshio(self):
    """The mesh as a meshio.Mesh: triangles with their face (cell_data
    "face") and gamma, nodes with their classification (point_data)."""
    import meshio
    return meshio.Mesh(self.nodes, [("triangle", self.triangles)],
                       point_data={"dim": self.node_dim, "entity": self.node_entity},
                       cell_data={"face": [self.face_of_triangle], "gamma": [self.gamma]})


Mesh.to_meshio = _to_meshio


def make_model(kind, path=None, kernel="nurbs", **parameters):
    """One of a kernel's analytic models (the NURBS primitives: cone, sphere,
    ...; `capmesh make-model --list`), written to `path` (a temporary file
    when None) and loaded."""
    import os
    import tempfile
    text = _capmesh._make_model_text(kind, _json.dumps(parameters), kernel)
    if path is None:
        fd, path = tempfile.mkstemp(prefix=f"capmesh_{kind}_", suffix=".json")
        os.close(fd)
    with _builtins.open(path, "wb") as f:
        f.write(text)
    return load(path)
