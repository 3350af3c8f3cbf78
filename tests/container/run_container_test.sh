#!/usr/bin/env bash
# Container test, not part of ctest: builds the swarm image with
# podman from a Debian 12 base made locally with debootstrap (no registry is
# reachable: --pull=never), runs deploy/docker-compose.yml with podman-compose
# (simworld, groundstation, 5 agents on one internal bridge network), and
# checks that the mission completes with zero collisions.
#
# The image build compiles the project: on 2 shared cores that takes most of
# the run (see docs/deployment.md for measured times). Needs root and
#   apt-get install podman runc podman-compose debootstrap
#
# Usage: tests/container/run_container_test.sh [--rebuild-base] [--skip-build] [--run-dir DIR]
set -uo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
here="$repo/tests/container"
rebuild_base=0
skip_build=0
run_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --rebuild-base) rebuild_base=1; shift ;;
    --skip-build) skip_build=1; shift ;;
    --run-dir) run_dir="${2:-}"; shift 2 ;;
    -h|--help) sed -n '2,14p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "run_container_test: unknown option '$1'" >&2; exit 2 ;;
  esac
done

fail() { echo "run_container_test: FAIL: $*" >&2; exit 1; }
for tool in podman podman-compose debootstrap runc; do
  command -v "$tool" > /dev/null || fail "$tool missing: apt-get install podman runc podman-compose debootstrap"
done
[ "$(id -u)" -eq 0 ] || fail "needs root"

export CONTAINERS_CONF="$here/containers.conf"
readonly base_image="localhost/bookworm-base"
readonly image="localhost/uav-swarm:test"
readonly project="swarmtest$$"
# podman-compose 1.0.3 ignores the compose file's ipam subnet, so the network
# is made here with it (the name podman-compose looks for: project_network).
readonly network="${project}_swarmnet" subnet="10.232.0.0/24"
# Wall-clock caps (s): the mission itself takes about 30 s.
readonly mission_timeout_s=600
readonly build_jobs=2
[ -n "$run_dir" ] || run_dir="$(mktemp -d /tmp/swarm-container-XXXXXX)"
mkdir -p "$run_dir" && run_dir="$(cd "$run_dir" && pwd)"
rm -rf "${run_dir:?}"/*
t0=$(date +%s)
stamp() { echo "run_container_test: [$(($(date +%s) - t0)) s] $*"; }

compose_cmd=(env SWARM_IMAGE="$image" SWARM_RUN_DIR="$run_dir" SWARM_CONFIG_DIR="$repo/config"
  podman-compose -p "$project" -f "$repo/deploy/docker-compose.yml")
compose() { "${compose_cmd[@]}" "$@"; }
cleanup() {
  compose down > "$run_dir/compose-down.log" 2>&1
  podman network rm -f "$network" >> "$run_dir/compose-down.log" 2>&1
  [ -n "${base_dir:-}" ] && rm -rf "$base_dir"
}
trap cleanup EXIT
trap 'echo "run_container_test: interrupted"; exit 130' INT TERM

# 1. Debian 12 base image, made locally (about 40 s) unless already there.
if [ "$rebuild_base" -eq 1 ] || ! podman image exists "$base_image"; then
  stamp "debootstrap bookworm (minbase)"
  base_dir="$(mktemp -d /tmp/swarm-bookworm-XXXXXX)"
  debootstrap --variant=minbase bookworm "$base_dir" > "$run_dir/debootstrap.log" 2>&1 ||
    fail "debootstrap failed (log $run_dir/debootstrap.log)"
  tar -C "$base_dir" -c . | podman import - "$base_image" > /dev/null || fail "podman import"
  rm -rf "$base_dir"; base_dir=""
fi
# The Dockerfile names the official image; here it is the local one.
podman tag "$base_image" docker.io/library/debian:bookworm || fail "podman tag"

# 2. The image: multi-stage build, no pulls; apt inside reaches Debian's packages.
if [ "$skip_build" -eq 0 ] || ! podman image exists "$image"; then
  stamp "podman build (compiles the project with $build_jobs jobs)"
  # docker format: OCI images drop the HEALTHCHECK instruction.
  podman build --pull=never --network=host --format docker --build-arg JOBS="$build_jobs" -f "$repo/docker/Dockerfile" \
    --ignorefile "$repo/docker/Dockerfile.dockerignore" -t "$image" "$repo" > "$run_dir/build.log" 2>&1 ||
    fail "podman build failed (tail of $run_dir/build.log:) $(tail -20 "$run_dir/build.log")"
fi
stamp "image: $(podman image inspect "$image" --format '{{.Size}}' | awk '{printf "%.0f MB", $1/1e6}')," \
  "runtime packages: $(podman run --rm --entrypoint cat "$image" /opt/swarm/runtime-packages.txt | tr '\n' ' ')"

# 3. The compose swarm, until the ground station ends the mission.
podman network create --internal --subnet "$subnet" --label "io.podman.compose.project=$project" \
  "$network" > /dev/null || fail "podman network create $network"
stamp "podman-compose up (simworld, groundstation, 5 agents)"
timeout "$mission_timeout_s" "${compose_cmd[@]}" up --abort-on-container-exit > "$run_dir/compose-up.log" 2>&1
rc=$?
stamp "compose up exited with $rc"
[ "$rc" -ne 124 ] || fail "mission not over after $mission_timeout_s s (log $run_dir/compose-up.log)"

# 4. Checks on the run directory the containers wrote.
[ -f "$run_dir/report.md" ] || fail "no report.md in $run_dir (log $run_dir/compose-up.log)"
grep -q "outcome: completed" "$run_dir/report.md" || fail "report.md: $(head -5 "$run_dir/report.md")"
for id in 1 2 3 4 5; do
  grep -q -- "-> LANDED" "$run_dir/agent-$id.log" 2> /dev/null || fail "agent $id did not land"
done
podman run --rm --network=none -v "$run_dir:/run/swarm" -v "$repo/config:/scenario:ro" --entrypoint swarm-report \
  "$image" /run/swarm --config /scenario/scenarios/default.yaml --json > "$run_dir/metrics.json" ||
  fail "swarm-report failed"
collisions="$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["collisions"])' "$run_dir/metrics.json")"
[ "$collisions" = "0" ] || fail "$collisions collisions"
stamp "PASS: mission completed in containers, 0 collisions; run dir $run_dir"
