#!/bin/sh
# Runs `relief extract` on every mesh of the shared real data and renders the
# labels and heights of each to a PNG (needs python3-matplotlib).
#
#   doc/Relief/render_real_meshes.sh BUILD_DIR DATA_DIR OUT_DIR
set -u
build=${1:?build folder}; data=${2:?folder of shared/data/real}; out=${3:?output folder}
here=$(dirname "$0")
mkdir -p "$out"
for mesh in bumpy_plane.off dragon_relief_256.off pizza.obj mountain.obj bumpy-cube.obj wcoin_coin.stl; do
  name=${mesh%.*}
  if "$build/examples/Relief/relief" extract "$data/$mesh" -o "$out/$name.ply" --report "$out/$name.json" --quiet; then
    /usr/bin/python3 "$here/render_relief.py" "$out/$name.ply" "$out/${name}_labels.png" --title "$mesh"
  else
    echo "$mesh: extraction failed (exit $?), nothing to render"
  fi
done
# the ModelRelief height maps (512 x 512 samples, 100 / 511 apart), at every
# second sample; the dragon's is dragon_relief_256.off above
for map in modelrelief_scallop.sfp; do
  name=${map%.*}_256
  if "$build/examples/Relief/relief_generate" --height-map "$data/$map" --samples 512 512 --spacing 0.195694716 \
      --stride 2 -o "$out/$name.off" >/dev/null &&
     "$build/examples/Relief/relief" extract "$out/$name.off" -o "$out/$name.ply" --report "$out/$name.json" --quiet; then
    /usr/bin/python3 "$here/render_relief.py" "$out/$name.ply" "$out/${name}_labels.png" --title "$map (every 2nd sample)"
  else
    echo "$map: extraction failed (exit $?), nothing to render"
  fi
done
