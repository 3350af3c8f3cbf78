#!/usr/bin/env python3
"""Floor of Table II for one swarm-eval run: the trajectory deviation no
planner can go below in that forest.

At every logged time the global reference point p_g(t) of each UAV is
compared with every trunk (world.yaml cylinders): a UAV whose centre must
stay `margin` from the trunk's surface is at least
max(0, radius + margin - |p_g(t) - c|) from p_g(t). The mean and the max of
that over the route are pointwise floors of the strict Eq. 8 mean and max
(they ignore the smoothness a swerve needs, so real plans lie above them).
With margin = the planner's collision clearance tau the floor is what the
soft cost asks for; with margin = the check distance (0.4 m) it is what
safety needs.

  python3 groundstation/eval/tools/deviation_floor.py RUN_DIR --margin 0.4 0.6 1.0

RUN_DIR is a swarm-eval run directory (run-000/ of an evaluation): it holds
world.yaml and reference-<id>.csv.
"""
import argparse
import csv
import glob
import math
import os
import re
import sys


def cylinders(world_file):
    """(x, y, radius) of every cylinder of a world file (flow-style entries)."""
    pattern = re.compile(r"\{x: ([-\d.e]+), y: ([-\d.e]+), radius: ([-\d.e]+)")
    with open(world_file) as f:
        return [tuple(float(v) for v in m.groups()) for m in pattern.finditer(f.read())]


def route_references(reference_csv):
    """(x, y) of the global reference at every row where it is defined."""
    points = []
    with open(reference_csv) as f:
        for row in csv.DictReader(f):
            if row["global_valid"] == "1":
                points.append((float(row["global_x"]), float(row["global_y"])))
    return points


def floor(points, trunks, margin):
    """Mean and max over `points` of the distance a UAV must keep from them."""
    needs = []
    for x, y in points:
        needs.append(max([0.0] + [r + margin - math.hypot(x - cx, y - cy) for cx, cy, r in trunks]))
    return (sum(needs) / len(needs), max(needs)) if needs else (float("nan"), float("nan"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir", help="swarm-eval run directory (world.yaml, reference-<id>.csv)")
    ap.add_argument("--margin", type=float, nargs="+", default=[0.4],
                    help="centre-to-surface distance kept from trunks [m] (default 0.4)")
    args = ap.parse_args()
    world = os.path.join(args.run_dir, "world.yaml")
    if not os.path.exists(world):
        sys.exit(f"deviation_floor: {world} does not exist (not a swarm-eval run directory?)")
    trunks = cylinders(world)
    uav_id = lambda path: int(re.search(r"reference-(\d+)\.csv$", path).group(1))
    files = sorted(glob.glob(os.path.join(args.run_dir, "reference-*.csv")), key=uav_id)
    if not files:
        sys.exit(f"deviation_floor: no reference-<id>.csv in {args.run_dir}")
    print(f"{len(trunks)} trunks; floor of the trajectory deviation, mean / max (m)")
    print("| margin (m) | " + " | ".join(f"UAV {uav_id(p)}" for p in files) + " |")
    print("|---|" + "---|" * len(files))
    references = [route_references(p) for p in files]
    for margin in args.margin:
        cells = [floor(points, trunks, margin) for points in references]
        print(f"| {margin:.2f} | " + " | ".join(f"{m:.3f} / {x:.2f}" for m, x in cells) + " |")


if __name__ == "__main__":
    main()
