#!/usr/bin/env python3
"""The README's examples run: every command of its sh blocks that starts
with build/bin/ or deploy/launch_local.sh is run from the repository root, in
order, and must exit 0. Commands that run until Ctrl-C (the refreshing
monitor), background the processes by hand (&, for loops) or are the two
top-level commands (run_main.sh, run_tests.sh: CI runs those) and the
benchmarks (minutes of CPU, not tests) are listed and skipped."""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import REPO, read_file, env_with_local_dds


def commands(readme):
    out = []
    for block in re.findall(r"```sh\n(.*?)```", readme, re.S):
        if "&" in block:
            # Processes started by hand in the background belong together.
            print("skip block (processes backgrounded by hand):", block.strip().splitlines()[0])
            continue
        for line in block.splitlines():
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            line = re.sub(r"^CYCLONEDDS_URI=\S+\s+", "", line)
            if line.startswith(("build/bin/", "deploy/launch_local.sh")):
                out.append(line)
    return out


def main():
    cmds = commands(read_file(os.path.join(REPO, "README.md")))
    assert len(cmds) >= 6, cmds
    ran = 0
    for cmd in cmds:
        if cmd.startswith("build/bin/bench/"):
            print(f"skip (benchmark: run by hand, not part of the tests): {cmd}")
            continue
        if "&" in cmd or cmd.startswith("for ") or re.fullmatch(r"build/bin/swarm-monitor\s*", cmd):
            print(f"skip (runs until stopped / backgrounded): {cmd}")
            continue
        if "../shared/" in cmd and not os.path.isdir(os.path.join(REPO, "..", "shared")):
            print(f"skip (no ../shared here): {cmd}")
            continue
        print(f"run: {cmd}", flush=True)
        r = subprocess.run(cmd, shell=True, cwd=REPO, env=env_with_local_dds(), capture_output=True,
                           text=True, timeout=600)
        assert r.returncode == 0, f"{cmd} exited {r.returncode}:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
        ran += 1
    assert ran >= 5, f"only {ran} README commands ran"
    print(f"PASS: {ran} README commands ran")


if __name__ == "__main__":
    main()
