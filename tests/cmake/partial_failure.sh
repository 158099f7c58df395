#!/bin/sh
# partial_failure.sh CAPMESH FAULTY_PLUGIN_DIR MODEL.faulty WORKDIR
# One face of the model fails on purpose: the other faces are meshed and
# written, the failure is named with its face and reason, the exit code is 1,
# and the report lists the missing face (and no crack for its open border).
set -u
capmesh=$1 plugins=$2 model=$3 work=$4
mkdir -p "$work" && cd "$work" || exit 1
rm -f partial.msh partial.json partial.err
"$capmesh" --plugin-dir "$plugins" mesh "$model" -o partial.msh --report partial.json \
    --kernel-options '{"fail_face": 3}' 2>partial.err
rc=$?
cat partial.err
[ "$rc" -eq 1 ] || { echo "expected exit 1, got $rc"; exit 1; }
grep -q 'face 3 (wing_left_lower) is missing from the mesh: .*broken on purpose' partial.err || { echo "no per-face failure line"; exit 1; }
grep -q 'the mesh is written, degraded without face(s) 3 (exit 1)' partial.err || { echo "no verdict line"; exit 1; }
[ -s partial.msh ] || { echo "partial.msh not written"; exit 1; }
python3 - <<'PY' || exit 1
import json, sys
r = json.load(open("partial.json"))
o = r["overall"]
faces = {f["face"]: f for f in r["faces"]}
problems = []
if o["missing_faces"] != [3]: problems.append(f"missing_faces {o['missing_faces']}")
if faces[3].get("ok") is not False or faces[3]["triangles"] != 0: problems.append(f"face 3 {faces[3]}")
# A missing face has no figures: no made-up angle or gamma.
if any(k in faces[3] for k in ("gamma", "angle_deg", "band_share", "nodes")): problems.append(f"face 3 has placeholder figures {faces[3]}")
if [d["class"] for d in o["defects"]] != ["missing_face"]: problems.append(f"defects {o['defects']}")
if "broken on purpose" not in faces[3].get("message", ""): problems.append("face 3 has no reason")
if any(not f.get("ok") for k, f in faces.items() if k != 3): problems.append("another face failed")
if sum(f["triangles"] for f in faces.values()) < 2000: problems.append("too few triangles on the other faces")
if o["cracks"] != 0 or o["open_edges_at_missing_faces"] == 0: problems.append(f"cracks {o['cracks']}, open at missing {o['open_edges_at_missing_faces']}")
if o["inverted"] != 0: problems.append("inverted triangles")
if problems: sys.exit("report: " + "; ".join(problems))
print("report ok:", o["triangles"], "triangles, missing", o["missing_faces"])
PY
# The mesh file holds the other eleven faces and nothing of face 3.
grep -q '^\$Elements' partial.msh || { echo "partial.msh has no elements"; exit 1; }
echo ok
