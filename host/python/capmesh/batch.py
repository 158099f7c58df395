"""Mesh many models on a dask.distributed cluster, one task per model.

    from dask.distributed import Client
    from capmesh.batch import mesh_many
    table = mesh_many(["a.step", "b.igs", ...], "out/", client=Client("tcp://scheduler:8786"),
                      size=2.0, formats=("msh", "vtu"))

Each model is meshed by the `capmesh` command in its own process, so a
model that crashes a plugin fails alone (its row says so) and the worker
lives on. Results and failures go to one table, `out/results.csv` (model,
triangles, seconds, verdict, exit_code, message, and the outputs), written
after each model; a second run skips the models already done (ok or
degraded, with their outputs present), so an interrupted batch resumes.
Without a client, a LocalCluster of `workers` processes is started.
"""
import csv
import json
import os
import shutil
import subprocess
import time
from pathlib import Path

FIELDS = ["model", "triangles", "seconds", "verdict", "exit_code", "message", "outputs"]
VERDICTS = {0: "ok", 1: "degraded", 2: "bad input", 3: "plugin error", 4: "meshing failed", 130: "interrupted"}


def _cli():
    exe = os.environ.get("CAPMESH_CLI") or shutil.which("capmesh")
    if not exe:
        from . import _paths  # the build tree's or the install's command
        exe = _paths.CAPMESH_CLI
    return exe


def mesh_one(model, out_dir, formats=("msh",), size=None, threads=1, job=None, timeout=None):
    """Mesh one model with `capmesh run` on a job written for it (every
    format from one meshing, and a report); returns its table row (a dict).
    Never raises for a bad model: the row carries the verdict and message.
    `job` adds job keys (mesher, sizes, singularities, limits)."""
    model, own_job = _entry(model)
    out_dir = Path(out_dir)
    stem = Path(model).name
    outputs = [str((out_dir / f"{stem}.{ext}").resolve()) for ext in formats]
    report = (out_dir / f"{stem}.report.json").resolve()
    spec = {"capmesh_job": 1, "model": {"path": str(Path(model).resolve())}, "threads": int(threads)}
    for extra in (job or {}, own_job):
        for key, value in extra.items():
            if key == "model":
                spec["model"].update(value)
            else:
                spec[key] = value
    if size is not None:
        spec.setdefault("sizes", {})["global"] = float(size)
    spec["outputs"] = [{"path": p} for p in outputs] + [{"path": str(report)}]
    job_path = out_dir / f"{stem}.job.json"
    job_path.write_text(json.dumps(spec, indent=1))
    for p in outputs + [str(report)]:
        if os.path.exists(p):
            os.remove(p)
    start = time.monotonic()
    try:
        p = subprocess.run([_cli(), "-q", "run", str(job_path)], capture_output=True, text=True, timeout=timeout)
        code, stderr = p.returncode, p.stderr
    except subprocess.TimeoutExpired:
        code, stderr = 4, f"capmesh: {model}: no result within {timeout} s\n"
    seconds = time.monotonic() - start
    if code < 0:
        stderr += f"capmesh: {model}: the meshing process died of signal {-code}\n"
        code = 3
    row = {"model": model, "triangles": "", "seconds": f"{seconds:.3f}", "verdict": VERDICTS.get(code, f"exit {code}"),
           "exit_code": code, "message": "", "outputs": ""}
    if code in (0, 1) and report.exists():
        row["triangles"] = json.loads(report.read_text())["overall"]["triangles"]
        row["outputs"] = ";".join(p for p in outputs if os.path.exists(p))
    lines = [line for line in stderr.splitlines() if line.strip()]
    row["message"] = lines[-1] if lines else ""
    return row


def _entry(model):
    """A model is a path, or {"path": ..., "job": {job keys for it alone}}
    (its kernel and kernel options under "model", its sizes, ...)."""
    if isinstance(model, dict):
        return str(model["path"]), dict(model.get("job", {}))
    return str(model), {}


def _read_table(path):
    if not path.exists():
        return {}
    with open(path, newline="") as f:
        return {row["model"]: row for row in csv.DictReader(f)}


def _write_table(path, rows):
    tmp = path.with_suffix(path.suffix + ".part")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for row in rows.values():
            w.writerow({k: row.get(k, "") for k in FIELDS})
    os.replace(tmp, path)


def _done(row):
    return row.get("verdict") in ("ok", "degraded") and all(Path(p).exists() for p in row.get("outputs", "").split(";") if p)


def mesh_many(models, out_dir, client=None, workers=2, formats=("msh",), size=None, threads=1, job=None,
              timeout=None, table="results.csv"):
    """Mesh every model, one dask task each; returns the table as a list of
    dicts (one per model, in the order given) and writes it to
    out_dir/table as the results come. A model is a path, or a dict
    {"path": ..., "job": {...}} with job keys for that model alone."""
    from dask.distributed import Client, LocalCluster, as_completed
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    table_path = out_dir / table
    rows = _read_table(table_path)
    paths = [_entry(m)[0] for m in models]
    todo = [m for m, p in zip(models, paths) if not (p in rows and _done(rows[p]))]
    own = None
    if client is None and todo:
        own = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(own)
    try:
        futures = [client.submit(mesh_one, m, str(out_dir), tuple(formats), size, threads, job, timeout,
                                 key=f"capmesh-{i}-{Path(_entry(m)[0]).name}", pure=False) for i, m in enumerate(todo)]
        for future in as_completed(futures):
            row = future.result()
            rows[row["model"]] = row
            _write_table(table_path, rows)
    finally:
        if own is not None:
            client.close()
            own.close()
    if not table_path.exists():
        _write_table(table_path, rows)
    return [rows[p] for p in paths if p in rows]
