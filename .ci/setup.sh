#!/usr/bin/env bash
# The README's first command: installs every dependency, builds, and runs the main job on
# the default data (the quadruped set cow, bull, triceratops with Data/quadrupeds.json):
# checks each mesh, builds their MIMesh to M4, prints the error table (paper Table 1) at M0,
# M2 and M4, renders a strip of in-between shapes offscreen, and says where the files are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/build.sh
build_dir=${MIMESH_BUILD_DIR:-build}
mimesh="$build_dir/bin/mimesh"
meshes="$build_dir/Data/meshes"
out="$build_dir/output"
mkdir -p "$out"

echo "== main job: check the default meshes"
"$mimesh" check "$meshes/cow.off" "$meshes/bull.off" "$meshes/triceratops.off"
for m in cow bull triceratops; do
  env -u DISPLAY "$mimesh" render "$meshes/$m.off" -o "$out/$m.png" --size 800x600
done

echo "== main job: the MIMesh of cow + bull + triceratops to M4 (partition, parameterization, fit)"
"$mimesh" build "$build_dir/Data/quadrupeds.json" --level 4 -o "$out/quadrupeds.mimesh"
"$mimesh" info "$out/quadrupeds.mimesh"
for level in 0 2 4; do
  echo "== error at M$level (paper Table 1)"
  "$mimesh" error "$out/quadrupeds.mimesh" --level "$level"
done

echo "== main job: the same MIMesh with the correspondence stage (beyond the paper: unfolds faces)"
"$mimesh" build "$build_dir/Data/quadrupeds.json" --level 4 --correspondence -o "$out/quadrupeds_correspondence.mimesh"
"$mimesh" error "$out/quadrupeds_correspondence.mimesh" --level 4

echo "== main job: local fitting (paper section 3.3, Table 1's epsilon columns)"
for epsilon in 0.01 0.001; do
  "$mimesh" build "$build_dir/Data/quadrupeds.json" --epsilon "$epsilon" -o "$out/quadrupeds_eps$epsilon.mimesh"
  echo "== error of the adaptive mesh, epsilon $epsilon (its leaves)"
  "$mimesh" error "$out/quadrupeds_eps$epsilon.mimesh" --level leaves
done

echo "== main job: local fitting with the two-sided error (beyond the paper: faces that bridge a gap of the surface split too), epsilon 0.002"
"$mimesh" build "$build_dir/Data/quadrupeds.json" --epsilon 0.002 --two-sided -o "$out/quadrupeds_eps0.002_two_sided.mimesh"
"$mimesh" error "$out/quadrupeds_eps0.002_two_sided.mimesh" --level leaves

env -u DISPLAY "$mimesh" render "$out/quadrupeds_eps0.01.mimesh" --level leaves --edges --size 700x500 \
  --weights "1,0,0;0,1,0;0,0,1" -o "$out/adaptive_edges.png"

echo "== main job: error against face count (VTK charts, offscreen): uniform levels, an epsilon sweep, face budgets"
mkdir -p "$out/sweep"
for epsilon in 0.02 0.005 0.002; do
  "$mimesh" build "$build_dir/Data/quadrupeds.json" --epsilon "$epsilon" -o "$out/sweep/eps$epsilon.mimesh" > /dev/null
done
for faces in 800 1600 3200 6400 12800; do
  "$mimesh" build "$build_dir/Data/quadrupeds.json" --max-faces "$faces" -o "$out/sweep/faces$faces.mimesh" > /dev/null
