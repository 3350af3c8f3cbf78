#!/usr/bin/env bash
# Multi-host DDS test without containers: one network namespace per process
# (simworld, groundstation, N agents), all joined to one Linux bridge that
# lives in a namespace of its own, on the dedicated test subnet 10.231.0.0/24.
# Nothing is created in the host's namespace, so no traffic can reach the
# host's real interfaces; Cyclone is pinned to each namespace's veth by name
# (tests/net/cyclonedds-netns.xml.in). Optionally every link is impaired
# (loss, delay) and the processes run with DDS Security.
#
# Link impairment: this machine's kernel has no sch_netem
# (CONFIG_NET_SCH_NETEM is not set), so `tc netem` cannot be used. Instead
# each host's inbound UDP on its veth goes through netfilter (iptables):
# loss with the kernel's `statistic --mode random` match, delay with an
# NFQUEUE held by tests/net/delay_queue.py (seeded uniform jitter, like
# netem's default distribution).
# Every directed path A->B passes B's inbound filter exactly once, so each
# link sees the configured loss and delay once, and multicast copies are lost
# independently per receiver.
#
# Flies the scenario's mission across the namespaces and checks: the ground
# station and simworld exit 0, report.md says "outcome: completed", and
# swarm-report counts zero collisions. Writes metrics.json and a one-line
# summary (summary.txt) into the run directory. Exit code 0 only on success.
#
# Every namespace is named netns-swarm-<case>-<pid>-<role> and is deleted on
# every exit path (EXIT/INT/TERM trap); namespaces left by a run that was
# SIGKILLed (its pid is gone) are deleted at the next start.
set -uo pipefail

usage() {
  cat <<'USAGE'
Usage: tests/net/netns_swarm.sh --bin-dir DIR --run-dir DIR [options]

  --bin-dir DIR      where simworld, agent, groundstation, swarm-report are   (required)
  --run-dir DIR      logs, truth log, report.md, metrics.json                  (required)
  --config FILE      scenario YAML        (default: tests/net/data/net_default.yaml)
  --agents N         agent processes, UAV ids 1..N                          (default: 5)
  --case NAME        short name used in the namespace names        (default: plain)
  --loss-pct P       packet loss on every link, percent, 0-50               (default: 0)
  --delay-ms D       mean delay on every link, ms                           (default: 0)
  --jitter-ms J      uniform jitter around the delay, ms (<= D)             (default: 0)
  --seed S           seed of the delay draws                                (default: 1)
  --mode MODE        lockstep or realtime                           (default: lockstep)
  --domain-id D      DDS domain id                                          (default: 0)
  --timeout S        wall-clock cap on the whole mission in seconds        (default: 900)
  --secure DIR       run with DDS Security, credentials in DIR (made there with
                     deploy/security/make_security.sh if DIR has none)
  --max-peer-waits N fail if any agent planned more than N ticks without its peers'
                     trajectories (they were not repaired within
                     agent.peer_sync_timeout_s); default: no check
  --expect-map-share fail unless every agent shared its map and fused its peers'
                     updates (the scenario has agent.map_share on); prints what
                     each agent sent, fused and dropped
  --measure-links N  instead of the swarm: N UDP echoes from the sim namespace to the
                     ground station's, checked against --loss-pct/--delay-ms/--jitter-ms
                     (tests/net/udp_echo.py)
  -h, --help         this text
USAGE
}

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bin_dir=""
run_dir=""
config="$here/data/net_default.yaml"
agents=5
case_name="plain"
loss_pct=0
delay_ms=0
jitter_ms=0
seed=1
mode="lockstep"
domain_id=0
timeout_s=900
secure_dir=""
measure_links=0
max_peer_waits=""
expect_map_share=0

while [ $# -gt 0 ]; do
  case "$1" in
    --bin-dir) bin_dir="${2:-}"; shift 2 ;;
    --run-dir) run_dir="${2:-}"; shift 2 ;;
    --config) config="${2:-}"; shift 2 ;;
    --agents) agents="${2:-}"; shift 2 ;;
    --case) case_name="${2:-}"; shift 2 ;;
    --loss-pct) loss_pct="${2:-}"; shift 2 ;;
    --delay-ms) delay_ms="${2:-}"; shift 2 ;;
    --jitter-ms) jitter_ms="${2:-}"; shift 2 ;;
    --seed) seed="${2:-}"; shift 2 ;;
    --mode) mode="${2:-}"; shift 2 ;;
    --domain-id) domain_id="${2:-}"; shift 2 ;;
    --timeout) timeout_s="${2:-}"; shift 2 ;;
    --secure) secure_dir="${2:-}"; shift 2 ;;
    --measure-links) measure_links="${2:-}"; shift 2 ;;
    --max-peer-waits) max_peer_waits="${2:-}"; shift 2 ;;
    --expect-map-share) expect_map_share=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "netns_swarm: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

