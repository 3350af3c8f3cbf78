#!/usr/bin/env bash
# Health check of a swarm container (docker/Dockerfile HEALTHCHECK, compose
# healthcheck): the role's process is PID 1 and alive, and an agent's own
# heartbeat is visible on the DDS network (swarm-monitor, 2 s window), which
# proves discovery and the data path work, not just that the process runs.
set -uo pipefail
# The monitor's observation window, s; inside the HEALTHCHECK timeout (8 s).
readonly window_s=2
role="${SWARM_ROLE:-}"
[ "$(cat /proc/1/comm 2> /dev/null)" = "$role" ] || { echo "unhealthy: PID 1 is not $role"; exit 1; }
[ "$role" = agent ] || exit 0
uri="${CYCLONEDDS_URI:-file:///opt/swarm/cyclonedds/compose.xml}"
if [ -n "${SWARM_SECURITY_DIR:-}" ]; then
  # Under DDS Security the monitor needs an identity of its own.
  uri="${uri%%,*},file://$SWARM_SECURITY_DIR/config/monitor.xml"
fi
snapshot="$(CYCLONEDDS_URI="$uri" swarm-monitor --once --json --window "$window_s" \
  --domain-id "${SWARM_DOMAIN_ID:-0}" 2> /dev/null)" || { echo "unhealthy: swarm-monitor failed"; exit 1; }
if echo "$snapshot" | grep -Eq "\"id\": ?${SWARM_UAV_ID:-0}[,}]"; then exit 0; fi
echo "unhealthy: no heartbeat of UAV ${SWARM_UAV_ID:-?} on domain ${SWARM_DOMAIN_ID:-0}"
exit 1