done
env -u DISPLAY "$mimesh" plot "$out/quadrupeds.mimesh" "$out"/quadrupeds_eps*.mimesh "$out"/sweep/*.mimesh \
  -o "$out/error_vs_faces.png"

echo "== main job: in-between shapes at M4 (cow, bull, triceratops, centroid, pairs)"
third=0.3333333333333333
env -u DISPLAY "$mimesh" render "$out/quadrupeds.mimesh" --level 4 --size 400x300 \
  --weights "1,0,0;0,1,0;0,0,1;$third,$third,0.3333333333333334;0.5,0.5,0;0,0.5,0.5;0.5,0,0.5" \
  -o "$out/morph_strip.png"
"$mimesh" extract "$out/quadrupeds.mimesh" --level 4 \
  --weights "$third,$third,0.3333333333333334" -o "$out/centroid_M4.obj"

echo "== main job: interpolation paths (section 4.2, Fig. 10): cow -> bull straight, then the left horn's path edited"
"$mimesh" paths "$out/quadrupeds.mimesh" -o "$out/paths.json"
env -u DISPLAY "$mimesh" morph "$out/quadrupeds.mimesh" --level 4 --frames 5 --size 240x180 \
  -o "$out/morph_straight.png"
env -u DISPLAY "$mimesh" morph "$out/quadrupeds.mimesh" --level 4 --frames 5 --size 240x180 \
  --paths Data/quadrupeds-paths.json -o "$out/morph_horn_path.png"
echo "== main job: how the in-betweens keep their shape (linear, local frames, the edited path)"
"$mimesh" inspect "$out/quadrupeds.mimesh" --level 4 --paths Data/quadrupeds-paths.json

echo "== main job: close-ups at M4 of thin parts, cow -> bull -> triceratops (tail, left horn)"
tail_box=$(python3 Data/frame_around.py "$build_dir/Data/quadrupeds.json" tail_tip 0 0.15)
env -u DISPLAY "$mimesh" render "$out/quadrupeds.mimesh" --level 4 --color plain --size 300x300 --azimuth 180 \
  --weights "1,0,0;0.5,0.5,0;0,1,0;0,0.5,0.5;0,0,1" --frame "$tail_box" -o "$out/closeup_tail_M4.png"
horn_box=$(python3 Data/frame_around.py "$build_dir/Data/quadrupeds.json" horn_left 0 0.12)
env -u DISPLAY "$mimesh" render "$out/quadrupeds.mimesh" --level 4 --color plain --size 300x300 --azimuth 60 \
  --weights "1,0,0;0.5,0.5,0;0,1,0;0,0.5,0.5;0,0,1" --frame "$horn_box" -o "$out/closeup_horn_M4.png"

echo "== main job: normal maps (paper section 4.1): bake and print the storage (Table 2), then M3 with blended maps next to M3 and M4 alone"
"$mimesh" bake "$out/quadrupeds.mimesh" -o "$out/normal_maps" --size 512 --format tga --storage
for level in 3 4; do
  env -u DISPLAY "$mimesh" render "$out/quadrupeds.mimesh" --level "$level" --color plain --size 300x240 \
    --weights "1,0,0;0.5,0.5,0;0,1,0;0,0.5,0.5;0,0,1" -o "$out/morph_M$level.png"
done
env -u DISPLAY "$mimesh" render "$out/quadrupeds.mimesh" --level 3 --color plain --size 300x240 \
  --normal-maps "$out/normal_maps" --weights "1,0,0;0.5,0.5,0;0,1,0;0,0.5,0.5;0,0,1" \
  -o "$out/morph_M3_normal_maps.png"

echo "== main job: landmarks suggested for the quadrupeds (their tips, matched; pictures with the tips numbered)"
env -u DISPLAY "$mimesh" landmarks "$meshes/cow.off" "$meshes/bull.off" "$meshes/triceratops.off" \
  -o "$out/suggested_landmarks.json" --render "$out/suggested_landmarks"

echo "== main job: glTF 2.0 export at M4 (cow as the mesh, bull and triceratops as morph targets; animated cow -> bull -> triceratops)"
"$mimesh" export "$out/quadrupeds.mimesh" --level 4 -o "$out/quadrupeds_M4.glb" --animate 0,1,2,0 --seconds 6
"$mimesh" export "$out/quadrupeds.mimesh" --level 4 -o "$out/quadrupeds_M4.gltf" --normal-map 512
NODE_PATH="$build_dir/tools/node_modules" node Testing/Scripts/validate_gltf.js "$out/quadrupeds_M4.glb" "$out/quadrupeds_M4.gltf"
# Blender's import (its shape keys named bull, triceratops) when Blender is installed: it is not
# in .ci/packages.txt (50 packages, 311 MB; apt-get install --no-install-recommends blender).
if command -v blender > /dev/null; then
  blender -b --factory-startup --python-exit-code 1 --python Testing/Scripts/blender_shape_keys.py \
    -- "$out/quadrupeds_M4.glb" bull triceratops 2>&1 | grep -E "^$out|Error" || exit 1
else
  echo "blender is not installed: the shape-key check (Testing/Scripts/blender_shape_keys.py) is skipped"
fi

echo "== done. Files in $(cd "$out" && pwd):"
echo "   {cow,bull,triceratops}.png       the inputs"
echo "   quadrupeds.mimesh                the MIMesh (mimesh info / extract / error / render read it)"
echo "   quadrupeds_correspondence.mimesh the MIMesh with the correspondence stage (--correspondence)"
echo "   quadrupeds_eps0.01.mimesh, quadrupeds_eps0.001.mimesh   local fits (extract, error, render: --level leaves)"
echo "   quadrupeds_eps0.002_two_sided.mimesh   a local fit with the two-sided error (--two-sided)"
echo "   adaptive_edges.png               the epsilon 0.01 fit's faces on cow, bull, triceratops"
echo "   morph_strip.png                  cow, bull, triceratops, the centroid (1/3, 1/3, 1/3), and half-way pairs"
echo "   centroid_M4.obj                  the centroid blend at M4"
echo "   paths.json                       the default (straight) paths of legs 0 -> 1 -> 2, to edit"
echo "   morph_straight.png, morph_horn_path.png   cow -> bull at M4, straight and along Data/quadrupeds-paths.json"
echo "   error_vs_faces.png               RMS error against face count per input: M0..M4, local fits by epsilon and by face budget, quadric decimation"
echo "   sweep/                           the local fits of the plot (epsilon 0.02 .. 0.002, budgets 800 .. 12,800 faces)"
echo "   closeup_tail_M4.png, closeup_horn_M4.png   close-ups (render --frame) of the tail and left horn along the morph"
echo "   normal_maps/{cow,bull,triceratops}.tga   the inputs' normal maps (512 x 512, RLE)"
echo "   morph_M3.png, morph_M4.png, morph_M3_normal_maps.png   cow -> bull -> triceratops at M3, M4, M3 with blended maps"
echo "   suggested_landmarks.json, suggested_landmarks/   the tips matched on every input (mimesh base --landmarks takes it) and each input with its tips numbered"
echo "   quadrupeds_M4.glb, quadrupeds_M4.gltf (+ .bin)   M4 as glTF with 2 morph targets (Blender shape keys, three.js)"
echo "   Command line: $build_dir/bin/mimesh --help"
echo "   Python: PYTHONPATH=$(cd "$build_dir" && pwd)/lib/python3/dist-packages /usr/bin/python3 -c 'import mimesh'"