fail() { echo "netns_swarm: FAIL: $*" >&2; exit 1; }
if [ -z "$bin_dir" ] || [ -z "$run_dir" ]; then usage >&2; exit 2; fi
if ! [[ "$agents" =~ ^[0-9]+$ ]] || [ "$agents" -lt 1 ] || [ "$agents" -gt 50 ]; then fail "--agents must be 1..50"; fi
[[ "$case_name" =~ ^[a-z0-9]{1,12}$ ]] || fail "--case must be 1-12 lower-case letters or digits"
[[ "$timeout_s" =~ ^[0-9]+$ ]] || fail "--timeout must be whole seconds"
for v in loss_pct delay_ms jitter_ms seed measure_links; do
  [[ "${!v}" =~ ^[0-9]+$ ]] || fail "--${v//_/-} must be a whole number (got '${!v}')"
done
[ "$loss_pct" -le 50 ] || fail "--loss-pct must be 0..50"
[ -z "$max_peer_waits" ] || [[ "$max_peer_waits" =~ ^[0-9]+$ ]] ||
  fail "--max-peer-waits must be a whole number (got '$max_peer_waits')"
[ "$jitter_ms" -le "$delay_ms" ] || fail "--jitter-ms must not exceed --delay-ms"
impairment="loss ${loss_pct}% delay ${delay_ms}ms +-${jitter_ms}ms"
for exe in simworld agent groundstation swarm-report; do
  [ -x "$bin_dir/$exe" ] || fail "$bin_dir/$exe not found; build it first"
done
[ -f "$config" ] || fail "scenario '$config' not found"
[ "$(id -u)" -eq 0 ] || fail "needs root (ip netns, iptables)"
for tool in ip iptables python3; do
  command -v "$tool" > /dev/null || fail "needs $tool (Debian packages iproute2, iptables, python3)"
done
if [ -n "$secure_dir" ] && [ ! -f "$secure_dir/agents" ]; then
  bash "$here/../../deploy/security/make_security.sh" --agents "$agents" --out "$secure_dir" ||
    fail "--secure: cannot make credentials in '$secure_dir'"
fi
if [ -n "$secure_dir" ] && [ "$(cat "$secure_dir/agents")" -lt "$agents" ]; then
  fail "--secure: '$secure_dir' has identities for fewer than $agents agents"
