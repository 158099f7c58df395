"""Running the meshers under a time limit, with wall time and peak memory per
run, and measuring every mesh with the one evaluator (capmesh-bench-eval).

Shared by run_bench.py (the corpus table) and scaling.py (the scaling run).
"""
import json
import math
import os
import re
import signal
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Run:
    tool: str                 # e.g. "capmesh 1t", "gmsh front2d"
    status: str = "ok"        # ok | degraded | failed (exit N) | timeout (N s) | no mesh
    seconds: float = 0.0      # wall time of the whole process (read, mesh, write)
    peak_bytes: int = 0       # peak resident set of the process
    measures: dict = field(default_factory=dict)  # the evaluator's JSON
    mesh_seconds: float = 0.0  # the tool's own timing of its edge and face meshing (0: not found)
    stderr_tail: str = ""


def timed(cmd, limit_s, log_path):
    """Runs cmd with a wall-clock limit. Returns (exit code or None on
    timeout, seconds, peak RSS in bytes). stdout+stderr go to log_path."""
    with open(log_path, "wb") as log:
        start = time.monotonic()
        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        deadline = start + limit_s
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() > deadline:
                os.killpg(p.pid, signal.SIGKILL)
                pid, status, usage = os.wait4(p.pid, 0)
                return None, time.monotonic() - start, usage.ru_maxrss * 1024
            time.sleep(0.005)
        seconds = time.monotonic() - start
        p.returncode = os.waitstatus_to_exitcode(status)
        return p.returncode, seconds, usage.ru_maxrss * 1024


def own_mesh_seconds(tool, log_path):
    """The seconds a tool says it spent meshing edges and faces, from its
    log: capmesh's summary line ("... nodes in S s"), Gmsh's "Done meshing
    1D/2D (Wall S s)". Reading, writing and start-up are left out."""
    try:
        text = Path(log_path).read_text(errors="replace")
    except OSError:
        return 0.0
    if tool.startswith("capmesh"):
        m = re.search(r" nodes in ([0-9.eE+-]+) s", text)
        return float(m.group(1)) if m else 0.0
    return sum(float(x) for x in re.findall(r"Done meshing [12]D \(Wall ([0-9.eE+-]+)s", text))


def tail(path, lines=2):
    try:
        text = Path(path).read_text(errors="replace").strip().splitlines()
    except OSError:
        return ""
    return " | ".join(text[-lines:])


class Bench:
    def __init__(self, build_dir, work_dir, time_limit_s, gmsh="gmsh"):
        self.bin = Path(build_dir) / "bin"
        self.capmesh = str(self.bin / "capmesh")
        self.evaluator = str(self.bin / "capmesh-bench-eval")
        self.to_step = str(self.bin / "nurbs-to-step")
        self.work = Path(work_dir)
        self.work.mkdir(parents=True, exist_ok=True)
        self.limit = time_limit_s
        self.gmsh = gmsh
        for exe in (self.capmesh, self.evaluator):
            if not os.access(exe, os.X_OK):
                raise SystemExit(f"bench: {exe} is missing: build first (cmake --build build)")

    def diagonal(self, model):
        out = subprocess.run([self.capmesh, "inspect", "--json", str(model)], capture_output=True, text=True)
        if out.returncode != 0:
            raise RuntimeError(f"{model}: capmesh inspect failed: {out.stderr.strip()}")
        d = json.loads(out.stdout)
        box = d["bbox"]
        return math.dist(box[:3], box[3:]), d["counts"]["faces"]

    def export_step(self, nurbs_model):
        out = self.work / (Path(nurbs_model).stem + ".step")
        r = subprocess.run([self.to_step, str(nurbs_model), str(out)], capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(r.stderr.strip())
        return out

    def command(self, tool, model, h, out):
        """The command line of one tool at target size h."""
        if tool.startswith("capmesh"):
            threads = tool.split()[1].rstrip("t")
            return [self.capmesh, "mesh", str(model), "--size", repr(h), "-o", str(out), "--threads", threads, "-q"]
        algo = tool.split()[1]
        return [self.gmsh, "-2", "-nt", "1", "-algo", algo, "-clmax", repr(h), "-format", "msh41",
                "-o", str(out), str(model)]

    def side_by_side(self, model, h, tag, copies=2):
        """Wall seconds until `copies` independent 1-thread capmesh runs of
        the same job, started together, have all ended (None if one failed
        or ran out of time): against one run alone, what the machine gives
        to parallel work of this kind, whatever the mesher's threading."""
        procs, start = [], time.monotonic()
        for c in range(copies):
            out = self.work / f"{tag}.side_by_side_{c}.msh"
            log = open(self.work / f"{tag}.side_by_side_{c}.log", "wb")
            procs.append((subprocess.Popen(self.command("capmesh 1t", model, h, out), stdout=log,
                                           stderr=subprocess.STDOUT, start_new_session=True), log, out))
        ok = True
        for p, log, out in procs:
            try:
                ok = p.wait(timeout=max(1.0, start + self.limit - time.monotonic())) == 0 and ok
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
                ok = False
            log.close()
            out.unlink(missing_ok=True)
        seconds = time.monotonic() - start
        return seconds if ok else None

    def run(self, tool, model, h, tag, geometry=True):
        slug = f"{tag}.{tool.replace(' ', '_')}"
        out = self.work / f"{slug}.msh"
        log = self.work / f"{slug}.log"
        out.unlink(missing_ok=True)
        r = Run(tool)
        code, r.seconds, r.peak_bytes = timed(self.command(tool, model, h, out), self.limit, log)
        if code is None:
            r.status = f"timeout ({self.limit:g} s)"
            return r
        # capmesh: 1 = written but degraded or incomplete. Gmsh writes its
        # mesh even after errors in some surfaces; both are measured as written.
        if code not in (0, 1) or not out.exists():
            r.status = f"failed (exit {code})" if code else "no mesh"
            r.stderr_tail = tail(log)
            return r
        if code == 1:
            r.status = "degraded"
        r.mesh_seconds = own_mesh_seconds(tool, log)
        try:
            r.measures = self.measure(model, out, h, geometry)
        except RuntimeError as e:
            r.status = "unmeasured"
            r.stderr_tail = str(e)
            return r
        out.unlink(missing_ok=True)  # large; the log stays
        return r

    def measure(self, model, mesh, h, geometry=True):
        """The evaluator's measures of `mesh` against `model` (a dict);
        RuntimeError with its message when it cannot measure."""
        ev = [self.evaluator, str(model), str(mesh), "--size", repr(h)] + ([] if geometry else ["--no-geometry"])
        e = subprocess.run(ev, capture_output=True, text=True)
        if e.returncode != 0:
            raise RuntimeError(e.stderr.strip())
        return json.loads(e.stdout)
