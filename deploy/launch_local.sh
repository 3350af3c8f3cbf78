#!/usr/bin/env bash
# Starts one local swarm: simworld, groundstation and N agents, all on the
# loopback interface (deploy/cyclonedds/local.xml), one log file per process
# in the run directory. Stops everything on Ctrl-C, or when the mission ends
# (groundstation exits, unless killed by a signal) or the simulation ends
# (simworld exits). Exit code 0 only if every process exited 0.
set -uo pipefail

usage() {
  cat <<'USAGE'
Usage: deploy/launch_local.sh --agents N [options]

  --agents N         number of agent processes (UAV ids 1..N)          (required)
  --config FILE      scenario YAML          (default: config/scenarios/default.yaml)
  --run-dir DIR      where logs, truth log and report go (default: runs/<timestamp>)
  --mode MODE        lockstep or realtime                          (default: lockstep)
  --duration S       cap on simulated seconds (overrides simworld.max_duration_s)
  --max-rtf F        lockstep: at most F simulated s per wall s, 0 = no limit (overrides
                     simworld.lockstep.max_real_time_factor; same result, paced)
  --domain-id D      DDS domain id                                        (default: 0)
  --build-dir DIR    where the executables are                  (default: build/bin)
  --log-level LEVEL  trace, debug, info, warn, error                    (default: info)
  --no-groundstation simworld and the agents only: the agents wait for a mission
                     from another dispatcher (swarm-console --scenario); the run
                     ends with the simulation
  --secure           DDS Security: authentication, access control and encryption with
                     one identity per process (deploy/security/make_security.sh makes
                     them on first use in $SWARM_SECURITY_DIR, default
                     deploy/security/generated; see docs/deployment.md)
  -h, --help         this text

Files in the run directory: simworld.log, groundstation.log, agent-<id>.log,
pids (name pid per line), truth/ (ground-truth log), reference-<id>.csv
(each agent's references, docs/logs.md), planner-<id>.csv (one row per
local replan), explored-<id>.bt (each agent's
explored-area map, OctoMap), explored-merged.bt (the ground station's live map
of the agents' map updates, with agent.map_share on; kill -USR1 the ground
station to write it during the mission), report.md, usage-<name>.yaml (each
process's CPU time and DDS samples per topic, written when it ends).
USAGE
}

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
agents=""
config="$repo/config/scenarios/default.yaml"
run_dir=""
mode="lockstep"
duration=""
max_rtf=""
domain_id=0
bin_dir="$repo/build/bin"
log_level="info"
secure=0
groundstation=1

while [ $# -gt 0 ]; do
  case "$1" in
    --agents) agents="${2:-}"; shift 2 ;;
    --config) config="${2:-}"; shift 2 ;;
    --run-dir) run_dir="${2:-}"; shift 2 ;;
    --mode) mode="${2:-}"; shift 2 ;;
    --duration) duration="${2:-}"; shift 2 ;;
    --max-rtf) max_rtf="${2:-}"; shift 2 ;;
    --domain-id) domain_id="${2:-}"; shift 2 ;;
    --build-dir) bin_dir="${2:-}"; shift 2 ;;
    --log-level) log_level="${2:-}"; shift 2 ;;
    --secure) secure=1; shift ;;
    --no-groundstation) groundstation=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "launch_local.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

if ! [[ "$agents" =~ ^[0-9]+$ ]] || [ "$agents" -lt 1 ] || [ "$agents" -gt 64 ]; then
  echo "launch_local.sh: --agents must be a number from 1 to 64 (got '${agents}')" >&2; exit 2
fi
if [ "$mode" != lockstep ] && [ "$mode" != realtime ]; then
  echo "launch_local.sh: --mode must be lockstep or realtime (got '$mode')" >&2; exit 2
fi
if [ -n "$max_rtf" ] && ! [[ "$max_rtf" =~ ^[0-9]+([.][0-9]+)?$ ]]; then
  echo "launch_local.sh: --max-rtf must be a number >= 0 (got '$max_rtf')" >&2; exit 2
fi
[ -f "$config" ] || { echo "launch_local.sh: scenario file '$config' not found" >&2; exit 2; }
for exe in simworld agent groundstation; do
  [ -x "$bin_dir/$exe" ] || { echo "launch_local.sh: $bin_dir/$exe not found; build first (see README)" >&2; exit 2; }
done
config="$(cd "$(dirname "$config")" && pwd)/$(basename "$config")"
[ -n "$run_dir" ] || run_dir="$repo/runs/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$run_dir" || { echo "launch_local.sh: cannot create run directory '$run_dir'" >&2; exit 2; }
run_dir="$(cd "$run_dir" && pwd)"

# Loopback only (DESIGN.md, "Local networking rule").
export CYCLONEDDS_URI="file://$repo/deploy/cyclonedds/local.xml"
if [ "$secure" -eq 1 ]; then
  security_dir="${SWARM_SECURITY_DIR:-$repo/deploy/security/generated}"
  # Credentials for at least this many agents, made once and then reused.
  if [ ! -f "$security_dir/agents" ] || [ "$(cat "$security_dir/agents")" -lt "$agents" ]; then
    bash "$repo/deploy/security/make_security.sh" --agents "$agents" --out "$security_dir" ||
      { echo "launch_local.sh: cannot make DDS Security credentials in '$security_dir'" >&2; exit 2; }
  fi
  security_dir="$(cd "$security_dir" && pwd)"
