#!/bin/sh
# Draws the close-ups of docs/singularities.md: the blade's collapsed tip and
# the fighter's fin tip, meshed with the singularity layers and without, in 3D (--zoom) and in the
# parametric plane (picture-uv --window).
#   sh docs/make_singularity_pictures.sh [BUILD_DIR]
set -e
here=$(cd "$(dirname "$0")" && pwd)
capmesh=${1:-$here/../build}/bin/capmesh
models=$here/../examples/models
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A degraded mesh (exit 1) is drawn too: without layers that is the point.
mesh() { "$capmesh" mesh "$@" || [ $? -eq 1 ]; }
for layers in true false; do
  tag=$([ $layers = true ] && echo layers || echo plain)
  # The blade at the paper's density; its tip is at (0, 0, 1.15).
  mesh "$models/blade.json" --size 0.004 --param singularities.layers=$layers -q \
    -o "$work/blade.msh" --picture "$here/blade_tip_$tag.png" --zoom 0,0,1.15,0.014
  "$capmesh" picture-uv "$models/blade.json" --face 0 --size 0.004 --param singularities.layers=$layers \
    --window 0,1,0.97,1 -o "$here/blade_tip_uv_$tag.svg"
done
for layers in true false; do
  tag=$([ $layers = true ] && echo layers || echo plain)
  # The fighter at h = 0.2, as examples/singularities/paper_fighter.job.json;
  # the fin's tip is at (9.5, 0, 2.195), on faces 8 and 9.
  mesh "$models/fighter.json" --size 0.2 --param singularities.layers=$layers -q \
    -o "$work/fighter.msh" --picture "$here/fighter_fin_tip_$tag.png" --zoom 9.5,0,2.195,0.6
  "$capmesh" picture-uv "$models/fighter.json" --face 8 --size 0.2 --param singularities.layers=$layers \
    --window 0,1,0.6,1 -o "$here/fighter_fin_tip_uv_$tag.svg"
done
# The fighter at the paper's density (h = 0.032, about 137 000 triangles):
# the right wing's root where its leading edge enters the fuselage, at
# (3.91, 0.6, 0), and its tip, at (7, 3.5, 0).
mesh "$models/fighter.json" --size 0.032 --threads 2 -q -o "$work/fighter.msh" \
  --picture "$here/fighter_wing_root.png" --zoom 3.91,0.6,0,0.35
mesh "$models/fighter.json" --size 0.032 --threads 2 -q -o "$work/fighter.msh" \
  --picture "$here/fighter_wing_tip.png" --zoom 7,3.5,0,0.12
