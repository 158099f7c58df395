"""The Python module on the example models and a third-party kernel: arrays,
the report, every writer read back by meshio, errors, progress and Ctrl-C.
Run by CTest (tests/areas/python.cmake) with PYTHONPATH at build/python and
CAPMESH_TEST_PLUGIN_ROOT at the test plugins."""
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import meshio
import numpy as np
import pytest

import capmesh

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "examples" / "models"
PLUGINS = Path(os.environ.get("CAPMESH_TEST_PLUGIN_ROOT", ROOT / "build" / "tests" / "plugins"))


def test_plugins_lists_the_bundled_ones():
    ids = {p["id"] for p in capmesh.plugins()["plugins"]}
    assert {"org.capmesh.afront", "org.capmesh.nurbs"} <= ids


def test_the_three_line_example():
    model = capmesh.load(MODELS / "fighter.json")
    mesh = capmesh.mesh(model, size=0.2, threads=2)
    nodes, triangles, faces = mesh.nodes, mesh.triangles, mesh.face_of_triangle
    assert nodes.dtype == np.float64 and nodes.shape[1] == 3
    assert triangles.dtype == np.int64 and triangles.shape[1] == 3
    assert len(faces) == len(triangles) and faces.min() >= 0 and faces.max() < 13
    assert triangles.min() >= 0 and triangles.max() < len(nodes)
    report = mesh.report
    assert report["overall"]["triangles"] == len(triangles)
    assert report["overall"]["gamma"]["mean"] == pytest.approx(mesh.gamma.mean(), abs=1e-9)
    assert 0 < mesh.gamma.min() <= mesh.gamma.max() <= 1 + 1e-12
    assert report["size"] == 0.2


def test_node_classification_and_parameters():
    mesh = capmesh.mesh(capmesh.load(MODELS / "cylinder.json"), size=0.3)
    dim, entity, param = mesh.node_dim, mesh.node_entity, mesh.node_param
    assert set(np.unique(dim)) <= {0, 1, 2} and (dim == 2).any() and (dim == 1).any()
    assert param.shape == (len(mesh.nodes), 2)
    on_edges = dim == 1
    assert np.all(param[on_edges, 1] == 0)
    assert len(mesh.segments) == len(mesh.edge_of_segment) > 0
    assert entity.min() >= 0


@pytest.mark.parametrize("ext,fmt", [("msh", ""), ("msh", "msh41-binary"), ("msh", "msh22"), ("vtu", ""), ("stl", ""),
                                     ("stl", "stl-ascii"), ("obj", "")])
def test_every_writer_is_read_back_by_meshio(tmp_path, ext, fmt):
    mesh = capmesh.mesh(capmesh.load(MODELS / "torus.json"))
    path = tmp_path / f"torus.{ext}"
    mesh.write(path, format=fmt)
    back = meshio.read(path)
    assert sum(len(c.data) for c in back.cells if c.type == "triangle") == len(mesh.triangles)
    assert len(back.points) == len(mesh.nodes)


def test_to_meshio_carries_face_and_gamma():
    mesh = capmesh.mesh(capmesh.load(MODELS / "sphere.json"))
    m = mesh.to_meshio()
    assert len(m.cells[0].data) == len(mesh.triangles)
    assert np.array_equal(m.cell_data["face"][0], mesh.face_of_triangle)


def test_make_model_and_inspect(tmp_path):
    model = capmesh.make_model("cone", tmp_path / "cone.json", radius=1, height=2)
    info = model.inspect()
    assert info["counts"]["faces"] >= 1 and info["singularities"]
    mesh = capmesh.mesh(model, singularities={"layers": False})
    assert len(mesh.triangles) > 0 and not mesh.degraded


@pytest.mark.parametrize("call,code,says", [
    (lambda: capmesh.load("/no/such/model.step"), 2, "no such file"),
    (lambda: capmesh.mesh(MODELS / "plane.json", parameters={"front_order": "sideways"}), 2, "/front_order"),
    (lambda: capmesh.mesh(MODELS / "plane.json", mesher="nope"), 3, "no mesher plugin 'nope'"),
    (lambda: capmesh.mesh(MODELS / "plane.json", size=1e-4, max_triangles=1000), 2, "more than the limit"),
    (lambda: capmesh.make_model("no-such-kind"), 2, "make-model"),
])
def test_errors_carry_the_command_lines_message_and_exit_code(call, code, says):
    with pytest.raises(capmesh.Error) as e:
        call()
    assert e.value.exit_code == code
    assert says in str(e.value) and "\n" not in str(e.value)


def test_progress_is_reported_and_a_raising_callback_stops_the_run():
    seen = []
    capmesh.mesh(MODELS / "fighter.json", size=0.2, progress=lambda f, stage: seen.append((f, stage)))
    assert seen and all(0 <= f <= 1 for f, _ in seen) and seen[-1][0] == pytest.approx(1)

    def stop(fraction, stage):
        raise RuntimeError("enough")
    with pytest.raises(capmesh.Error) as e:
        capmesh.mesh(MODELS / "fighter.json", size=0.2, progress=stop)
    assert e.value.exit_code == capmesh.EXIT_INTERRUPTED
    # The session is usable again after a stopped run.
    assert len(capmesh.mesh(MODELS / "plane.json").triangles) > 0


def test_a_third_party_kernel(tmp_path):
    capmesh.open([PLUGINS / "sphere"])
    (tmp_path / "r2.sphere").write_text("radius 2\n")
    mesh = capmesh.mesh(tmp_path / "r2.sphere", size=0.5)
    assert mesh.report["kernel"] == "org.example.sphere"
    r = np.linalg.norm(mesh.nodes, axis=1)
    assert np.allclose(r, 2, atol=1e-6)


def test_ctrl_c_stops_a_long_run():
    script = textwrap.dedent(f"""
        import capmesh, sys
        print("start", flush=True)
        capmesh.mesh({str(MODELS / "fighter.json")!r}, size=0.004, max_triangles=1e9)
        print("finished", flush=True)
    """)
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=dict(os.environ))
    assert p.stdout.readline().strip() == "start"
    time.sleep(3)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert "finished" not in out
    assert "KeyboardInterrupt" in err, err
    assert time.monotonic() - sent < 60
