#!/usr/bin/env python3
"""Secure mission: `deploy/launch_local.sh --secure` flies the
default mission with DDS Security (authentication, access control,
encryption), while two rogues publish well-formed ABORT commands and
missions for the real mission id (1) the whole time: one without
credentials, one with agent1's credentials (agents may not write gs/*).
Passes when the mission completes (an accepted ABORT would end it as
aborted), every process exits 0, there are no collisions, and the agents
never logged an ABORT."""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LOCAL_DDS = os.path.join(REPO, "deploy", "cyclonedds", "local.xml")
SCENARIO = os.path.join(REPO, "config", "scenarios", "default.yaml")
MISSION_ID = 1  # the scenario's mission.mission_id: what a rogue would target
ROGUE_START_S = 2.0
# The rogues publish through mission preparation, EXECUTE and take-off
# (the secure mission takes about 45 s wall here), then report.
ROGUE_PUBLISH_S = 30.0
MISSION_TIMEOUT_S = 600  # s wall; about 40 s unloaded, 221 s seen under heavy load


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--probe", required=True)
    ap.add_argument("--run-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=184)
    args = ap.parse_args()
    shutil.rmtree(args.run_dir, ignore_errors=True)
    os.makedirs(args.run_dir)
    sec = os.path.join(args.run_dir, "security")
    # Made here so that the rogue can hold agent1's identity; the launcher
    # finds them in SWARM_SECURITY_DIR and reuses them.
    subprocess.run([os.path.join(REPO, "deploy", "security", "make_security.sh"), "--agents", "5", "--out", sec],
                   check=True, timeout=60)
    env = dict(os.environ, SWARM_SECURITY_DIR=sec)
    launcher = subprocess.Popen(
        [os.path.join(REPO, "deploy", "launch_local.sh"), "--secure", "--agents", "5", "--config", SCENARIO,
         "--run-dir", args.run_dir, "--domain-id", str(args.domain_id), "--build-dir", args.bin_dir],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)

    time.sleep(ROGUE_START_S)  # the nodes are up; the mission is being prepared
    rogues = []
    for name, identity in (("rogue-plain", None), ("rogue-agent1", "agent1")):
        uri = "file://" + LOCAL_DDS
        if identity:
            uri += ",file://" + os.path.join(sec, "config", identity + ".xml")
        log = open(os.path.join(args.run_dir, name + ".log"), "w")
        rogues.append((name, subprocess.Popen(
            [args.probe, "--domain-id", str(args.domain_id), "--duration-s", str(ROGUE_PUBLISH_S), "publish",
             "--mission-id", str(MISSION_ID)], env=dict(os.environ, CYCLONEDDS_URI=uri), stdout=log,
            stderr=subprocess.STDOUT)))
    try:
        out, _ = launcher.communicate(timeout=MISSION_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        launcher.terminate()
        out, _ = launcher.communicate(timeout=30)
        raise AssertionError(f"secure mission not over in {MISSION_TIMEOUT_S} s:\n{out[-3000:]}")
    finally:
        for _, p in rogues:
            try:
                p.wait(timeout=ROGUE_PUBLISH_S + 30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
    print(out[-2000:])
    status = {}
    for name, p in rogues:
        text = open(os.path.join(args.run_dir, name + ".log")).read()
        print(name + ": " + text.strip()[-400:])
        assert p.returncode == 0, f"{name} failed to run (rc {p.returncode})"
        status[name] = text
    # The unauthenticated rogue wrote but never matched a secure reader; the
    # agent-credentialed rogue was refused its writers by access control.
    assert "matched_readers_max=0" in status["rogue-plain"], status["rogue-plain"]
    assert "mission_writer=refused" in status["rogue-agent1"], status["rogue-agent1"]
    assert "command_writer=refused" in status["rogue-agent1"], status["rogue-agent1"]
    assert launcher.returncode == 0, f"launcher exit code {launcher.returncode}"
    assert "DDS Security" in out, "the launcher did not run with --secure"
    report = open(os.path.join(args.run_dir, "report.md")).read()
    assert "outcome: completed" in report, report[:2000]
    for i in range(1, 6):
        log = open(os.path.join(args.run_dir, f"agent-{i}.log")).read()
        assert "ABORT" not in log, f"agent {i} saw an ABORT"
        assert "-> LANDED" in log, f"agent {i} did not land"
    metrics = json.loads(subprocess.run(
        [os.path.join(args.bin_dir, "swarm-report"), args.run_dir, "--config", SCENARIO, "--json"],
        capture_output=True, text=True, timeout=60, check=True).stdout)
    assert metrics["collisions"] == 0, metrics["collisions"]
    print("PASS")


if __name__ == "__main__":
    sys.exit(main())
