#!/usr/bin/env python3
"""Smoke test of the lockstep benchmark (tests/bench/lockstep): with 2 agent
processes and 50 ticks it completes every configuration of a sweep (own and
all readers; no exchange, peer exchange, peer exchange plus depth), prints
its table, and leaves no agent process behind. It asserts no timing: the
figures depend on the machine (docs/performance.md)."""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import env_with_local_dds


def children_named(name):
    """PIDs of processes whose command line starts with `name`."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                argv = f.read().split(b"\0")
        except OSError:
            continue
        if argv and argv[0].decode(errors="replace") == name:
            pids.append(int(entry))
    return pids


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=227)
    args = ap.parse_args()
    bench = os.path.join(args.bin_dir, "bench", "lockstep_bench")
    cmd = [bench, "--agents", "2", "--ticks", "50", "--sweep", "--state-to", "both",
           "--domain-id", str(args.domain_id), "--ddsperf-seconds", "1", "--max-wall", "30"]
    out = subprocess.run(cmd, env=env_with_local_dds(), capture_output=True, text=True, timeout=240)
    assert out.returncode == 0, f"exit {out.returncode}\n{out.stdout}\n{out.stderr}"
    rows = [l for l in out.stdout.splitlines() if re.match(r"\| 2 \| (own|all) \|", l)]
    assert len(rows) == 6, out.stdout
    for row in rows:
        cells = [c.strip() for c in row.strip("|").split("|")]
        assert cells[4] == "40", row  # measured ticks: 50 minus the 10 warm-up ticks
        assert float(cells[5]) > 0, row
    assert re.search(r"^ddsperf", out.stdout, re.M), out.stdout
    assert not children_named(bench), "agent processes left behind"

    # Without CYCLONEDDS_URI it refuses to start, as every project process.
    env = dict(os.environ)
    env.pop("CYCLONEDDS_URI", None)
    refused = subprocess.run([bench, "--agents", "1", "--ticks", "10"], env=env,
                             capture_output=True, text=True, timeout=30)
    assert refused.returncode == 2 and "CYCLONEDDS_URI" in refused.stderr, refused


if __name__ == "__main__":
    main()
