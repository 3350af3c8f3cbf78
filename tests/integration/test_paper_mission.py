#!/usr/bin/env python3
"""The paper's scenario end to end (config/scenarios/paper.yaml): the ground
station plans the POI tour (PC-TSP-TW, CBC), 5 agents fly it in formation
through the 110-cylinder forest with local replanning, every UAV lands, and
the swarm's merged explored-area map (issue 5, "collective perception")
loads with OctoMap and is occupied at the cylinders the UAVs passed.
Prints the paper's tables for the run."""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import REPO, launch_mission, read_file

SCENARIO = os.path.join(REPO, "config", "scenarios", "paper.yaml")
WORLD = os.path.join(REPO, "config", "worlds", "paper_forest.yaml")
PASS_DISTANCE_M = 2.5   # a cylinder counts as passed when a UAV flew this close to its surface
MIN_OCCUPIED_FRACTION = 0.8
PROBES = 9  # query points per cylinder


def cylinders():
    out = []
    for m in re.finditer(r"\{x: ([-\d.e]+), y: ([-\d.e]+), radius: ([-\d.e]+)", read_file(WORLD)):
        out.append(tuple(float(v) for v in m.groups()))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=155)
    args = ap.parse_args()
    run_dir = tempfile.mkdtemp(prefix="swarm-paper-")
    out = launch_mission(args.bin_dir, SCENARIO, run_dir, args.domain_id, timeout_s=1200)
    print(out.stdout[-2000:])
    assert out.returncode == 0, f"launcher exit code {out.returncode}"
    report = read_file(os.path.join(run_dir, "report.md"))
    assert "outcome: completed" in report, report
    tables = subprocess.run([os.path.join(args.bin_dir, "swarm-report"), run_dir, "--config", SCENARIO],
                            capture_output=True, text=True, timeout=60, check=True).stdout
    print(tables)

    merged = os.path.join(run_dir, "merged.bt")
    bts = [os.path.join(run_dir, f"explored-{i}.bt") for i in range(1, 6)]
    subprocess.run([os.path.join(args.bin_dir, "groundstation"), "merge-maps", *bts, "-o", merged],
                   check=True, timeout=120)
    # Flown positions during the route (above 1.5 m, i.e. not take-off/landing).
    flown = []
    with open(os.path.join(run_dir, "truth", "states.csv")) as f:
        next(f)
        for i, row in enumerate(csv.DictReader(f)):
            if i % 20 == 0 and float(row["pz"]) > 1.5:
                flown.append((float(row["px"]), float(row["py"])))
    points = []
    for cx, cy, r in cylinders():
        best = min(flown, key=lambda p: math.hypot(p[0] - cx, p[1] - cy))
        d = math.hypot(best[0] - cx, best[1] - cy)
        if d - r > PASS_DISTANCE_M:
            continue
        # The trunk's cross-section at cruise altitude: its axis and 8 points
        # just inside its surface; it is mapped if a leaf (0.4 m) holding one
        # of them is occupied.
        points.append((cx, cy, 2.5))
        for k in range(PROBES - 1):
            a = 2 * math.pi * k / (PROBES - 1)
            points.append((cx + 0.85 * r * math.cos(a), cy + 0.85 * r * math.sin(a), 2.5))
    passed = len(points) // PROBES
    assert passed >= 20, f"only {passed} cylinders passed"
    flat = [f"{v:.3f}" for p in points for v in p]
    answers = subprocess.run([os.path.join(args.bin_dir, "groundstation"), "map-query", merged, "--points", *flat],
                             capture_output=True, text=True, timeout=120, check=True).stdout.split()
    assert len(answers) == len(points)
    occupied = sum(1 for k in range(passed) if "occupied" in answers[PROBES * k:PROBES * (k + 1)])
    print(f"merged map: {occupied} of {passed} passed cylinders occupied")
    assert occupied >= MIN_OCCUPIED_FRACTION * passed
    print("PASS")


if __name__ == "__main__":
    main()
