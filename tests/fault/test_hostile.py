#!/usr/bin/env python3
"""Hostile participant: the swarm flies tests/fault/data/fault_short.yaml
while swarm-hostile (hostile_participant.cpp) joins the domain once the
route has begun and publishes malformed, spoofed, foreign and replayed
samples on every topic, with a bounded heartbeat and command storm.

Asserts: the mission completes, every agent lands, every process exits 0,
zero collisions (simworld's events) and nobody is declared failed or lost;
no agent plans the hostile's second mission or logs a command it ignored;
each process that reads a topic the hostile wrote rejected samples on it
(at most as many as were sent: keep-last readers may see fewer), logged
each (topic, kind) of rejection once and the counts once at exit; no log
grows beyond LOG_LINES_MAX. The figures are printed as one JSON line
(HOSTILE_RESULT ...)."""
import argparse
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "integration"))
from swarm_testlib import REPO, read_file, start_launcher, stop_group, wait_for  # noqa: E402

SCENARIO = os.path.join(REPO, "tests", "fault", "data", "fault_short.yaml")
AGENTS = 5
MISSION_ID = 9           # fault_short.yaml mission.mission_id
RUN_TIMEOUT_S = 200      # s wall for the whole mission
# The hostile: 2 s of listening (samples to replay), then 120 rounds every
# 50 ms (20 heartbeats and 20 commands each): 6 s of attack at the least,
# longer when the machine is loaded; bounded at 40 s.
HOSTILE_ARGS = ["--rounds", "120", "--period-s", "0.05", "--heartbeat-storm", "20",
                "--command-storm", "20", "--listen-s", "2", "--max-duration-s", "40"]
# Lines of one process's log: an agent logs ~60-90 lines on this mission
# without the hostile; once per kind is a few dozen more. A flood (a line
# per sample) would be thousands.
LOG_LINES_MAX = 400
# The topics each process reads (DESIGN.md); the hostile writes on all.
READS = {
    "agent": ["swarm/heartbeat", "swarm/trajectory", "gs/mission", "gs/command", "sim/clock",
              "sim/events", "sim/state", "sim/depth"],
    "simworld": ["swarm/heartbeat", "sim/actuators"],
    "groundstation": ["swarm/heartbeat", "swarm/odometry", "sim/clock", "sim/events", "gs/command"],
}
REJECT_LINE = re.compile(r"rejected sample on (\S+): (.*) \(the first of its kind")
SUMMARY_LINE = re.compile(r"rejected samples on (\S+), (.*): (\d+)$")


