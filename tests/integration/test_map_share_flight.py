#!/usr/bin/env python3
"""Collective perception in flight: three UAVs line abreast fly 8 m east and
back (tests/integration/data/map_share_flight.yaml). When the route starts
a trunk stands 2.5 m ahead and 1.5 m north of home, in view of the central
UAV A (1) and of UAV 2 but not of UAV B (3), 3 m south of home; B's camera
sees it only on the way back, when the turned formation has put B on the
north side. With agent.map_share on, B's local map holds the trunk from its
peers' updates before B's own camera observes it, and the mission flies
without a collision. Which of A and UAV 2 maps the trunk first depends on
when their depth frames fall, so the peer that must precede B is the
earlier of the two.

What is asserted comes from the agents' map logs (map-first-<id>.csv: the
first simulated time each voxel turned occupied, by a peer's update and by
the own camera) and, independently, from simworld's ground truth: at the
time B's map first held the trunk, the trunk lay outside B's camera frustum."""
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

SCENARIO = os.path.join(REPO, "tests", "integration", "data", "map_share_flight.yaml")
# The trunk of map_share_world.yaml and the cameras of simworld's defaults.
TRUNK_X, TRUNK_Y, TRUNK_R = 2.5, 1.5, 0.25
HALF_HFOV_RAD = math.pi / 4.0
UAV_B = 3
PEERS_OF_B = (1, 2)
# A voxel (0.1 m) of the trunk: its centre within half a diagonal of the
# surface; above 0.5 m so that ground voxels, if a window ever reached that
# low, are not counted.
VOXEL_MARGIN_M = 0.09
MIN_Z_M = 0.5
# B must know the trunk from A at least this long before its own camera.
MIN_LEAD_S = 0.5


def trunk_first_times(path):
    """(first peer time, first own time) over the trunk's voxels; None if never."""
    peer, own, voxels = [], [], 0
    with open(path) as f:
        for row in csv.DictReader(f):
            x, y, z = float(row["x"]), float(row["y"]), float(row["z"])
            if z < MIN_Z_M or math.hypot(x - TRUNK_X, y - TRUNK_Y) > TRUNK_R + VOXEL_MARGIN_M:
                continue
            voxels += 1
            if row["first_peer_s"]:
                peer.append(float(row["first_peer_s"]))
            if row["first_own_s"]:
                own.append(float(row["first_own_s"]))
    return (min(peer) if peer else None, min(own) if own else None, voxels)


def truth_pose_at(run_dir, uav, t):
    """Position and yaw of `uav` at the last truth record at or before t."""
    best = None
    with open(os.path.join(run_dir, "truth", "states.csv")) as f:
        next(f)  # format line
        for row in csv.DictReader(f):
            if int(row["uav_id"]) != uav:
                continue
            if float(row["time"]) > t + 1e-9:
                break
            best = row
    assert best is not None, f"no truth record of UAV {uav} before {t} s"
    qw, qx, qy, qz = (float(best[k]) for k in ("qw", "qx", "qy", "qz"))
    yaw = math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
    return float(best["px"]), float(best["py"]), yaw


def trunk_bearing_rad(x, y, yaw):
    """Smallest angle between the camera axis (yaw) and a ray to the trunk's
    surface, in the horizontal plane."""
    dx, dy = TRUNK_X - x, TRUNK_Y - y
    dist = math.hypot(dx, dy)
    centre = math.atan2(dy, dx) - yaw
    centre = math.atan2(math.sin(centre), math.cos(centre))
    half_width = math.asin(min(1.0, TRUNK_R / dist))
    return max(0.0, abs(centre) - half_width)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=159)
    ap.add_argument("--run-dir", help="keep the run here (default: a new temporary folder)")
    args = ap.parse_args()
    run_dir = args.run_dir or tempfile.mkdtemp(prefix="swarm-mapshare-")
    out = launch_mission(args.bin_dir, SCENARIO, run_dir, args.domain_id, agents=3, timeout_s=300)
    print(out.stdout[-3000:])
    assert out.returncode == 0, f"launcher exit code {out.returncode}"
    report = read_file(os.path.join(run_dir, "report.md"))
    assert "outcome: completed" in report, report
    metrics = json.loads(subprocess.run(
        [os.path.join(args.bin_dir, "swarm-report"), run_dir, "--config", SCENARIO, "--json"],
        capture_output=True, text=True, timeout=60, check=True).stdout)
    assert metrics["collisions"] == 0, metrics

    peers_own = []
    for uav in PEERS_OF_B:
        peer, own, voxels = trunk_first_times(os.path.join(run_dir, f"map-first-{uav}.csv"))
        print(f"UAV {uav}: trunk voxels {voxels}, first own {own} s, first from a peer {peer} s")
        if own is not None:
            peers_own.append(own)
    b_peer, b_own, b_voxels = trunk_first_times(os.path.join(run_dir, f"map-first-{UAV_B}.csv"))
    print(f"UAV {UAV_B}: trunk voxels {b_voxels}, first from a peer {b_peer} s, first own {b_own} s")
    assert peers_own, f"no camera of UAVs {PEERS_OF_B} mapped the trunk"
    assert b_peer is not None, "B's map never held the trunk from a peer's update"
    assert b_own is not None, "B's camera never mapped the trunk (the scenario no longer flies past it)"
    # B cannot hold from a peer what no peer had observed yet.
    assert min(peers_own) < b_peer, (peers_own, b_peer)
    assert b_peer + MIN_LEAD_S <= b_own, f"B knew the trunk at {b_peer} s, saw it at {b_own} s"
    # Independently of the agents' logs: when B's map first held the trunk,
    # simworld had B's camera pointing more than half its field of view
    # away from every point of the trunk's surface.
    bx, by, byaw = truth_pose_at(run_dir, UAV_B, b_peer)
    bearing = trunk_bearing_rad(bx, by, byaw)
    print(f"UAV {UAV_B} at {b_peer} s: ({bx:.2f}, {by:.2f}), yaw {math.degrees(byaw):.1f} deg, "
          f"trunk {math.degrees(bearing):.1f} deg off the camera axis")
    assert bearing > HALF_HFOV_RAD, f"the trunk was within B's field of view ({math.degrees(bearing):.1f} deg)"
    # The agent's own summary agrees: it fused A's updates.
    assert "peers' updates fused" in read_file(os.path.join(run_dir, f"agent-{UAV_B}.log"))
    print("PASS")


if __name__ == "__main__":
    main()
