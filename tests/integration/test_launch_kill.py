#!/usr/bin/env python3
"""Acceptance test of the platform: the launcher starts simworld,
groundstation and 5 agents on loopback; swarm-monitor sees 5 live agents;
lockstep ticks advance; a SIGKILLed agent is declared failed by simworld while
the 4 others keep ticking; Ctrl-C shuts everything down cleanly."""
import argparse
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import (REPO, agents_by_id, monitor_snapshot, read_file, read_pids, stop_group,
                           wait_for)

AGENTS = 5
VICTIM = 3  # a non-central agent


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=150)
    args = ap.parse_args()
    run_dir = tempfile.mkdtemp(prefix="swarm-launch-kill-")
    # A long cap: the test itself stops the run once it has seen what it needs.
    launcher = subprocess.Popen(
        [os.path.join(REPO, "deploy", "launch_local.sh"), "--agents", str(AGENTS), "--run-dir", run_dir,
         "--config", os.path.join(REPO, "tests", "integration", "data", "long_hover.yaml"),
         "--domain-id", str(args.domain_id), "--duration", "3000", "--build-dir", args.bin_dir],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        # 1. Five live agents with heartbeats and odometry.
        def five_live():
            snap = agents_by_id(monitor_snapshot(args.bin_dir, args.domain_id))
            live = [a for a in snap.values()
                    if a["heartbeat_age_s"] is not None and a["heartbeat_age_s"] < 1.0 and a["odom_rate_hz"] > 0]
            return snap if len(live) == AGENTS else None
        first = wait_for(five_live, 60, what="5 live agents in swarm-monitor")
        for key in ("id", "state", "heartbeat_age_s", "odom_rate_hz"):
            assert all(key in a for a in first.values()), key
        print("monitor sees:", {i: (a["state"], round(a["odom_rate_hz"], 1)) for i, a in first.items()})

        # 2. Lockstep ticks advance for everybody.
        second = agents_by_id(monitor_snapshot(args.bin_dir, args.domain_id))
        for i in range(1, AGENTS + 1):
            assert second[i]["last_tick"] > first[i]["last_tick"], (i, first[i], second[i])

        # 3. SIGKILL one agent; simworld declares it failed.
        pids = read_pids(run_dir)
        os.kill(pids[f"agent-{VICTIM}"], signal.SIGKILL)
        killed_at = time.monotonic()
        wait_for(lambda: re.search(rf"agent {VICTIM} declared failed", read_file(os.path.join(run_dir, "simworld.log"))),
                 30, what=f"simworld declaring agent {VICTIM} failed")
        print(f"agent {VICTIM} declared failed {time.monotonic() - killed_at:.1f} s after SIGKILL")

        # 4. The other four keep ticking.
        before = agents_by_id(monitor_snapshot(args.bin_dir, args.domain_id))
        after = agents_by_id(monitor_snapshot(args.bin_dir, args.domain_id))
        for i in range(1, AGENTS + 1):
            if i == VICTIM:
                # A fresh monitor may not see the dead agent at all; if it
                # does (from a lingering sample), it must not be ticking.
                if i in after and i in before:
                    assert after[i]["last_tick"] == before[i]["last_tick"], after[i]
                continue
            assert after[i]["last_tick"] > before[i]["last_tick"], (i, before[i], after[i])
            assert after[i]["heartbeat_age_s"] < 2.0, after[i]
        print("survivors tick:", {i: after[i]["last_tick"] for i in after if i != VICTIM})
    finally:
        # 5. Ctrl-C: everybody stops cleanly.
        code = stop_group(launcher, signal.SIGINT, timeout_s=30)
        output = launcher.stdout.read()
        print(output)
    assert code == 1, f"launcher should report the killed agent, exit code {code}"
    for name in ["simworld", "groundstation"] + [f"agent-{i}" for i in range(1, AGENTS + 1) if i != VICTIM]:
        assert re.search(rf"{name} \(pid \d+\) exited with code 0", output), f"{name} did not exit cleanly"
    assert re.search(rf"agent-{VICTIM} \(pid \d+\) exited with code 137", output)
    assert "stopped by signal" in read_file(os.path.join(run_dir, "simworld.log"))
    print("PASS")


if __name__ == "__main__":
    main()