fi
mkdir -p "$run_dir" || fail "cannot create '$run_dir'"
run_dir="$(cd "$run_dir" && pwd)"
# Results of an earlier run in the same directory must not pass for this one's.
rm -rf "$run_dir/truth" "$run_dir"/report.md "$run_dir"/metrics.json "$run_dir"/summary.txt "$run_dir"/*.log
if [ -n "$secure_dir" ]; then secure_dir="$(cd "$secure_dir" && pwd)"; fi
config="$(cd "$(dirname "$config")" && pwd)/$(basename "$config")"

# Test subnet and names (DESIGN.md, "Local networking rule"). The subnet is
# only ever configured inside this run's namespaces, so concurrent runs do
# not collide even though they reuse it.
readonly subnet_prefix="10.231.0"
readonly subnet_bits=24
readonly dds_ifname="swarm0"   # the veth end each process sees (Cyclone pins to it)
readonly ns_prefix="netns-swarm-"
ns_base="${ns_prefix}${case_name}-$$"
ns_bridge="${ns_base}-br"
# Time for a clean exit after SIGTERM before SIGKILL (the launcher's value).
readonly shutdown_grace_s=10

# --- cleanup -----------------------------------------------------------------
pids=()
queue_pids=()
declare -A name_of=()
declare -A status_of=()
namespaces=()

stop_processes() {
  local pid alive=()
  for pid in "${pids[@]}"; do
    if kill -0 "$pid" 2> /dev/null; then kill -TERM "$pid" 2> /dev/null; alive+=("$pid"); fi
  done
  local waited=0
  while [ "${#alive[@]}" -gt 0 ] && [ "$waited" -lt "$shutdown_grace_s" ]; do
    sleep 1; waited=$((waited + 1))
    local still=()
    for pid in "${alive[@]}"; do kill -0 "$pid" 2> /dev/null && still+=("$pid"); done
    alive=("${still[@]}")
  done
  for pid in "${alive[@]}"; do
    echo "netns_swarm: ${name_of[$pid]} (pid $pid) ignored SIGTERM for ${shutdown_grace_s} s, killing it"
    kill -KILL "$pid" 2> /dev/null
  done
  for pid in "${pids[@]}"; do
    if [ -z "${status_of[$pid]:-}" ]; then wait "$pid" 2> /dev/null; status_of[$pid]=$?; fi
  done
}

delete_namespaces() {
  local ns
  for ns in "${namespaces[@]}"; do ip netns del "$ns" 2> /dev/null; done
  namespaces=()
}

cleaned=0
cleanup() {
  [ "$cleaned" -eq 1 ] && return
  cleaned=1
  stop_processes
  local pid
  for pid in "${queue_pids[@]}"; do kill -TERM "$pid" 2> /dev/null; done
  for pid in "${queue_pids[@]}"; do wait "$pid" 2> /dev/null; done
  delete_namespaces
}
trap cleanup EXIT
trap 'echo "netns_swarm: interrupted"; exit 130' INT TERM

# Namespaces of earlier runs whose script was SIGKILLed (pid gone).
remove_stale_namespaces() {
  local ns owner
  while read -r ns _; do
    [[ "$ns" == "$ns_prefix"* ]] || continue
    owner="$(echo "$ns" | sed -E 's/^netns-swarm-[a-z0-9]+-([0-9]+)-.*$/\1/')"
    [[ "$owner" =~ ^[0-9]+$ ]] || continue
    if ! kill -0 "$owner" 2> /dev/null; then
      echo "netns_swarm: removing stale namespace $ns (pid $owner is gone)"
      ip netns del "$ns" 2> /dev/null
    fi
  done < <(ip netns list)
}

# --- topology ----------------------------------------------------------------
add_namespace() {  # add_namespace NAME
  ip netns add "$1" || fail "ip netns add $1"
  namespaces+=("$1")
  ip -n "$1" link set lo up || fail "lo up in $1"
}

# attach_host ROLE HOST_OCTET PORT_NAME: a namespace for one process, its veth
# end named $dds_ifname, the other end a bridge port in the bridge namespace.
attach_host() {
  local ns="${ns_base}-$1" address="${subnet_prefix}.$2" port="$3"
  add_namespace "$ns"
  ip -n "$ns_bridge" link add "$port" type veth peer name "$dds_ifname" netns "$ns" || fail "veth for $ns"
  ip -n "$ns_bridge" link set "$port" master br0 up || fail "port $port up"
  ip -n "$ns" addr add "$address/$subnet_bits" dev "$dds_ifname" || fail "address in $ns"
  ip -n "$ns" link set "$dds_ifname" up || fail "link up in $ns"
  impair_inbound "$ns"
}

# Seconds to wait for a delay queue to bind before giving up.
readonly queue_ready_timeout_s=10
# impair_inbound NAMESPACE: loss and delay on the host's inbound UDP.
impair_inbound() {
  local ns="$1"
  [ "$loss_pct" -gt 0 ] || [ "$delay_ms" -gt 0 ] || return 0
  if [ "$loss_pct" -gt 0 ]; then
    ip netns exec "$ns" iptables -A INPUT -i "$dds_ifname" -p udp -m statistic --mode random \
      --probability "$(printf '0.%02d' "$loss_pct")" -j DROP || fail "iptables loss rule in $ns"
  fi
  if [ "$delay_ms" -gt 0 ]; then
    local ready="$run_dir/delay-queue-$ns.ready"
    rm -f "$ready"
    ip netns exec "$ns" python3 "$here/delay_queue.py" --queue 0 --delay-ms "$delay_ms" \
      --jitter-ms "$jitter_ms" --seed "$((seed + ${#queue_pids[@]}))" --max-runtime-s "$((timeout_s + 60))" \
      --ready-file "$ready" > "$run_dir/delay-queue-$ns.log" 2>&1 &
    queue_pids+=("$!")
    local waited=0
    while [ ! -f "$ready" ]; do
      [ "$waited" -lt $((queue_ready_timeout_s * 10)) ] ||
        fail "delay queue in $ns did not bind (log $run_dir/delay-queue-$ns.log)"
      sleep 0.1; waited=$((waited + 1))
    done
    # No --queue-bypass: if the delay queue dies, the link goes down and the
    # run fails visibly instead of silently running without delay.
    ip netns exec "$ns" iptables -A INPUT -i "$dds_ifname" -p udp -j NFQUEUE --queue-num 0 ||
      fail "iptables delay rule in $ns"
  fi
}

remove_stale_namespaces
add_namespace "$ns_bridge"
ip -n "$ns_bridge" link add br0 type bridge || fail "bridge"
# No IGMP querier on this bridge: with snooping on, forwarding of the SPDP
# multicast group would depend on report timing. Flood multicast instead.
ip -n "$ns_bridge" link set br0 type bridge mcast_snooping 0 || fail "bridge snooping off"
ip -n "$ns_bridge" link set br0 up || fail "bridge up"

attach_host sim 10 psim
attach_host gs 11 pgs
for id in $(seq 1 "$agents"); do attach_host "a$id" $((100 + id)) "pa$id"; done

# --- link check (no swarm) ---------------------------------------------------
if [ "$measure_links" -gt 0 ]; then
  readonly echo_port=7400  # any free UDP port: nothing else runs in these namespaces
  echo_s=$((measure_links / 100 + 20))
  ip netns exec "${ns_base}-gs" python3 "$here/udp_echo.py" server --port "$echo_port" --duration-s "$echo_s" &
  queue_pids+=("$!")
  sleep 0.5
  ip netns exec "${ns_base}-sim" python3 "$here/udp_echo.py" client --host "${subnet_prefix}.11" \
    --port "$echo_port" --count "$measure_links" --expect-loss-pct "$loss_pct" --expect-delay-ms "$delay_ms" \
    --expect-jitter-ms "$jitter_ms" || fail "the emulated links do not behave as configured ($impairment)"
  echo "netns_swarm: PASS (links: $impairment)"
  exit 0
fi

# --- DDS configuration -------------------------------------------------------
# The same file for every process: each namespace has its own $dds_ifname.
dds_config="$run_dir/cyclonedds-netns.xml"
sed -e "s|@INTERFACE@|$dds_ifname|g" "$here/cyclonedds-netns.xml.in" > "$dds_config" || fail "DDS configuration"

# --- processes ---------------------------------------------------------------
: > "$run_dir/pids"
start() {  # start NAME NAMESPACE_ROLE IDENTITY CMD...
  local name="$1" role="$2" identity="$3"; shift 3
  local uri="file://$dds_config"
  # With --secure the identity's <Security> section is appended.
  [ -n "$secure_dir" ] && uri+=",file://$secure_dir/config/$identity.xml"
  ip netns exec "${ns_base}-$role" env CYCLONEDDS_URI="$uri" "$@" > "$run_dir/$name.log" 2>&1 &
  local pid=$!
  pids+=("$pid")
  name_of[$pid]="$name"
  echo "$name $pid" >> "$run_dir/pids"
}

common=(--config "$config" --agents "$agents" --domain-id "$domain_id")
wall_start=$(date +%s)
start simworld sim simworld "$bin_dir/simworld" "${common[@]}" --mode "$mode" --truth-log "$run_dir/truth"
for id in $(seq 1 "$agents"); do
  start "agent-$id" "a$id" "agent$id" "$bin_dir/agent" --id "$id" --mode "$mode" "${common[@]}" \
    --reference-log "$run_dir/reference-$id.csv" --explored-map "$run_dir/explored-$id.bt"
done
gs_extra=()
# With sharing on, the ground station keeps the live explored map of the
# updates that crossed the lossy links (checked after the mission).
[ "$expect_map_share" -eq 1 ] && gs_extra=(--explored-map "$run_dir/explored-merged.bt")
start groundstation gs groundstation "$bin_dir/groundstation" "${common[@]}" --report "$run_dir/report.md" \
  "${gs_extra[@]}"
echo "netns_swarm: case $case_name: $agents agents in namespaces ${ns_base}-*, links: $impairment," \
  "mode $mode, security $([ -n "$secure_dir" ] && echo on || echo off); logs in $run_dir"

# Waits (bounded by the deadline) until the ground station and simworld have
# both exited: the mission has ended and the report is written.
deadline=$((wall_start + timeout_s))
gs_pid="${pids[-1]}"
sim_pid="${pids[0]}"
timed_out=0
while kill -0 "$gs_pid" 2> /dev/null || kill -0 "$sim_pid" 2> /dev/null; do
  if [ "$(date +%s)" -ge "$deadline" ]; then timed_out=1; break; fi
  sleep 1
done
wall_s=$(($(date +%s) - wall_start))
if [ "$timed_out" -eq 0 ]; then
  wait "$gs_pid"; status_of[$gs_pid]=$?
  wait "$sim_pid"; status_of[$sim_pid]=$?
fi
cleanup

[ "$timed_out" -eq 0 ] || fail "mission not over after $timeout_s s wall (logs in $run_dir)"
[ "${status_of[$sim_pid]}" -eq 0 ] || fail "simworld exited with ${status_of[$sim_pid]} (log $run_dir/simworld.log)"
[ "${status_of[$gs_pid]}" -eq 0 ] || fail "groundstation exited with ${status_of[$gs_pid]} (log $run_dir/groundstation.log)"
for pid in "${pids[@]}"; do
  [ "${status_of[$pid]}" -eq 0 ] || fail "${name_of[$pid]} exited with ${status_of[$pid]} (log $run_dir/${name_of[$pid]}.log)"
done
grep -q "outcome: completed" "$run_dir/report.md" 2> /dev/null || fail "report.md does not say 'outcome: completed'"
for id in $(seq 1 "$agents"); do
  grep -q -- "-> LANDED" "$run_dir/agent-$id.log" || fail "agent $id never reached LANDED"
done
if [ -n "$max_peer_waits" ]; then
  for id in $(seq 1 "$agents"); do
    waits="$(grep -c "peers' trajectories or map updates missing" "$run_dir/agent-$id.log")"
    [ "$waits" -le "$max_peer_waits" ] ||
      fail "agent $id planned $waits ticks without its peers' trajectories (at most $max_peer_waits allowed)"
  done
fi
if [ "$expect_map_share" -eq 1 ]; then
  sent_total=0
  # The agent's closing line (agent_node.cpp): "map sharing: S updates sent
  # (B stream bytes), F peers' updates fused (...), D dropped".
  for id in $(seq 1 "$agents"); do
    line="$(grep -o "map sharing: .*" "$run_dir/agent-$id.log" | tail -n 1)"
    [ -n "$line" ] || fail "agent $id logged no map sharing summary (is agent.map_share on in $config?)"
    echo "netns_swarm: agent $id $line"
    sent="$(sed -E 's/^map sharing: ([0-9]+) updates sent.*/\1/' <<< "$line")"
    fused="$(sed -E "s/.*, ([0-9]+) peers' updates fused.*/\1/" <<< "$line")"
    [[ "$sent" =~ ^[0-9]+$ && "$sent" -gt 0 ]] || fail "agent $id sent no map update ($line)"
    [[ "$fused" =~ ^[0-9]+$ && "$fused" -gt 0 ]] || fail "agent $id fused no peer's map update ($line)"
    sent_total=$((sent_total + sent))
  done
  # The ground station's closing line (live_map_node.cpp): "live map
  # summary: F updates fused (...)". Reliable delivery repairs most losses;
  # keep-last 4 may drop updates a slow reader had not taken yet, so the
  # check is that the map was written from at least half of what was sent.
  [ -s "$run_dir/explored-merged.bt" ] || fail "the ground station wrote no explored-merged.bt"
  line="$(grep -o "live map summary: .*" "$run_dir/groundstation.log" | tail -n 1)"
  [ -n "$line" ] || fail "the ground station logged no live map summary"
  echo "netns_swarm: groundstation $line"
  gs_fused="$(sed -E 's/^live map summary: ([0-9]+) updates fused.*/\1/' <<< "$line")"
  [[ "$gs_fused" =~ ^[0-9]+$ && $((2 * gs_fused)) -ge "$sent_total" ]] ||
    fail "the ground station fused $gs_fused of the $sent_total map updates sent ($line)"
fi
"$bin_dir/swarm-report" "$run_dir" --config "$config" --json > "$run_dir/metrics.json" ||
  fail "swarm-report failed on $run_dir"
python3 "$here/summarize_metrics.py" "$run_dir/metrics.json" --case "$case_name" --links "$impairment" \
  --wall-s "$wall_s" --out "$run_dir/summary.txt" || fail "metrics check failed (see above)"
echo "netns_swarm: PASS ($wall_s s wall)"
