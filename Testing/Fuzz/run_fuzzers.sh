#!/usr/bin/env bash
# Usage: [MIMESH_FUZZ_TARGETS="obj ply"] Testing/Fuzz/run_fuzzers.sh [SECONDS_PER_TARGET]
#        (default: every target, 60 s each)
# Configures and builds the fuzz build (MIMESH_FUZZ: clang 14, ASan + UBSan, libFuzzer) into
# ${MIMESH_FUZZ_DIR:-build-fuzz}, seeds each target's corpus (corpus/TARGET) from the test
# data, runs each target for the given time and prints per target the executions, seconds and
# new crashes (kept in crashes/TARGET, logs in logs/TARGET.log). Exits non-zero if any target
# crashed. Meshes of the normal build (${MIMESH_BUILD_DIR:-build}/Data/meshes) and its
# `mimesh` (for .mimesh seeds) are used when present. Testing/Fuzz/README.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
fuzz=${MIMESH_FUZZ_DIR:-build-fuzz}
normal=${MIMESH_BUILD_DIR:-build}
seeds=Testing/Fuzz/seeds
# MIMESH_FUZZ_TARGETS picks some of them (e.g. "obj ply vtp", the mesh gate's).
read -r -a targets <<< "${MIMESH_FUZZ_TARGETS:-off obj ply stl vtp base landmarks mimesh}"
# -max_len per format: meshes up to 80 kB (the seeds' size), JSON and .mimesh files smaller.
declare -A max_len=([off]=80000 [obj]=32768 [ply]=32768 [stl]=32768 [vtp]=32768 [base]=4096
  [landmarks]=4096 [mimesh]=8192)

if [ ! -f "$fuzz/build.ninja" ]; then
  echo "== configuring $fuzz"
  cmake -S . -B "$fuzz" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMIMESH_FUZZ=ON \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DBUILD_TESTING=OFF \
    -DPython3_EXECUTABLE=/usr/bin/python3 > "$fuzz.configure.log" 2>&1 ||
    { cat "$fuzz.configure.log"; exit 1; }
fi
echo "== building $fuzz"
start=$(date +%s)
cmake --build "$fuzz" -j "$(nproc)" > "$fuzz/build.log" 2>&1 || { tail -50 "$fuzz/build.log"; exit 1; }
echo "   built in $(($(date +%s) - start)) s"

echo "== seeding $fuzz/corpus"
corpus="$fuzz/corpus"
mkdir -p "$fuzz/crashes" "$fuzz/logs"
for t in off obj ply stl vtp base landmarks mimesh; do mkdir -p "$corpus/$t" "$fuzz/crashes/$t"; done
small_meshes=(Testing/Data/Meshes/*.off "$seeds"/off/*.off)
for m in pig cactus hand; do
  [ -f "$normal/Data/meshes/$m.off" ] && small_meshes+=("$normal/Data/meshes/$m.off")
done
cp "${small_meshes[@]}" "$corpus/off/"
/usr/bin/python3 Testing/Fuzz/make_seeds.py "$corpus" Testing/Data/Meshes/ok_*.off \
  Testing/Data/Meshes/torus_4x4.off "$seeds"/off/*.off
cp "$seeds"/base/*.json Data/*.json "$corpus/base/"
cp "$seeds"/base/*.json Data/*.json "$corpus/landmarks/"
cp "$seeds"/mimesh/*.mimesh "$corpus/mimesh/"
if [ -x "$normal/bin/mimesh" ]; then
  # .mimesh seeds as the current writer writes them: level 1, binary, text, double.
  work=$(mktemp -d)
  cp "$seeds"/base/tetrahedron.json "$work/base.json"
  cp "$seeds"/off/icosahedron.off "$work/a.off"
  cp "$seeds"/off/icosahedron.off "$work/b.off"
  for form in "" --text --double "--text --double"; do
    name=level1$(echo "$form" | tr -d ' -')
    # shellcheck disable=SC2086
    "$normal/bin/mimesh" build "$work/base.json" --level 1 $form -o "$corpus/mimesh/$name.mimesh" > /dev/null
  done
  rm -rf "$work"
fi

echo "== running ${#targets[@]} targets for $seconds s each (ASan + UBSan)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=0:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
printf '%-10s %12s %8s %12s\n' target executions seconds new_crashes
failed=0
for t in "${targets[@]}"; do
  before=$(find "$fuzz/crashes/$t" -type f | wc -l)
  start=$(date +%s)
  status=0
  "$fuzz/bin/fuzz_$t" -max_len="${max_len[$t]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$fuzz/crashes/$t/" \
    "$corpus/$t" > "$fuzz/logs/$t.log" 2>&1 || status=$?
  elapsed=$(($(date +%s) - start))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$fuzz/logs/$t.log" | awk '{print $2}' | tail -1)
  new=$(($(find "$fuzz/crashes/$t" -type f | wc -l) - before))
  printf '%-10s %12s %8s %12s\n' "$t" "${execs:-?}" "$elapsed" "$new"
  if [ "$status" -ne 0 ] || [ "$new" -gt 0 ]; then
    failed=1
    echo "   fuzz_$t failed (exit $status): $fuzz/logs/$t.log, $fuzz/crashes/$t/"
  fi
done
exit $failed
