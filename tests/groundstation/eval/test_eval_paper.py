#!/usr/bin/env python3
"""The paper's experiment end to end (the full-stack acceptance test): one
lockstep run of the `paper` scenario (5 UAVs in the 4 m square with the
central UAV in the middle, the 110-trunk forest, the TSP-planned POI tour)
through swarm-eval; the mission must complete with zero collisions
(UAV-obstacle and UAV-UAV, as simworld's truth log records them)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

SEED = 20250101  # the scenario's default forest
MIN_PATH_M = 100.0  # every UAV flies the ~160 m tour (a UAV left at home flies ~0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True, help="simworld, agent, groundstation, swarm-worldgen")
    ap.add_argument("--domain-id", type=int, default=162)
    ap.add_argument("--timeout-s", type=float, default=900.0, help="wall-clock bound of the run")
    args = ap.parse_args()
    out = tempfile.mkdtemp(prefix="swarm-eval-paper-")
    cmd = [os.path.join(args.bin_dir, "swarm-eval"), "--scenario", "paper", "--runs", "1",
           "--seed0", str(SEED), "--out", out, "--domain-id", str(args.domain_id),
           "--bin-dir", args.bin_dir, "--figures", "none"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout_s)
    print(proc.stdout[-6000:])
    print(proc.stderr[-2000:], file=sys.stderr)
    assert proc.returncode == 0, f"swarm-eval exit code {proc.returncode}"
    with open(os.path.join(out, "results.json")) as f:
        runs = json.load(f)["runs"]
    assert len(runs) == 1, runs
    run = runs[0]
    assert run["seed"] == SEED, run["seed"]
    assert run["completed"] is True, f"mission not completed: {run.get('failure')} (run folder {out})"
    assert run["collisions"] == 0, f"{run['collisions']} collisions (run folder {out})"
    assert run["min_clearance_m"] > 0.0, run["min_clearance_m"]
    assert [u["id"] for u in run["uavs"]] == [1, 2, 3, 4, 5], run["uavs"]
    for u in run["uavs"]:
        assert u["path_length_m"] >= MIN_PATH_M, f"UAV {u['id']} flew only {u['path_length_m']} m"
    print(f"paper mission: completed, 0 collisions, min clearance {run['min_clearance_m']:.3f} m")


if __name__ == "__main__":
    main()
