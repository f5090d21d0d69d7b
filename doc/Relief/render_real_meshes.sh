#!/bin/sh
# Runs `relief extract` on every mesh of the shared real data and renders the
# labels and heights of each to a PNG (needs python3-matplotlib).
#
#   doc/Relief/render_real_meshes.sh BUILD_DIR DATA_DIR OUT_DIR
set -u
build=${1:?build folder}; data=${2:?folder of shared/data/real}; out=${3:?output folder}
here=$(dirname "$0")
mkdir -p "$out"
# extract_and_render MESH NAME TITLE: OUT/NAME.ply, .json and _labels.png
extract_and_render() {
  if "$build/examples/Relief/relief" extract "$1" -o "$out/$2.ply" --report "$out/$2.json" --quiet; then
    /usr/bin/python3 "$here/render_relief.py" "$out/$2.ply" "$out/${2}_labels.png" --title "$3"
  else
    echo "$3: extraction failed (exit $?), nothing to render"
  fi
}
for mesh in bumpy_plane.off dragon_relief_256.off pizza.obj mountain.obj bumpy-cube.obj wcoin_coin.stl; do
  extract_and_render "$data/$mesh" "${mesh%.*}" "$mesh"
done
# the ModelRelief height maps (512 x 512 samples, 100 / 511 apart), at every
# second sample; the dragon's is dragon_relief_256.off above
for map in modelrelief_scallop.sfp; do
  name=${map%.*}_256
  if "$build/examples/Relief/relief_generate" --height-map "$data/$map" --samples 512 512 --spacing 0.195694716 \
      --stride 2 -o "$out/$name.off" >/dev/null; then
    extract_and_render "$out/$name.off" "$name" "$map (every 2nd sample)"
  else
    echo "$map: cannot be triangulated, nothing to render"
  fi
done
