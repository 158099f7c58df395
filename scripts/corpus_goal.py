"""The corpus goal, in one place for the per-file tests
(tests/cmake/corpus_verdict.py) and the table (scripts/corpus_report.py):
a clean verdict (0 inverted, watertight, no unforced angle under 10 degrees,
every face) and a mean gamma of at least GOAL_GAMMA on the faces at least
three sizes wide; the sizes a file is meshed at; and the list of files known
to miss it (tests/data/corpus_goal_known.tsv: file, divisions, reason)."""
import json
import math
import os
import subprocess

GOAL_GAMMA = 0.95
KNOWN_TSV = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "data",
                         "corpus_goal_known.tsv")


def read_known(path=KNOWN_TSV):
    """{(file name, divisions): reason} from a known TSV."""
    known = {}
    with open(path) as f:
        for line in f:
            cells = line.rstrip("\n").split("\t")
            if not line.startswith("#") and len(cells) >= 3:
                known[(cells[0], float(cells[1]))] = cells[2]
    return known


def inspect(capmesh, model):
    """The model's facts (`capmesh inspect --json`); raises RuntimeError with
    capmesh's message when it cannot read the file."""
    i = subprocess.run([capmesh, "inspect", "--json", model], capture_output=True, text=True, timeout=600)
    if i.returncode != 0:
        raise RuntimeError(f"capmesh inspect {os.path.basename(model)} exited with {i.returncode}: {i.stderr.strip()}")
    return json.loads(i.stdout)


def size_at(facts, divisions):
    """The size 1/divisions of the model's bounding-box diagonal."""
    box = facts["bbox"]
    return math.dist(box[:3], box[3:]) / divisions


def goal_misses(report):
    """What keeps a run's report (capmesh mesh --report) from the goal, one
    string each; empty when it meets it."""
    overall = report["overall"]
    missed = [f"{d['count']} {d['class']}" + (f" ({d['what']})" if d.get("what") else "") for d in overall["defects"]]
    wide = overall["gamma"].get("mean_wide_faces")
    if wide is not None and wide < GOAL_GAMMA:
        missed.append(f"mean gamma on the faces at least 3 sizes wide {wide:.4f} < {GOAL_GAMMA}")
    return missed
