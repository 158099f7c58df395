"""capmesh.batch on a dask LocalCluster of 2 worker processes: the example
models meshed, a broken file and a model whose kernel crashes reported in
the table with their reasons, and a second run that skips what is done."""
import csv
import os
from pathlib import Path

import pytest

pytest.importorskip("distributed", reason="Debian python3-distributed is not installed")
from capmesh.batch import mesh_many  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
PLUGINS = Path(os.environ.get("CAPMESH_TEST_PLUGIN_ROOT", ROOT / "build" / "tests" / "plugins"))


def test_batch_on_a_local_cluster(tmp_path, monkeypatch):
    # The workers (and the capmesh processes they start) find the faulty kernel.
    monkeypatch.setenv("CAPMESH_PLUGIN_PATH", str(PLUGINS / "faulty"))
    examples = sorted(str(p) for p in (ROOT / "examples" / "models").glob("*.json"))
    broken = str(ROOT / "tests" / "data" / "bad_models" / "12_missing_vertex.json")
    crashing = tmp_path / "sphere.faulty"
    crashing.write_text((ROOT / "examples" / "models" / "sphere.json").read_text())
    models = examples + [broken, {"path": str(crashing), "job": {"model": {"kernel": "faulty", "options": {"crash_face": 0}}}}]
    out = tmp_path / "out"
    rows = mesh_many(models, out, workers=2, formats=("msh", "vtu"), size=None, timeout=600)

    by_model = {r["model"]: r for r in rows}
    assert len(rows) == len(examples) + 2
    for m in examples:
        r = by_model[m]
        assert r["verdict"] in ("ok", "degraded"), r
        assert int(r["triangles"]) > 0
        for p in r["outputs"].split(";"):
            assert Path(p).stat().st_size > 0
        assert len(r["outputs"].split(";")) == 2
    assert by_model[broken]["verdict"] == "bad input"
    assert int(by_model[broken]["exit_code"]) == 2
    assert "/edges/1/vertices/1" in by_model[broken]["message"]
    crashed = by_model[str(crashing)]
    assert crashed["verdict"] == "plugin error" and "signal" in crashed["message"], crashed

    with open(out / "results.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert {r["model"] for r in table} == set(by_model)

    # Resumable: a second run meshes only what failed.
    before = {m: Path(by_model[m]["outputs"].split(";")[0]).stat().st_mtime_ns for m in examples}
    again = mesh_many(models, out, workers=2, formats=("msh", "vtu"), timeout=600)
    assert len(again) == len(rows)
    for m in examples:
        assert Path(by_model[m]["outputs"].split(";")[0]).stat().st_mtime_ns == before[m]
