#!/usr/bin/env python3
"""swarm-eval end to end: two runs of the default scenario (5 UAVs, empty
world, ~70 s simulated each) through deploy/launch_local.sh; checks that
report.md, results.csv, results.json and the run-0 figures exist, and that
results.json holds every key groundstation/eval/README.md lists with sane types and values."""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

RUN_KEYS = {"seed": int, "completed": bool, "collisions": int, "min_clearance_m": float,
            "coverage_efficiency": float, "real_time_factor": float, "replan_ms": dict, "uavs": list}
UAV_KEYS = ["id", "formation_dev_mean_m", "formation_dev_mean_pct", "formation_dev_max_m",
            "traj_dev_mean_m", "traj_dev_max_m", "path_length_m"]
SEED0 = 7
# The default mission (three waypoints of a 10 m square and back) in the
# paper's square formation: loose sanity bounds, not tuning targets.
MAX_FORMATION_MEAN_M = 0.5
MAX_TRAJ_MEAN_M = 0.5
MIN_COVERAGE = 0.8
MIN_PATH_M = 30.0


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def usage_topics(path):
    """topic -> direction -> samples, from a usage-<name>.yaml (flow-style rows)."""
    rows = {}
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line.startswith("- {topic: "):
                continue  # the other keys, and the rows of `stages`
            fields = dict(kv.split(": ", 1) for kv in line[3:-1].split(", "))
            rows.setdefault(fields["topic"], {})[fields["direction"]] = int(fields["samples"])
    return rows


# s (wall): simworld republishes the clock of a tick that waits this often
# (simworld.lockstep.keepalive_period_s in config/scenarios/default.yaml).
KEEPALIVE_PERIOD_S = 0.1

