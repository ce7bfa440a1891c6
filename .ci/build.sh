#!/usr/bin/env bash
# Installs the Debian packages listed in .ci/packages.txt (only those missing), then
# configures and builds into ${MIMESH_BUILD_DIR:-build}. Idempotent; used by setup.sh and
# test.sh, so that either works on a fresh Debian 12 machine.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${MIMESH_BUILD_DIR:-build}

mapfile -t packages < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' .ci/packages.txt | awk NF)
# A package counts as present when it is installed or an installed package provides it (a
# nodejs from another source provides npm, and installing Debian's npm would replace it).
provided=$(dpkg-query -W -f='${db:Status-Abbrev}|${Provides}\n' 2>/dev/null |
  awk -F'|' '$1 ~ /^ii/ {print $2}' | tr ',' '\n' | sed -e 's/(.*)//' -e 's/[[:space:]]//g' | awk NF)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    grep -qx -- "$p" <<< "$provided" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "== installing ${#missing[@]} Debian packages: ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$build_dir/build.ninja" ]; then
  echo "== configuring $build_dir"
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3
fi
echo "== building $build_dir"
cmake --build "$build_dir" -j "$(nproc)"

# The test suite's node tools (the Khronos glTF validator), pinned by Testing/Scripts'
# package-lock.json, from the npm registry into $build_dir/tools; again only when the lock
# file changes.
tools="$build_dir/tools"
if ! cmp -s Testing/Scripts/package-lock.json "$tools/package-lock.json" || [ ! -d "$tools/node_modules" ]; then
  echo "== installing the node tools into $tools"
  mkdir -p "$tools"
  cp Testing/Scripts/package.json Testing/Scripts/package-lock.json "$tools/"
  (cd "$tools" && npm ci --no-audit --no-fund --loglevel=error)
fi
