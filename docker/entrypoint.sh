#!/usr/bin/env bash
# Entry point of the swarm image: runs one process of the swarm, chosen by
# environment variables, in the foreground (it becomes PID 1's program, so
# `docker stop` reaches it with SIGTERM).
#
#   SWARM_ROLE         simworld | groundstation | agent                 (required)
#   SWARM_UAV_ID       UAV id of an agent, 1..SWARM_AGENTS        (agents only)
#   SWARM_AGENTS       number of UAVs in the swarm                     (default 5)
#   SWARM_SCENARIO     scenario YAML     (default: the image's config/scenarios/default.yaml)
#   SWARM_RUN_DIR      logs, truth log, reference logs, report   (default /run/swarm)
#   SWARM_DOMAIN_ID    DDS domain id                                   (default 0)
#   SWARM_MODE         lockstep | realtime                      (default lockstep)
#   SWARM_LOG_LEVEL    trace .. error                               (default info)
#   CYCLONEDDS_URI     DDS configuration (default: the image's compose.xml,
#                      pinned to eth0, multicast discovery on that network)
#   SWARM_SECURITY_DIR optional: a deploy/security/make_security.sh output
#                      directory made with --out at the same path as mounted
#                      here; adds this process's identity (DDS Security)
set -euo pipefail

die() { echo "entrypoint: $*" >&2; exit 2; }
role="${SWARM_ROLE:-}"
agents="${SWARM_AGENTS:-5}"
scenario="${SWARM_SCENARIO:-/opt/swarm/config/scenarios/default.yaml}"
run_dir="${SWARM_RUN_DIR:-/run/swarm}"
domain_id="${SWARM_DOMAIN_ID:-0}"
mode="${SWARM_MODE:-lockstep}"
log_level="${SWARM_LOG_LEVEL:-info}"
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file:///opt/swarm/cyclonedds/compose.xml}"

if ! [[ "$agents" =~ ^[0-9]+$ ]] || [ "$agents" -lt 1 ] || [ "$agents" -gt 64 ]; then die "SWARM_AGENTS must be 1..64"; fi
[[ "$domain_id" =~ ^[0-9]+$ ]] || die "SWARM_DOMAIN_ID must be a number"
[ -f "$scenario" ] || die "scenario '$scenario' not found (mount it and set SWARM_SCENARIO)"
mkdir -p "$run_dir" || die "cannot create the run directory '$run_dir'"

case "$role" in
  simworld) identity=simworld ;;
  groundstation) identity=groundstation ;;
  agent)
    id="${SWARM_UAV_ID:-}"
    if ! [[ "$id" =~ ^[0-9]+$ ]] || [ "$id" -lt 1 ] || [ "$id" -gt "$agents" ]; then
      die "SWARM_UAV_ID must be 1..$agents for an agent (got '$id')"
    fi
    identity="agent$id" ;;
  *) die "SWARM_ROLE must be simworld, groundstation or agent (got '$role')" ;;
esac
if [ -n "${SWARM_SECURITY_DIR:-}" ]; then
  [ -f "$SWARM_SECURITY_DIR/config/$identity.xml" ] || die "no identity '$identity' in $SWARM_SECURITY_DIR"
  export CYCLONEDDS_URI="$CYCLONEDDS_URI,file://$SWARM_SECURITY_DIR/config/$identity.xml"
fi

common=(--config "$scenario" --agents "$agents" --domain-id "$domain_id" --log-level "$log_level")
echo "entrypoint: $role${id:+ $id}, $agents UAVs, domain $domain_id, $mode, scenario $scenario, run dir $run_dir"
case "$role" in
  simworld)
    exec simworld "${common[@]}" --mode "$mode" --truth-log "$run_dir/truth" --log-file "$run_dir/simworld.log" ;;
  groundstation)
    exec groundstation "${common[@]}" --report "$run_dir/report.md" --log-file "$run_dir/groundstation.log" ;;
  agent)
    exec agent --id "$id" --mode "$mode" "${common[@]}" --reference-log "$run_dir/reference-$id.csv" \
      --explored-map "$run_dir/explored-$id.bt" --log-file "$run_dir/agent-$id.log" ;;
esac
