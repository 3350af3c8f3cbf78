#!/usr/bin/env bash
# The main job: install what is missing, build, and fly one full mission of
# the default scenario (simworld, groundstation and 5 agents on loopback).
# Extra arguments go to deploy/launch_local.sh (e.g. --agents 7).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$repo/deploy/build.sh"
run_dir="$repo/runs/main-$(date +%Y%m%d-%H%M%S)"
set +e
"$repo/deploy/launch_local.sh" --agents 5 --config "$repo/config/scenarios/default.yaml" \
  --run-dir "$run_dir" --build-dir "${SWARM_BUILD_DIR:-$repo/build}/bin" "$@"
code=$?
set -e
[ -f "$run_dir/report.md" ] && cat "$run_dir/report.md"
exit $code
