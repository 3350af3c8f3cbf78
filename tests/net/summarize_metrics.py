#!/usr/bin/env python3
"""Checks one networked run's swarm-report metrics (zero collisions, every UAV
flew the route) and writes a one-line summary: the figures the issue's
closing note asks for (formation and trajectory deviation per case)."""
import argparse
import json
import sys

# A route flown for real has thousands of 100 Hz samples per UAV; far fewer
# means the run ended early (e.g. an agent was declared failed and landed).
MIN_ROUTE_SAMPLES = 1000


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("metrics")
    ap.add_argument("--case", required=True)
    ap.add_argument("--links", default="unimpaired")
    ap.add_argument("--wall-s", type=float, required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    with open(args.metrics) as f:
        m = json.load(f)
    problems = []
    if m["collisions"] != 0:
        problems.append(f"{m['collisions']} collisions")
    members = [u for u in m["uavs"] if not u["central"]]
    for u in m["uavs"]:
        if u["route_samples"] < MIN_ROUTE_SAMPLES:
            problems.append(f"uav {u['id']} has only {u['route_samples']} route samples")
    form_mean = max(u["formation_dev_mean_m"] for u in members) if members else 0.0
    form_max = max(u["formation_dev_max_m"] for u in members) if members else 0.0
    traj_mean = max(u["traj_dev_mean_m"] for u in m["uavs"])
    traj_max = max(u["traj_dev_max_m"] for u in m["uavs"])
    line = (f"case={args.case} links='{args.links}' wall_s={args.wall_s:.0f} collisions={m['collisions']} "
            f"route_s={m['route_end_s'] - m['route_start_s']:.2f} "
            f"formation_dev_mean_m(worst uav)={form_mean:.4f} formation_dev_max_m={form_max:.4f} "
            f"traj_dev_mean_m(worst uav)={traj_mean:.4f} traj_dev_max_m={traj_max:.4f}")
    print("netns_swarm: " + line)
    with open(args.out, "w") as f:
        f.write(line + "\n")
    if problems:
        print("netns_swarm: FAIL: " + "; ".join(problems), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
