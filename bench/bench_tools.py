"""Running the meshers under a time limit, with wall time and peak memory per
run, and measuring every mesh with the one evaluator (capmesh-bench-eval).

Shared by run_bench.py (the corpus table) and scaling.py (the scaling run).
"""
import json
import math
import os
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
        ev = [self.evaluator, str(model), str(out), "--size", repr(h)] + ([] if geometry else ["--no-geometry"])
        e = subprocess.run(ev, capture_output=True, text=True)
        if e.returncode != 0:
            r.status = "unmeasured"
            r.stderr_tail = e.stderr.strip()
            return r
        r.measures = json.loads(e.stdout)
        out.unlink(missing_ok=True)  # large; the log stays
        return r
