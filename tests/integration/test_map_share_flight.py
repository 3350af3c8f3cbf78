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
time B's map first held the trunk, the trunk lay outside B's camera frustum.

The ground station keeps the live explored map of the same updates: it
writes explored-merged.bt on SIGUSR1 (sent once in flight) and at the end,
and that map is compared leaf by leaf (groundstation map-diff, 0.4 m leaves)
with the post-run merge of the agents' explored-<id>.bt (merge-maps). The
two come from different pipelines of the same depth frames: the updates
carry the local map's class changes (0.1 m voxels, 5 m range, a 10 x 10 x 4
m window around the UAV, occlusion padding behind surfaces), the explored
maps OctoMap ray casting (every 4th pixel, 5 Hz, 8 m). So what is compared:
- above the ground's leaf layer (leaf centres above 0.4 m; the ground at
  z = 0 lies in leaves that the window, 0.5-4.5 m high at the 2.5 m cruise,
  sees only in part), no leaf the live map knows (from received updates) is
  free where the post-run merge is occupied: every obstacle leaf of the
  agents' maps that the updates covered is an obstacle of the live map;
- every occupied leaf of the live map, ground included, is occupied in the
  post-run merge or next to (within one leaf of) an occupied leaf of it: a
  live leaf is occupied when any of its 64 voxels is, so a surface that
  touches a leaf by a few centimetres, or the padding behind it, makes a
  neighbour of the explored map's leaf occupied.
Leaves only the explored maps hold (the ground below the window, beyond 5
m, above 4.5 m, and anything whose update was not received) are counted,
not compared."""
import argparse
import csv
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import REPO, read_file, read_pids, start_launcher, stop_group, wait_for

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
# Leaf size of the explored maps (config/perception/explored_map.yaml); the
# world's ground (z = 0) lies in the leaf layers up to this height.
LEAF_M = 0.4
GROUND_LAYER_TOP_M = LEAF_M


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
    os.makedirs(run_dir, exist_ok=True)
    proc = start_launcher(args.bin_dir, SCENARIO, run_dir, args.domain_id, agents=3)
    try:
        gs_log = os.path.join(run_dir, "groundstation.log")
        # In flight, once the route's first POI is reached (the trunk is
        # mapped by then): the live map on request.
        wait_for(lambda: re.search(r"POI 1 .*reached", read_file(gs_log)), 180, what="POI 1 reached")
        os.kill(read_pids(run_dir)["groundstation"], signal.SIGUSR1)
        wait_for(lambda: "(on request)" in read_file(gs_log), 60, what="the live map written on SIGUSR1")
        assert os.path.getsize(os.path.join(run_dir, "explored-merged.bt")) > 0
        stdout, _ = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            stop_group(proc, signal.SIGTERM)
    print(stdout[-3000:])
    assert proc.returncode == 0, f"launcher exit code {proc.returncode}"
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
    check_live_map(args.bin_dir, run_dir)
    print("PASS")


def map_diff(bin_dir, a, b, *extra):
    out = subprocess.run([os.path.join(bin_dir, "groundstation"), "map-diff", a, b, "--near", "1", *extra],
                         capture_output=True, text=True, timeout=120, check=True)
    return json.loads(out.stdout)


def check_live_map(bin_dir, run_dir):
    """The ground station's explored-merged.bt against the post-run merge of
    the agents' explored-<id>.bt (see the module comment)."""
    gs_log = read_file(os.path.join(run_dir, "groundstation.log"))
    summary = re.search(r"live map summary: (\d+) updates fused .*?, (\d+) rejected", gs_log)
    assert summary, "no live map summary in groundstation.log"
    fused, rejected = int(summary.group(1)), int(summary.group(2))
    sent = sum(int(re.search(r"map sharing: (\d+) updates sent", read_file(
        os.path.join(run_dir, f"agent-{uav}.log"))).group(1)) for uav in (1, 2, 3))
    print(f"ground station: {fused} updates fused of {sent} sent, {rejected} refused")
    assert 0 < fused <= sent and rejected == 0, (fused, sent, rejected)
    in_flight = re.search(r"\(on request\): (\d+) updates fused \((\d+) voxels", gs_log)
    print(f"written on SIGUSR1 in flight: {in_flight.group(1)} updates, {in_flight.group(2)} voxels")
    assert 0 < int(in_flight.group(1)) < fused and int(in_flight.group(2)) > 0, in_flight.group(0)
    live = os.path.join(run_dir, "explored-merged.bt")
    post = os.path.join(run_dir, "post-run-merged.bt")
    subprocess.run([os.path.join(bin_dir, "groundstation"), "merge-maps",
                    *[os.path.join(run_dir, f"explored-{uav}.bt") for uav in (1, 2, 3)], "-o", post],
                   capture_output=True, text=True, timeout=120, check=True)
    above = map_diff(bin_dir, live, post, "--min-z", str(GROUND_LAYER_TOP_M))
    whole = map_diff(bin_dir, live, post)
    print(f"live map vs post-run merge above {GROUND_LAYER_TOP_M} m: {json.dumps(above)}")
    print(f"live map vs post-run merge, whole map: {json.dumps(whole)}")
    known_both = whole["occupied_both"] + whole["free_both"] + whole["occupied_a_free_b"] + whole["free_a_occupied_b"]
    print(f"leaves known to both: {known_both}, same class: "
          f"{(whole['occupied_both'] + whole['free_both']) / known_both:.3f}")
    assert above["occupied_both"] > 0, "no obstacle leaf in both maps (the trunk)"
    assert above["free_a_occupied_b"] == 0, \
        f"{above['free_a_occupied_b']} obstacle leaves of the agents' maps are free in the live map"
    assert whole["occupied_a_near_b"] == whole["occupied_a"], \
        f"{whole['occupied_a'] - whole['occupied_a_near_b']} occupied leaves of the live map " \
        "have no occupied leaf of the post-run merge within one leaf"


if __name__ == "__main__":
    main()
