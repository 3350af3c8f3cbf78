#!/usr/bin/env python3
"""Issue 4 acceptance: 5 UAVs in a 4 m square + centre fly a 6-waypoint
mission in an empty world at 2 m/s, closed loop through simworld in lockstep.
Every UAV's mean deviation from its global reference and its formation
deviation (DESIGN.md) stay <= 0.10 m, all land at home, every process exits 0."""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import REPO, launch_mission, read_file

SCENARIO = os.path.join(REPO, "tests", "integration", "data", "six_waypoints.yaml")
LIMIT_M = 0.10
# Landing spots: the formation's slots around home (radius 2.83 m) + margin.
HOME_RADIUS_M = 2.83 + 0.5


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=153)
    args = ap.parse_args()
    run_dir = tempfile.mkdtemp(prefix="swarm-formation-")
    out = launch_mission(args.bin_dir, SCENARIO, run_dir, args.domain_id, timeout_s=600)
    print(out.stdout[-3000:])
    assert out.returncode == 0, f"launcher exit code {out.returncode}"
    report = read_file(os.path.join(run_dir, "report.md"))
    assert "outcome: completed" in report, report
    # The ground station followed the route: every waypoint reached in order.
    assert "POIs visited in their window: 6 of 6" in report, report
    for i in range(1, 6):
        assert "-> LANDED" in read_file(os.path.join(run_dir, f"agent-{i}.log")), f"agent {i} did not land"

    metrics = json.loads(subprocess.run(
        [os.path.join(args.bin_dir, "swarm-report"), run_dir, "--config", SCENARIO, "--json"],
        capture_output=True, text=True, timeout=60, check=True).stdout)
    print(json.dumps(metrics, indent=1))
    assert metrics["collisions"] == 0
    assert metrics["route_end_s"] - metrics["route_start_s"] > 30.0, "route suspiciously short"
    for u in metrics["uavs"]:
        assert u["route_samples"] > 1000, u
        assert u["traj_dev_mean_m"] <= LIMIT_M, u
        assert u["formation_dev_mean_m"] <= LIMIT_M, u
        # Each sample's time-matched global reference is a vertex of the
        # initial path, so the cross-track distance never exceeds the strict
        # deviation; the executed plan is tracked within the same limit.
        assert u["cross_track_mean_m"] <= u["traj_dev_mean_m"] + 1e-9, u
        assert u["cross_track_max_m"] <= u["traj_dev_max_m"] + 1e-9, u
        assert u["plan_dev_mean_m"] <= LIMIT_M, u
        if not u["central"]:
            assert abs(u["desired_distance_m"] - 2.83) < 0.01, u

    # Where each UAV ended: on the ground near home (home is the origin).
    last = {}
    with open(os.path.join(run_dir, "truth", "states.csv")) as f:
        next(f)  # format line
        for row in csv.DictReader(f):
            last[row["uav_id"]] = row
    assert len(last) == 5
    for uav, row in last.items():
        x, y = float(row["px"]), float(row["py"])
        assert row["landed"] == "1", row
        assert math.hypot(x, y) <= HOME_RADIUS_M, (uav, x, y)
    print("PASS")


if __name__ == "__main__":
    main()
