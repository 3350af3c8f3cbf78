#!/usr/bin/env python3
"""swarm-monitor during a mission (the monitor's acceptance test): the launcher
flies the long-hover scenario with 5 agents; `swarm-monitor --once --json`
snapshots are checked against ground truth (ids, FSM states, the central's
role, positions against simworld's truth/states.csv at the odometry stamp,
formation deviation recomputed from the truth, DDS participants against the
launcher's pid file and this host's name); then a non-central agent is
SIGKILLed and a continuously running monitor must report it lost within a
bound while the four others stay live, and a fresh --once monitor must too.
Every wait is bounded; the test stops what it starts."""
import argparse
import bisect
import csv
import json
import math
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "integration"))
from swarm_testlib import REPO, env_with_local_dds, read_file, read_pids, stop_group, wait_for  # noqa: E402

AGENTS = 5
CENTRAL = 1
VICTIM = 3                     # a non-central agent
MISSION_ID = 7                 # tests/integration/data/long_hover.yaml
# long_hover.yaml with simworld declaring a silent agent failed before the
# survivors' input timeout (see the file).
SCENARIO = os.path.join(HERE, "data", "monitor_hover.yaml")
DESIRED_DISTANCE_M = 2.83      # DESIGN.md: 4 m square with a centre
HEARTBEAT_RATE_HZ = (2.0, 8.0)  # heartbeats every 0.2 s: 5 Hz, with room for the window's edges
POSITION_TOLERANCE_M = 0.15    # odometry carries the estimate; no noise in this scenario
DEVIATION_TOLERANCE_M = 0.15
HEARTBEAT_LOST_S = 1.0         # the monitor's default heartbeat_lost_s
REFRESH_S = 0.25               # period of the continuous monitor
# Bound on kill -> "uav_lost" line: the lost threshold, one heartbeat period
# (0.2 s) the victim may just have sent, one refresh, and slack for a loaded
# 2-core machine.
DETECTION_BOUND_S = HEARTBEAT_LOST_S + 0.2 + REFRESH_S + 1.5


