#!/usr/bin/env bash
# The test command: install what is missing, build, and run every test
# (unit, integration, ...) with ctest. Extra arguments go to ctest
# (e.g. -L unit).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SWARM_BUILD_DIR:-$repo/build}"
bash "$repo/deploy/build.sh"
cd "$build_dir"
ctest --output-on-failure -j "${SWARM_JOBS:-$(nproc)}" "$@"
