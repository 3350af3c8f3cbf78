#!/usr/bin/env bash
# Installs what is missing, then configures and builds the project into
# build/ (or $SWARM_BUILD_DIR). Used by run_main.sh and run_tests.sh.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SWARM_BUILD_DIR:-$repo/build}"
jobs="${SWARM_JOBS:-$(nproc)}"

bash "$repo/deploy/install-deps.sh"
echo "build: configuring $build_dir"
mkdir -p "$build_dir"
cmake -S "$repo" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build_dir/configure.log" 2>&1 || {
  cat "$build_dir/configure.log"; echo "build: cmake configure failed" >&2; exit 1; }
echo "build: compiling with $jobs jobs"
cmake --build "$build_dir" -j "$jobs"
