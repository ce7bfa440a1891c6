#!/usr/bin/env bash
# The README's second command: runs the whole test suite (GoogleTest and pytest, all
# through ctest). Builds first if needed, so it also works on a fresh clone.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/build.sh
build_dir=${MIMESH_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" "$@"