def parse_args():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--hostile", required=True, help="the swarm-hostile executable")
    ap.add_argument("--domain-id", type=int, required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--keep", action="store_true", help="keep the run directory")
    args = ap.parse_args()
    assert 190 <= args.domain_id <= 199, "tests/fault owns DDS domains 190-199"
    return args


def kind(reason):
    """validate.hpp's reject_kind: the reason before the first ' ('."""
    i = reason.find(" (")
    return reason if i < 0 else reason[:i]


def check_rejects(name, role, log, sent):
    """The process logged each kind once and its summary; it rejected
    samples on every topic it reads. Returns {topic: count}."""
    lines = log.splitlines()
    firsts = [REJECT_LINE.search(l) for l in lines]
    firsts = [(m.group(1), kind(m.group(2))) for m in firsts if m]
    assert len(firsts) == len(set(firsts)), f"{name} logged a kind twice: {firsts}"
    assert re.search(r"rejected samples: \d+ in total", log), f"{name} logged no reject summary"
    counts = {}
    kinds = set()
    for l in lines:
        m = SUMMARY_LINE.search(l)
        if m:
            counts[m.group(1)] = counts.get(m.group(1), 0) + int(m.group(3))
            kinds.add((m.group(1), m.group(2)))
    assert set(firsts) == kinds, f"{name}: kinds logged {sorted(set(firsts))} vs counted {sorted(kinds)}"
    for topic in READS[role]:
        assert counts.get(topic, 0) > 0, f"{name} rejected nothing on {topic}: {counts}"
        # Rejected are the malformed and spoofed samples (an agent also
        # rejects spline errors of what passed, none here) and, for the
        # foreign mission's commands, nothing: the agent drops those itself.
        bad = sent.get((topic, "malformed"), 0) + sent.get((topic, "spoofed"), 0)
        assert counts[topic] <= bad, f"{name} counted {counts[topic]} rejects on {topic}, {bad} sent"
    assert len(lines) <= LOG_LINES_MAX, f"{name} logged {len(lines)} lines (a flood?)"
    return counts, len(lines)


def main():
    args = parse_args()
    run_dir = tempfile.mkdtemp(prefix="swarm-fault-hostile-")
    started = time.monotonic()
    launcher = start_launcher(args.bin_dir, SCENARIO, run_dir, args.domain_id, AGENTS)
    hostile = None
    output = ""
    try:
        wait_for(lambda: "-> EXECUTING" in read_file(os.path.join(run_dir, "agent-1.log")), 90,
                 what="EXECUTING")
        with open(os.path.join(run_dir, "hostile.log"), "w") as log:
            hostile = subprocess.Popen(
                [args.hostile, "--domain-id", str(args.domain_id), "--agents", str(AGENTS),
                 "--mission-id", str(MISSION_ID), "--seed", str(args.seed), *HOSTILE_ARGS],
                stdout=log, stderr=subprocess.STDOUT)
        launcher.wait(timeout=max(10.0, RUN_TIMEOUT_S - (time.monotonic() - started)))
        hostile.wait(timeout=60)
    finally:
        if launcher.poll() is None:
            stop_group(launcher, signal.SIGTERM, timeout_s=30)
        if hostile and hostile.poll() is None:
            hostile.kill()
            hostile.wait()
        output = launcher.stdout.read()
    wall_s = time.monotonic() - started
    print(output[-2500:])
    hostile_log = read_file(os.path.join(run_dir, "hostile.log"))
    print(hostile_log)
    assert hostile.returncode == 0, f"swarm-hostile exited {hostile.returncode}"
    sent = {}
    for m in re.finditer(r"hostile sent topic=(\S+) category=(\S+) samples=(\d+)", hostile_log):
        sent[(m.group(1), m.group(2))] = int(m.group(3))
    heard = re.search(r"hostile heard trajectories=(\d+) clocks=(\d+) commands=(\d+)", hostile_log)
    assert heard and all(int(n) > 0 for n in heard.groups()), f"nothing to replay: {hostile_log[:300]}"
    rounds = int(re.search(r"hostile done rounds=(\d+)", hostile_log).group(1))

    # 1. The mission completed; every process exited 0; nobody was lost.
    report = read_file(os.path.join(run_dir, "report.md"))
    assert "outcome: completed" in report, report
    for name in ["simworld", "groundstation"] + [f"agent-{i}" for i in range(1, AGENTS + 1)]:
        assert re.search(rf"{name} \(pid \d+\) exited with code 0", output), f"{name} did not exit 0"
    sim_log = read_file(os.path.join(run_dir, "simworld.log"))
    assert "declared failed" not in sim_log, "simworld declared an agent failed"
    agent_logs = {i: read_file(os.path.join(run_dir, f"agent-{i}.log")) for i in range(1, AGENTS + 1)}
    for i, log in agent_logs.items():
        assert "-> LANDED" in log, f"agent {i} did not land"
        assert "-> FAILSAFE" not in log and "-> ABORTED" not in log, f"agent {i} left the mission"
        assert not re.search(r"peer \d+ lost", log), f"agent {i} lost a peer"
        # The second mission is never planned; no foreign or replayed command
        # reaches the state machine.
        assert not re.search(r"planning mission 10\d\d", log), f"agent {i} planned the hostile's mission"
        assert "ignored in state" not in log, f"agent {i} let a hostile command through to its state machine"
        dropped = re.search(r"(\d+) commands dropped", log)
        assert dropped and int(dropped.group(1)) > 0, f"agent {i} dropped no foreign command"
    metrics = json.loads(subprocess.run(
        [os.path.join(args.bin_dir, "swarm-report"), run_dir, "--config", SCENARIO, "--json"],
        capture_output=True, text=True, timeout=60, check=True).stdout)
    assert metrics["collisions"] == 0, metrics

    # 2. Rejects: counted, each kind logged once, no flood.
    rejects = {}
    lines = {}
    for i, log in agent_logs.items():
        rejects[f"agent-{i}"], lines[f"agent-{i}"] = check_rejects(f"agent {i}", "agent", log, sent)
    rejects["simworld"], lines["simworld"] = check_rejects("simworld", "simworld", sim_log, sent)
    gs_log = read_file(os.path.join(run_dir, "groundstation.log"))
    rejects["groundstation"], lines["groundstation"] = check_rejects("groundstation", "groundstation",
                                                                     gs_log, sent)
    result = {"seed": args.seed, "rounds": rounds, "completed": True, "collisions": 0,
              "wall_s": round(wall_s, 1), "sent": {f"{t} {c}": n for (t, c), n in sorted(sent.items())},
              "rejected": rejects, "log_lines": lines,
              "commands_dropped": {i: int(re.search(r"(\d+) commands dropped", l).group(1))
                                   for i, l in agent_logs.items()}}
    print("HOSTILE_RESULT " + json.dumps(result))
    if not args.keep:
        subprocess.run(["rm", "-rf", run_dir], check=False)
    else:
        print("run directory:", run_dir)
    print("PASS")


if __name__ == "__main__":
    main()
