#!/usr/bin/env bash
# The main job: install what is missing, build, and fly one full mission of
# the default scenario (simworld, groundstation and 5 agents on loopback).
# Extra arguments go to deploy/launch_local.sh (e.g. --agents 7).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$repo/deploy/build.sh"
run_dir="$repo/runs/main-$(date +%Y%m%d-%H%M%S)"
bin_dir="${SWARM_BUILD_DIR:-$repo/build}/bin"
config="$repo/config/scenarios/default.yaml"
# A --config among the extra arguments also selects the scenario of the report.
args=("$@")
for ((i = 0; i < ${#args[@]} - 1; i++)); do
  [ "${args[$i]}" = "--config" ] && config="${args[$((i + 1))]}"
done
set +e
"$repo/deploy/launch_local.sh" --agents 5 --config "$config" --run-dir "$run_dir" \
  --build-dir "$bin_dir" "$@"
code=$?
set -e
[ -f "$run_dir/report.md" ] && cat "$run_dir/report.md"
# The paper's tables for this run (formation and trajectory deviation).
if ls "$run_dir"/reference-*.csv > /dev/null 2>&1; then
  echo
  "$bin_dir/swarm-report" "$run_dir" --config "$config" || true
fi
exit $code
