#!/usr/bin/env python3
"""Loopback pinning (DESIGN.md, "Local networking rule"): with
deploy/cyclonedds/local.xml, simworld and two agents discover each other and
run lockstep ticks, and Cyclone DDS selected only the loopback interface in
every process (read from Cyclone's own configuration trace)."""
import argparse
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from swarm_testlib import REPO, env_with_local_dds, read_file

SCENARIO = os.path.join(REPO, "config", "scenarios", "default.yaml")


def traced_env(trace_file):
    # Appending a fragment keeps local.xml and adds Cyclone's config trace.
    return env_with_local_dds(
        f"<Tracing><Category>config</Category><OutputFile>{trace_file}</OutputFile></Tracing>")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=151)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="swarm-loopback-")
    common = ["--config", SCENARIO, "--agents", "2", "--domain-id", str(args.domain_id)]
    procs = {}
    try:
        procs["simworld"] = subprocess.Popen(
            [os.path.join(args.bin_dir, "simworld"), *common, "--duration", "2", "--start-on", "agents"],
            env=traced_env(f"{tmp}/simworld.trace"), stdout=open(f"{tmp}/simworld.log", "w"),
            stderr=subprocess.STDOUT)
        for i in (1, 2):
            procs[f"agent-{i}"] = subprocess.Popen(
                [os.path.join(args.bin_dir, "agent"), "--id", str(i), *common],
                env=traced_env(f"{tmp}/agent-{i}.trace"), stdout=open(f"{tmp}/agent-{i}.log", "w"),
                stderr=subprocess.STDOUT)
        # simworld ends by itself after 2 simulated seconds, which it can only
        # reach if both agents answered every tick; the agents then see SIM_END.
        for name, p in procs.items():
            assert p.wait(timeout=90) == 0, f"{name} failed: {read_file(f'{tmp}/{name}.log')}"
    finally:
        for p in procs.values():
            if p.poll() is None:
                p.kill()
    sim_log = read_file(f"{tmp}/simworld.log")
    assert "starting with 2 live agents" in sim_log, sim_log
    assert re.search(r"finished after 200 ticks", sim_log), sim_log
    for i in (1, 2):
        assert "simulation ended" in read_file(f"{tmp}/agent-{i}.log")
    for name in procs:
        trace = read_file(f"{tmp}/{name}.trace")
        lines = re.findall(r"selected interfaces: (.*)", trace)
        assert lines, f"{name}: no interface selection in Cyclone's trace"
        for line in lines:
            selected = re.findall(r"(\S+) \(index \d+", line)
            assert selected == ["lo"], f"{name}: Cyclone selected {selected}, expected only lo"
        print(f"{name}: selected interfaces {lines}")
    print("PASS")


if __name__ == "__main__":
    main()
