#!/usr/bin/env python3
"""Swarm-size sweep: runs swarm-eval on each size variant of the
paper scenario (config/scenarios/paper-<N>.yaml; N = 5 is paper.yaml) and
prints one row per size: completion, collisions, minimum clearance,
formation deviation (mean over the non-central UAVs of their mean, and the
largest max), trajectory deviation mean, real-time factor (simulated s per
wall s), CPU s per simulated s of all processes, DDS samples per tick of
all processes (written; received) and replan median / p99.

  python3 groundstation/eval/tools/sweep.py --bin-dir build/bin --out runs/sweep
  python3 groundstation/eval/tools/sweep.py --sizes 3 4 5 --runs 2

Each size's full report (report.md, results.json) is in <out>/<scenario>/.
"""
import argparse
import json
import os
import subprocess
import sys
import time

DEFAULT_SIZES = [3, 4, 5, 7, 9, 15, 25]


def scenario_for(size):
    return "paper" if size == 5 else f"paper-{size}"


def summarize(size, results):
    runs = results["runs"]
    done = sum(1 for r in runs if r.get("completed"))
    collisions = sum(int(r.get("collisions", 0)) for r in runs)
    clearance = min((r["min_clearance_m"] for r in runs if r.get("min_clearance_m") is not None),
                    default=float("nan"))
    form_means, form_max, traj_means, rtf, med, p99 = [], [], [], [], [], []
    cpu, written, received = [], [], []
    for r in runs:
        for u in r.get("uavs", []):
            if not u.get("central") and u.get("formation_dev_mean_m") is not None:
                form_means.append(u["formation_dev_mean_m"])
                form_max.append(u["formation_dev_max_m"])
            if u.get("traj_dev_mean_m") is not None:
                traj_means.append(u["traj_dev_mean_m"])
        if r.get("real_time_factor") is not None:
            rtf.append(r["real_time_factor"])
        procs = r.get("processes") or []
        ticks = r.get("ticks_per_sim_s")
        if procs:
            cpu.append(sum(p["cpu_s_per_sim_s"] for p in procs))
            if ticks:
                written.append(sum(p["samples_out_per_sim_s"] for p in procs) / ticks)
                received.append(sum(p["samples_in_per_sim_s"] for p in procs) / ticks)
        rp = r.get("replan_ms") or {}
        if rp.get("median") is not None:
            med.append(rp["median"])
            p99.append(rp["p99"])

    def mean(v):
        return sum(v) / len(v) if v else float("nan")

    return (f"| {size} | {done}/{len(runs)} | {collisions} | {clearance:.3f} | {mean(form_means):.2f} | "
            f"{max(form_max, default=float('nan')):.2f} | {mean(traj_means):.2f} | {mean(rtf):.2f} | "
            f"{mean(cpu):.2f} | {mean(written):.1f}; {mean(received):.1f} | "
            f"{mean(med):.2f} | {mean(p99):.2f} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin-dir", default="build/bin", help="folder of swarm-eval and the processes")
    ap.add_argument("--sizes", type=int, nargs="+", default=DEFAULT_SIZES, help="swarm sizes to run")
    ap.add_argument("--runs", type=int, default=1, help="seeded runs per size")
    ap.add_argument("--seed0", type=int, default=20250101)
    ap.add_argument("--out", default=f"runs/sweep-{time.strftime('%Y%m%d-%H%M%S')}")
    ap.add_argument("--domain-id", type=int, default=100, help="DDS domain of the first run")
    ap.add_argument("--timeout-s", type=float, default=3600.0, help="wall-clock bound per size")
    args = ap.parse_args()
    exe = os.path.join(args.bin_dir, "swarm-eval")
    if not os.access(exe, os.X_OK):
        sys.exit(f"sweep: {exe} is not an executable (build first, or pass --bin-dir)")
    for size in args.sizes:
        if size < 1:
            sys.exit(f"sweep: --sizes: {size} is not a swarm size")
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for i, size in enumerate(args.sizes):
        scenario = scenario_for(size)
        out = os.path.join(args.out, scenario)
        print(f"sweep: [{i + 1}/{len(args.sizes)}] {scenario} ({size} UAVs), {args.runs} run(s) -> {out}",
              flush=True)
        started = time.monotonic()
        try:
            proc = subprocess.run([exe, "--scenario", scenario, "--runs", str(args.runs), "--seed0",
                                   str(args.seed0), "--out", out, "--domain-id", str(args.domain_id),
                                   "--bin-dir", args.bin_dir, "--figures", "none"],
                                  capture_output=True, text=True, timeout=args.timeout_s)
        except subprocess.TimeoutExpired:
            print(f"sweep: {scenario} exceeded {args.timeout_s:.0f} s wall; skipped", flush=True)
            rows.append(f"| {size} | timeout | | | | | | | | | | |")
            continue
        results_path = os.path.join(out, "results.json")
        if proc.returncode != 0 or not os.path.isfile(results_path):
            print(proc.stderr[-2000:], file=sys.stderr)
            print(f"sweep: {scenario}: swarm-eval exit code {proc.returncode}", flush=True)
            rows.append(f"| {size} | failed (exit {proc.returncode}) | | | | | | | | | | |")
            continue
        with open(results_path) as f:
            rows.append(summarize(size, json.load(f)))
        print(f"sweep: {scenario} done in {time.monotonic() - started:.0f} s wall", flush=True)
    table = ["| UAVs | completed | collisions | min clearance (m) | formation dev mean (m) | "
             "formation dev max (m) | traj dev mean (m) | real-time factor | CPU s per sim s | "
             "DDS samples per tick (written; received) | replan median (ms) | replan p99 (ms) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"] + rows
    text = "\n".join(table)
    print(text)
    with open(os.path.join(args.out, "sweep.md"), "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    main()
