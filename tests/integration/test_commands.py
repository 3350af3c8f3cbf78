#!/usr/bin/env python3
"""Commands from the command line are honoured (the mission state machine):
the swarm hovers on a long mission; `groundstation command return-home`
sends it home mid-mission; every agent goes RETURN_HOME -> LANDING -> LANDED,
the mission ends and every process exits 0."""
import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import REPO, agents_by_id, env_with_local_dds, monitor_snapshot, read_file, stop_group, wait_for

SCENARIO = os.path.join(REPO, "tests", "integration", "data", "long_hover.yaml")
MISSION_ID = 7  # long_hover.yaml


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=156)
    args = ap.parse_args()
    run_dir = tempfile.mkdtemp(prefix="swarm-commands-")
    launcher = subprocess.Popen(
        [os.path.join(REPO, "deploy", "launch_local.sh"), "--agents", "5", "--config", SCENARIO,
         "--run-dir", run_dir, "--domain-id", str(args.domain_id), "--build-dir", args.bin_dir],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        def executing():
            snap = agents_by_id(monitor_snapshot(args.bin_dir, args.domain_id))
            return len(snap) == 5 and all(a["state"] == "EXECUTING" for a in snap.values())
        wait_for(executing, 120, what="5 agents EXECUTING")
        sent = subprocess.run(
            [os.path.join(args.bin_dir, "groundstation"), "command", "return-home", "--mission-id",
             str(MISSION_ID), "--domain-id", str(args.domain_id)],
            env=env_with_local_dds(), capture_output=True, text=True, timeout=60)
        print(sent.stdout, sent.stderr)
        assert sent.returncode == 0
        code = launcher.wait(timeout=300)
    finally:
        if launcher.poll() is None:
            stop_group(launcher)
    out = launcher.stdout.read()
    print(out[-2000:])
    assert code == 0, f"launcher exit code {code}"
    assert "outcome: completed" in read_file(os.path.join(run_dir, "report.md"))
    for i in range(1, 6):
        log = read_file(os.path.join(run_dir, f"agent-{i}.log"))
        for state in ("-> RETURN_HOME (RETURN_HOME command", "-> LANDING", "-> LANDED"):
            assert state in log, f"agent {i}: no '{state}'"
    print("PASS")


if __name__ == "__main__":
    main()
