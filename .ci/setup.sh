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

env -u DISPLAY "$mimesh" render "$out/quadrupeds_eps0.01.mimesh" --level leaves --edges --size 700x500 \
  --weights "1,0,0;0,1,0;0,0,1" -o "$out/adaptive_edges.png"

echo "== main job: error against face count (VTK charts, offscreen)"
env -u DISPLAY "$mimesh" plot "$out/quadrupeds.mimesh" -o "$out/error_vs_faces.png"

echo "== main job: in-between shapes at M4 (cow, bull, triceratops, centroid, pairs)"
third=0.3333333333333333
env -u DISPLAY "$mimesh" render "$out/quadrupeds.mimesh" --level 4 --size 400x300 \
  --weights "1,0,0;0,1,0;0,0,1;$third,$third,0.3333333333333334;0.5,0.5,0;0,0.5,0.5;0.5,0,0.5" \
  -o "$out/morph_strip.png"
"$mimesh" extract "$out/quadrupeds.mimesh" --level 4 \
  --weights "$third,$third,0.3333333333333334" -o "$out/centroid_M4.obj"

echo "== done. Files in $(cd "$out" && pwd):"
echo "   {cow,bull,triceratops}.png       the inputs"
echo "   quadrupeds.mimesh                the MIMesh (mimesh info / extract / error / render read it)"
echo "   quadrupeds_correspondence.mimesh the MIMesh with the correspondence stage (--correspondence)"
echo "   quadrupeds_eps0.01.mimesh, quadrupeds_eps0.001.mimesh   local fits (extract, error, render: --level leaves)"
echo "   adaptive_edges.png               the epsilon 0.01 fit's faces on cow, bull, triceratops"
echo "   morph_strip.png                  cow, bull, triceratops, the centroid (1/3, 1/3, 1/3), and half-way pairs"
echo "   centroid_M4.obj                  the centroid blend at M4"
echo "   error_vs_faces.png               RMS error of M0..M4 against face count, next to quadric decimation"
echo "   Command line: $build_dir/bin/mimesh --help"
echo "   Python: PYTHONPATH=$(cd "$build_dir" && pwd)/lib/python3/dist-packages /usr/bin/python3 -c 'import mimesh'"