def check_process_loads(k, run, run_dir):
    """Every process reported its CPU time and DDS samples; each agent received
    only its own UAV's simulator state (one sample per tick, not one per UAV)."""
    procs = {p["process"]: p for p in run["processes"]}
    want = {"simworld", "groundstation"} | {f"agent-{i}" for i in range(1, 6)}
    assert set(procs) == want, f"run {k}: processes {sorted(procs)}"
    for name, p in procs.items():
        assert is_number(p["cpu_s_per_sim_s"]) and p["cpu_s_per_sim_s"] > 0.0, (name, p)
        assert p["samples_in_per_sim_s"] > 0.0, (name, p)
    ticks_per_s = run["ticks_per_sim_s"]
    assert is_number(ticks_per_s) and ticks_per_s > 0.0, run["ticks_per_sim_s"]
    sim_ticks = usage_topics(os.path.join(run_dir, "usage-simworld.yaml"))["sim/clock"]["out"]
    # The clock samples count a waiting tick's republished clock too (one per
    # keepalive period of wall time at most), which a loaded machine adds.
    republished_max = run["wall_time_s"] / KEEPALIVE_PERIOD_S
    for i in range(1, 6):
        topics = usage_topics(os.path.join(run_dir, f"usage-agent-{i}.yaml"))
        states = topics["sim/state"]["in"]
        # Start-up states (tick 0, repeated until every agent is there) come on
        # top of one per tick; another UAV's state would be 5x as many.
        assert sim_ticks - republished_max <= states <= 1.5 * sim_ticks, (
            f"run {k} agent {i}: {states} states, {sim_ticks} clock samples")
        frames = topics["sim/depth"]["in"]
        assert 0 < frames <= 0.2 * sim_ticks, f"run {k} agent {i}: {frames} depth frames, {sim_ticks} ticks"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True, help="simworld, agent, groundstation, swarm-worldgen")
    ap.add_argument("--eval-bin", default="", help="swarm-eval (default: <bin-dir>/swarm-eval)")
    ap.add_argument("--domain-id", type=int, default=160)
    args = ap.parse_args()
    exe = args.eval_bin or os.path.join(args.bin_dir, "swarm-eval")
    out = tempfile.mkdtemp(prefix="swarm-eval-")
    proc = subprocess.run([exe, "--scenario", "default", "--runs", "2", "--seed0", str(SEED0), "--out", out,
                           "--domain-id", str(args.domain_id), "--bin-dir", args.bin_dir],
                          capture_output=True, text=True, timeout=540)
    print(proc.stdout[-6000:])
    print(proc.stderr[-2000:], file=sys.stderr)
    assert proc.returncode == 0, f"swarm-eval exit code {proc.returncode}"
    assert "Table I" in proc.stdout and "Table II" in proc.stdout, "tables not printed"
    assert "run 2/2" in proc.stdout, "no progress/finish line for run 2"
    for name in ["report.md", "results.csv", "results.json", "run-000-map.png", "run-000-tour.png",
                 "run-000-formation_deviation.png"]:
        path = os.path.join(out, name)
        assert os.path.isfile(path) and os.path.getsize(path) > 0, f"{name} missing or empty"

    with open(os.path.join(out, "results.json")) as f:
        results = json.load(f)
    runs = results["runs"]
    assert len(runs) == 2, runs
    for k, run in enumerate(runs):
        for key, kind in RUN_KEYS.items():
            assert key in run, f"run {k}: key {key} missing"
            if kind is float:
                assert is_number(run[key]), f"run {k}: {key} = {run[key]!r} is not a finite number"
            elif kind is int:
                assert isinstance(run[key], int) and not isinstance(run[key], bool), f"run {k}: {key}"
            else:
                assert isinstance(run[key], kind), f"run {k}: {key} = {run[key]!r}"
        assert run["seed"] == SEED0 + k, run["seed"]
        assert run["completed"] is True, f"run {k} not completed: {run.get('failure')}"
        assert run["collisions"] == 0, run
        assert run["min_clearance_m"] > 0.0, run
        assert MIN_COVERAGE <= run["coverage_efficiency"] <= 1.0, run["coverage_efficiency"]
        assert run["real_time_factor"] > 0.0, run
        for q in ("median", "p99"):
            assert q in run["replan_ms"], run["replan_ms"]
            v = run["replan_ms"][q]
            assert v is None or (is_number(v) and v >= 0.0), f"replan_ms.{q} = {v!r}"
        if run["replan_ms"]["count"] > 0:
            assert run["replan_ms"]["median"] <= run["replan_ms"]["p99"], run["replan_ms"]
        ids = [u["id"] for u in run["uavs"]]
        assert ids == [1, 2, 3, 4, 5], ids
        for u in run["uavs"]:
            for key in UAV_KEYS:
                assert key in u and is_number(u[key]), f"run {k} uav {u.get('id')}: {key}"
            assert u["path_length_m"] > MIN_PATH_M, u
            assert u["formation_dev_max_m"] >= u["formation_dev_mean_m"] >= 0.0, u
            assert u["traj_dev_max_m"] >= u["traj_dev_mean_m"] >= 0.0, u
            assert u["formation_dev_mean_m"] <= MAX_FORMATION_MEAN_M, u
            assert u["traj_dev_mean_m"] <= MAX_TRAJ_MEAN_M, u
        assert run["uavs"][0]["formation_dev_max_m"] == 0.0, "the central UAV is the reference"
        check_process_loads(k, run, os.path.join(out, f"run-{k:03d}"))

    with open(os.path.join(out, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2 * 5, f"{len(rows)} CSV rows"
    assert {r["seed"] for r in rows} == {str(SEED0), str(SEED0 + 1)}
    with open(os.path.join(out, "report.md")) as f:
        report = f.read()
    assert "Table I" in report and "Table II" in report and "Paper mean (m)" in report
    shutil.rmtree(out)  # kept when an assertion fails, for the post-mortem
    print("test_eval_default: OK")


if __name__ == "__main__":
    main()
