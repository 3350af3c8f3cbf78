#!/usr/bin/env python3
"""Determinism: a lockstep mission gives the same result on a loaded machine.
The default scenario is flown twice, the second time with CPU hogs on every
core; the ground-truth logs of the two runs must be identical byte for byte."""
import argparse
import filecmp
import multiprocessing
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import REPO, launch_mission

SCENARIO = os.path.join(REPO, "config", "scenarios", "default.yaml")
HOG_SECONDS = 120  # bound on the load processes' lifetime


def hog(stop_at):
    x = 0
    while time.monotonic() < stop_at:
        x = (x * 31 + 7) % 1000003


def fly(bin_dir, domain_id, run_dir):
    out = launch_mission(bin_dir, SCENARIO, run_dir, domain_id, timeout_s=600)
    assert out.returncode == 0, out.stdout[-3000:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=154)
    args = ap.parse_args()
    quiet = tempfile.mkdtemp(prefix="swarm-det-quiet-")
    loaded = tempfile.mkdtemp(prefix="swarm-det-loaded-")
    fly(args.bin_dir, args.domain_id, quiet)
    stop_at = time.monotonic() + HOG_SECONDS
    hogs = [multiprocessing.Process(target=hog, args=(stop_at,)) for _ in range(os.cpu_count() or 2)]
    for h in hogs:
        h.start()
    try:
        t0 = time.monotonic()
        fly(args.bin_dir, args.domain_id, loaded)
        print(f"loaded run took {time.monotonic() - t0:.1f} s wall")
    finally:
        for h in hogs:
            h.terminate()
            h.join()
    for name in ("states.csv", "events.csv"):
        a, b = os.path.join(quiet, "truth", name), os.path.join(loaded, "truth", name)
        assert os.path.getsize(a) > 1000 or name == "events.csv", f"{a} is nearly empty"
        assert filecmp.cmp(a, b, shallow=False), f"{name} differs between the quiet and the loaded run"
    print("PASS: identical ground truth with and without load")


if __name__ == "__main__":
    main()
