#!/usr/bin/env bash
# The main job: install what is missing, build, and fly one full mission of
# the paper's experiment (config/scenarios/paper.yaml: 5 UAVs, 110-cylinder
# forest, TSP-planned POI tour) in lockstep on loopback, then print the
# paper's Tables I and II and the mission metrics (swarm-eval). Extra
# arguments go to swarm-eval, e.g. --scenario default, --runs 3, --out DIR.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$repo/deploy/build.sh"
bin_dir="${SWARM_BUILD_DIR:-$repo/build}/bin"
defaults=()
has_option() {  # has_option NAME ARGS...
  local name="$1"; shift
  for a in "$@"; do [ "$a" = "$name" ] && return 0; done
  return 1
}
has_option --scenario "$@" || defaults+=(--scenario paper)
has_option --out "$@" || defaults+=(--out "$repo/runs/main-$(date +%Y%m%d-%H%M%S)")
exec "$bin_dir/swarm-eval" --repo "$repo" "${defaults[@]}" "$@"