fi

common=(--config "$config" --agents "$agents" --domain-id "$domain_id" --log-level "$log_level")
declare -A name_of=()
pids=()
: > "$run_dir/pids"

start() {  # start NAME LOGFILE CMD...
  local name="$1" log="$2"; shift 2
  local uri="$CYCLONEDDS_URI"
  # With --secure each process adds its own identity's <Security> section
  # (agent-3 -> deploy/security/generated/config/agent3.xml).
  [ "$secure" -eq 1 ] && uri+=",file://$security_dir/config/${name//-/}.xml"
  CYCLONEDDS_URI="$uri" "$@" > "$log" 2>&1 &
  local pid=$!
  name_of[$pid]="$name"
  pids+=("$pid")
  echo "$name $pid" >> "$run_dir/pids"
}

sim_args=("${common[@]}" --mode "$mode" --truth-log "$run_dir/truth" --usage-file "$run_dir/usage-simworld.yaml")
[ -n "$duration" ] && sim_args+=(--duration "$duration")
[ -n "$max_rtf" ] && sim_args+=(--max-rtf "$max_rtf")
start simworld "$run_dir/simworld.log" "$bin_dir/simworld" "${sim_args[@]}"
for id in $(seq 1 "$agents"); do
  start "agent-$id" "$run_dir/agent-$id.log" "$bin_dir/agent" --id "$id" --mode "$mode" "${common[@]}" \
    --reference-log "$run_dir/reference-$id.csv" --planner-log "$run_dir/planner-$id.csv" \
    --explored-map "$run_dir/explored-$id.bt" --map-log "$run_dir/map-first-$id.csv" \
    --usage-file "$run_dir/usage-agent-$id.yaml"
done
if [ "$groundstation" -eq 1 ]; then
  start groundstation "$run_dir/groundstation.log" "$bin_dir/groundstation" "${common[@]}" --report "$run_dir/report.md" \
    --explored-map "$run_dir/explored-merged.bt" --usage-file "$run_dir/usage-groundstation.yaml"
fi
echo "launch_local.sh: started simworld, $([ "$groundstation" -eq 1 ] && echo "groundstation and ")$agents agents (domain $domain_id, $mode$([ "$secure" -eq 1 ] && echo ", DDS Security")); logs in $run_dir"

declare -A status_of=()
stopping=0
# Grace period for a clean shutdown after SIGTERM, then SIGKILL.
shutdown_grace_s=10
stop_all() {
  [ "$stopping" -eq 1 ] && return
  stopping=1
  local alive=()
  for pid in "${pids[@]}"; do
    if [ -z "${status_of[$pid]:-}" ]; then kill -TERM "$pid" 2>/dev/null; alive+=("$pid"); fi
  done
  # Watchdog: whatever has not stopped after the grace period is killed.
  ( sleep "$shutdown_grace_s"
    for pid in "${alive[@]}"; do
      kill -0 "$pid" 2>/dev/null && { echo "launch_local.sh: pid $pid did not stop within ${shutdown_grace_s} s, killing it"; kill -KILL "$pid" 2>/dev/null; }
    done ) &
  watchdog=$!
}
trap 'echo "launch_local.sh: interrupted, stopping all processes"; stop_all' INT TERM

watchdog=""
while :; do
  alive=()
  for pid in "${pids[@]}"; do [ -n "${status_of[$pid]:-}" ] || alive+=("$pid"); done
  [ "${#alive[@]}" -eq 0 ] && break
  finished=""
  wait -n -p finished "${alive[@]}" 2>/dev/null
  rc=$?
  finished="${finished:-}"  # unset when a signal interrupted the wait
  done_now=()
  [ -n "$finished" ] && done_now+=("$finished:$rc")
  if [ -z "$finished" ]; then
    # Two children that end at the same moment (e.g. two agents killed at
    # once) are both reaped by bash, but 'wait -n' reports only one and then
    # answers "no such job" for the other forever. 'wait PID' still returns
    # a reaped child's saved status.
    for pid in "${alive[@]}"; do
      if ! kill -0 "$pid" 2>/dev/null; then wait "$pid" 2>/dev/null; done_now+=("$pid:$?"); fi
    done
  fi
  for entry in "${done_now[@]}"; do
    finished="${entry%%:*}"; rc="${entry##*:}"
    status_of[$finished]=$rc
    name="${name_of[$finished]}"
    echo "launch_local.sh: $name (pid $finished) exited with code $rc"
    # The ground station ending the mission, or simworld ending the
    # simulation, ends the run. A ground station killed by a signal does not:
    # after EXECUTE the swarm flies without it (a new one may be started).
    if [ "$stopping" -eq 0 ] && { { [ "$name" = groundstation ] && [ "$rc" -lt 128 ]; } || [ "$name" = simworld ]; }; then
      echo "launch_local.sh: $name finished, stopping the others"
      stop_all
    fi
  done
done
[ -n "$watchdog" ] && kill "$watchdog" 2>/dev/null

failed=0
for pid in "${pids[@]}"; do
  if [ "${status_of[$pid]}" -ne 0 ]; then
    failed=1
    echo "launch_local.sh: FAILED: ${name_of[$pid]} exited with code ${status_of[$pid]} (log: $run_dir/${name_of[$pid]}.log)"
  fi
done
[ -f "$run_dir/report.md" ] && echo "launch_local.sh: mission report: $run_dir/report.md"
exit $failed
