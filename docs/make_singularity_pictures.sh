#!/bin/sh
# Draws the close-ups of docs/singularities.md: the blade's collapsed tip,
# meshed with the singularity layers and without, in 3D (--zoom) and in the
# parametric plane (picture-uv --window).
#   sh docs/make_singularity_pictures.sh [BUILD_DIR]
set -e
here=$(cd "$(dirname "$0")" && pwd)
capmesh=${1:-$here/../build}/bin/capmesh
models=$here/../examples/models
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for layers in true false; do
  tag=$([ $layers = true ] && echo layers || echo plain)
  # The blade at the paper's density; its tip is at (0, 0, 1.15).
  "$capmesh" mesh "$models/blade.json" --size 0.004 --param singular_layers=$layers -q \
    -o "$work/blade.msh" --picture "$here/blade_tip_$tag.png" --zoom 0,0,1.15,0.014
  "$capmesh" picture-uv "$models/blade.json" --face 0 --size 0.004 --param singular_layers=$layers \
    --window 0,1,0.97,1 -o "$here/blade_tip_uv_$tag.svg"
done