def once(bin_dir, domain_id):
    out = subprocess.run([os.path.join(bin_dir, "swarm-monitor"), "--once", "--json", "--domain-id", str(domain_id)],
                         env=env_with_local_dds(), capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def by_id(snapshot):
    return {a["id"]: a for a in snapshot["agents"]}


class JsonLines:
    """Reads a continuously running monitor's stdout in a thread, stamping
    each line with the test's monotonic clock on arrival."""

    def __init__(self, proc):
        self.lines = []
        self.lock = threading.Lock()
        self.thread = threading.Thread(target=self._run, args=(proc,), daemon=True)
        self.thread.start()

    def _run(self, proc):
        for line in proc.stdout:
            with self.lock:
                self.lines.append((time.monotonic(), json.loads(line)))

    def since(self, t):
        with self.lock:
            return [(at, j) for at, j in self.lines if at >= t]


def read_truth(run_dir):
    """uav_id -> (sorted times, rows) from truth/states.csv."""
    truth = {}
    with open(os.path.join(run_dir, "truth", "states.csv")) as f:
        next(f)  # "# swarm-truthlog v1 states"
        for row in csv.DictReader(f):
            times, rows = truth.setdefault(int(row["uav_id"]), ([], []))
            times.append(float(row["time"]))
            rows.append((float(row["px"]), float(row["py"]), float(row["pz"])))
    return truth


def truth_at(truth, uav, t):
    """Truth position of `uav` at time t, linearly interpolated."""
    times, rows = truth[uav]
    i = bisect.bisect_left(times, t)
    assert 0 < i < len(times), f"t={t} outside the truth log of UAV {uav}"
    t0, t1 = times[i - 1], times[i]
    w = 0.0 if t1 == t0 else (t - t0) / (t1 - t0)
    return tuple(a + w * (b - a) for a, b in zip(rows[i - 1], rows[i]))


def logged_state(run_dir, uav):
    """The FSM state the agent's log says it entered last ("agent N: -> STATE (...")."""
    state = None
    for line in read_file(os.path.join(run_dir, f"agent-{uav}.log")).splitlines():
        mark = f"agent {uav}: -> "
        if mark in line:
            state = line.split(mark, 1)[1].split(" ", 1)[0]
    return state


def check_snapshot_basics(snap, pids, states):
    agents = by_id(snap)
    assert sorted(agents) == list(range(1, AGENTS + 1)), sorted(agents)
    for i, a in agents.items():
        assert a["status"] == "live", (i, a["status"], a["lost_reasons"])
        assert a["state"] in states, (i, a["state"])
        assert a["role"] == ("central" if i == CENTRAL else "member"), (i, a["role"])
        assert a["mission_id"] == MISSION_ID, a
        assert a["position"] is not None and a["odom_stamp"] is not None, a
        # Agents send heartbeats every 0.2 s (5 Hz).
        assert HEARTBEAT_RATE_HZ[0] <= a["heartbeat_rate_hz"] <= HEARTBEAT_RATE_HZ[1], \
            (i, a["heartbeat_rate_hz"])
        assert a["odom_rate_hz"] > 2.0, (i, a["odom_rate_hz"])
        assert a["heartbeat_age_s"] < HEARTBEAT_LOST_S, a
        assert a["flight_time_left_s"] is not None and a["flight_time_left_s"] > 0, a
        assert a["liveliness_alive"] is True, a
    sw = snap["swarm"]
    assert sw["mission_id"] == MISSION_ID and sw["central_id"] == CENTRAL and sw["mission_central_id"] == CENTRAL, sw
    assert sw["formation_shape"] == "polygon" and sw["pois_total"] == 1, sw
    assert not [a for a in snap["alerts"] if a["kind"] in ("uav_lost", "qos_mismatch", "qos_incompatible")], \
        snap["alerts"]
    assert snap["rejected_samples"] == 0
    # DDS participants: every process of the launcher, with its pid, on this host.
    seen = {p["pid"]: p for p in snap["dds"]["participants"]}
    for name, pid in pids.items():
        assert pid in seen, f"{name} (pid {pid}) not among the participants {sorted(seen)}"
        assert seen[pid]["process"] == name.split("-")[0], (name, seen[pid])
        assert seen[pid]["host"] == socket.gethostname(), seen[pid]
    agent_writes = seen[pids["agent-1"]]["writes"]
    for topic in ("swarm/heartbeat", "swarm/odometry", "swarm/trajectory"):
        assert topic in agent_writes, agent_writes
    own = [p for p in snap["dds"]["participants"] if p["self"]]
    assert len(own) == 1 and own[0]["writes"] == [], own  # a passive observer writes nothing


def check_against_truth(snap, truth):
    agents = by_id(snap)
    positions = {}
    for i, a in agents.items():
        p_truth = truth_at(truth, i, a["odom_stamp"])
        err = math.dist(a["position"], p_truth)
        assert err < POSITION_TOLERANCE_M, f"UAV {i} at t={a['odom_stamp']}: monitor {a['position']} truth {p_truth}"
        positions[i] = p_truth
    # The formation deviation the monitor reports, recomputed from the truth.
    # Positions of different UAVs have slightly different stamps; at hover
    # speeds that is far below the tolerance.
    for i, a in agents.items():
        if i == CENTRAL:
            continue
        expected = abs(math.dist(positions[i], positions[CENTRAL]) - DESIRED_DISTANCE_M)
        assert a["formation_deviation_m"] is not None, a
        assert abs(a["formation_deviation_m"] - expected) < DEVIATION_TOLERANCE_M + 0.01, (i, a, expected)
    return max(math.dist(agents[i]["position"], truth_at(truth, i, agents[i]["odom_stamp"])) for i in agents)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=170)
    args = ap.parse_args()
    run_dir = tempfile.mkdtemp(prefix="swarm-monitor-")
    launcher = subprocess.Popen(
        [os.path.join(REPO, "deploy", "launch_local.sh"), "--agents", str(AGENTS), "--run-dir", run_dir,
         "--config", SCENARIO, "--domain-id", str(args.domain_id), "--duration", "3000", "--build-dir", args.bin_dir],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    watcher = None
    snapshots = []
    try:
        watcher = subprocess.Popen(
            [os.path.join(args.bin_dir, "swarm-monitor"), "--json", "--domain-id", str(args.domain_id), "--period",
             str(REFRESH_S), "--duration", "600"],
            env=env_with_local_dds(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        lines = JsonLines(watcher)
        pids = read_pids(run_dir)

        # 1. An early snapshot (take-off or hover), then one in the hover.
        def all_live(states):
            def check():
                snap = once(args.bin_dir, args.domain_id)
                agents = by_id(snap)
                # Heartbeats are sent every 0.2 s of wall time from the agent's
                # loop; on a machine starved by other tests a one-shot window
                # can see fewer for a while, so a snapshot counts once the rate
                # is back (a rate that stays off still fails after the wait).
                ok = len(agents) == AGENTS and all(
                    a["status"] == "live" and a["state"] in states and
                    HEARTBEAT_RATE_HZ[0] <= a["heartbeat_rate_hz"] <= HEARTBEAT_RATE_HZ[1]
                    for a in agents.values())
                return snap if ok else None
            return check
        flying = ("TAKEOFF", "EXECUTING")
        snapshots.append(wait_for(all_live(flying), 120, what="5 live agents flying in swarm-monitor"))
        snapshots.append(wait_for(all_live(("EXECUTING",)), 120, what="5 agents EXECUTING in swarm-monitor"))
        for i in range(1, AGENTS + 1):
            assert logged_state(run_dir, i) == "EXECUTING", (i, logged_state(run_dir, i))
        pids = read_pids(run_dir)
        for snap in snapshots:
            check_snapshot_basics(snap, pids, flying)
        print("monitor sees:", {i: (a["state"], a["role"], round(a["odom_rate_hz"], 1), a["position"])
                                for i, a in by_id(snapshots[-1]).items()})

        # 2. SIGKILL a non-central agent: the running monitor reports it lost.
        os.kill(pids[f"agent-{VICTIM}"], signal.SIGKILL)
        killed_at = time.monotonic()

        def victim_lost():
            for at, j in lines.since(killed_at):
                if any(a["kind"] == "uav_lost" and a["uav_id"] == VICTIM for a in j["alerts"]):
                    return at, j
            return None
        detected_at, lost_line = wait_for(victim_lost, 30, period_s=0.05, what=f"uav_lost alert for UAV {VICTIM}")
        detection_s = detected_at - killed_at
        print(f"monitor reported UAV {VICTIM} lost {detection_s:.2f} s after SIGKILL: "
              f"{by_id(lost_line)[VICTIM]['lost_reasons']}")
        assert detection_s <= DETECTION_BOUND_S, f"detection took {detection_s:.2f} s > {DETECTION_BOUND_S} s"
        lost_agents = by_id(lost_line)
        assert lost_agents[VICTIM]["status"] == "lost"
        for i in range(1, AGENTS + 1):
            if i != VICTIM:
                assert lost_agents[i]["status"] == "live", (i, lost_agents[i])
        assert [a["uav_id"] for a in lost_line["alerts"] if a["kind"] == "uav_lost"] == [VICTIM], lost_line["alerts"]
        assert lost_line["swarm"]["central_id"] == CENTRAL and lost_line["swarm"]["lost"] == 1

        # simworld declares the agent failed after its lockstep answer timeout
        # (1.5 s): the monitor shows it too, and the survivors keep ticking.
        def sim_failed():
            for at, j in lines.since(killed_at):
                if "sim_failed" in by_id(j)[VICTIM]["lost_reasons"]:
                    return j
            return None
        failed_line = wait_for(sim_failed, 30, period_s=0.1, what="sim_failed for the victim")
        time.sleep(2.0)
        last = by_id(lines.since(killed_at)[-1][1])
        for i in range(1, AGENTS + 1):
            if i == VICTIM:
                continue
            assert last[i]["status"] == "live", (i, last[i])
            assert last[i]["last_tick"] > by_id(failed_line)[i]["last_tick"], (i, last[i]["last_tick"])

        # 3. A fresh --once monitor: the victim is lost (the mission lists it,
        # no heartbeat comes), the others live, UAV 1 still central, and each
        # survivor's state is the one its log says it is in (the survivors may
        # change state around a kill, so the log is read before and after).
        before = {i: logged_state(run_dir, i) for i in range(1, AGENTS + 1)}
        fresh = once(args.bin_dir, args.domain_id)
        after = {i: logged_state(run_dir, i) for i in range(1, AGENTS + 1)}
        agents = by_id(fresh)
        assert agents[VICTIM]["status"] == "lost", agents[VICTIM]
        assert [a["uav_id"] for a in fresh["alerts"] if a["kind"] == "uav_lost"] == [VICTIM], fresh["alerts"]
        for i in range(1, AGENTS + 1):
            if i != VICTIM:
                assert agents[i]["status"] == "live", agents[i]
                assert agents[i]["state"] in (before[i], after[i]), (i, agents[i]["state"], before[i], after[i])
                assert agents[i]["role"] == ("central" if i == CENTRAL else "member")
        print("after the kill:", {i: (a["status"], a["state"], a["role"]) for i, a in agents.items()})
        assert fresh["swarm"]["central_id"] == CENTRAL
        live_flying = [i for i, a in agents.items() if a["status"] == "live"]
        assert fresh["swarm"]["formation_members"] == len(live_flying) == AGENTS - 1, fresh["swarm"]
    finally:
        if watcher is not None:
            stop_group(watcher, signal.SIGINT, timeout_s=15)
        code = stop_group(launcher, signal.SIGINT, timeout_s=60)
        output = launcher.stdout.read()
        print(output[-1500:])
    assert code == 1, f"launcher should report the killed agent, exit code {code}"
    assert watcher.returncode == 0, watcher.stderr.read()

    # 4. Positions and formation deviations against the ground truth.
    truth = read_truth(run_dir)
    worst = max(check_against_truth(snap, truth) for snap in snapshots)
    print(f"largest position error against truth/states.csv: {worst:.4f} m")
    events = read_file(os.path.join(run_dir, "truth", "events.csv")).splitlines()[1:]
    failed = [int(r["uav_id"]) for r in csv.DictReader(events) if r["kind"] == "failed"]
    assert failed == [VICTIM], f"truth events: failed UAVs {failed}, expected [{VICTIM}]"
    print("PASS")


if __name__ == "__main__":
    main()
