#!/usr/bin/env bash
# The README's first command: installs every dependency, builds, and runs the main job on
# the default data (the quadruped set cow, bull, triceratops): checks each mesh, renders
# each offscreen to a PNG, and says where the files are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/build.sh
build_dir=${MIMESH_BUILD_DIR:-build}
mimesh="$build_dir/bin/mimesh"
meshes="$build_dir/Data/meshes"
out="$build_dir/output"
mkdir -p "$out"

echo "== main job: check and render the default meshes"
"$mimesh" check "$meshes/cow.off" "$meshes/bull.off" "$meshes/triceratops.off"
for m in cow bull triceratops; do
  env -u DISPLAY "$mimesh" render "$meshes/$m.off" -o "$out/$m.png" --size 800x600
done
echo "== done. Images: $(cd "$out" && pwd)/{cow,bull,triceratops}.png"
echo "   Command line: $build_dir/bin/mimesh --help"
echo "   Python: PYTHONPATH=$(cd "$build_dir" && pwd)/lib/python3/dist-packages /usr/bin/python3 -c 'import mimesh'"
