#!/usr/bin/env python3
"""The paper's scenario end to end (config/scenarios/paper.yaml): the ground
station plans the POI tour (PC-TSP-TW, CBC), 5 agents fly it in formation
through the 110-cylinder forest with local replanning, every UAV lands, and
the swarm's merged explored-area map (the paper's "collective perception")
loads with OctoMap and is occupied at the cylinders the UAVs passed.
Flown through swarm-eval (seed 20250101, lockstep: the same flight on any
machine), whose figures are a regression guard: a change that flies worse
than the figures reached below (beyond a small margin) fails.
Prints the paper's tables for the run.
With --console-at T, swarm-console observes the run (its world file, no
scenario: it plans nothing) and headless Chromium shoots its page at
mission time T into the run directory (console-paper.png), showing all 5
UAVs; the console only reads, so the lockstep flight is the same."""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "groundstation",
                                "console"))
from swarm_testlib import REPO, env_with_local_dds, read_file, stop_group, wait_for

SCENARIO = os.path.join(REPO, "config", "scenarios", "paper.yaml")
WORLD = os.path.join(REPO, "config", "worlds", "paper_forest.yaml")
PASS_DISTANCE_M = 2.5   # a cylinder counts as passed when a UAV flew this close to its surface
MIN_OCCUPIED_FRACTION = 0.8
PROBES = 9  # query points per cylinder

# Figures of seed 20250101 reached with the planner defaults of
# docs/flight-quality.md "Tighter clearance, tracking, cheapest guess"
# (swarm-eval --scenario paper --runs 1): per UAV (formation mean, formation
# max, trajectory mean, trajectory max) in metres. Lower them when a change
# flies better.
REACHED = {
    1: (0.000, 0.000, 0.159, 3.623),
    2: (0.101, 1.313, 0.164, 1.782),
    3: (0.120, 1.607, 0.171, 1.748),
    4: (0.159, 3.273, 0.162, 1.882),
    5: (0.174, 4.374, 0.147, 1.359),
}
REACHED_COVERAGE = 0.978
REACHED_COMPLETION_S = 198.6
MEAN_MARGIN = (1.05, 0.01)  # a mean may grow to reached * 1.05 + 0.01 m
MAX_MARGIN = (1.10, 0.10)   # a maximum to reached * 1.10 + 0.10 m
MIN_CLEARANCE_M = 0.10      # the flight-quality floor (reached: 0.137)
COVERAGE_MARGIN = 0.005
COMPLETION_MARGIN_S = 2.0
POIS = 6
UAV_IDS = [1, 2, 3, 4, 5]
MIN_PATH_M = 100.0  # every UAV flies the ~160 m tour (a UAV left at home flies ~0)
# The plan is what is flown: each POI's flown arrival within this of the
# planned one (both: the central within the arrival radius; reached: 0.04 s).
MAX_ARRIVAL_DIFFERENCE_S = 5.0


def check_reached(run):
    """The regression guard on swarm-eval's run record."""
    failures = []
    ids = [u["id"] for u in run["uavs"]]
    if ids != UAV_IDS:
        failures.append(f"Tables I/II list UAVs {ids}, not {UAV_IDS}")
    for u in run["uavs"]:
        if u["path_length_m"] < MIN_PATH_M:
            failures.append(f"UAV {u['id']} flew only {u['path_length_m']:.1f} m")
    if run["collisions"] != 0:
        failures.append(f"{run['collisions']} collisions")
    if run["min_clearance_m"] < MIN_CLEARANCE_M:
        failures.append(f"min clearance {run['min_clearance_m']:.3f} m < {MIN_CLEARANCE_M}")
    if run["coverage_efficiency"] < REACHED_COVERAGE - COVERAGE_MARGIN:
        failures.append(f"coverage {run['coverage_efficiency']:.3f} < {REACHED_COVERAGE} - margin")
    if run["pois_in_window"] != POIS:
        failures.append(f"{run['pois_in_window']} of {POIS} POIs in their window")
    if run["max_arrival_difference_s"] is None or \
            run["max_arrival_difference_s"] > MAX_ARRIVAL_DIFFERENCE_S:
        failures.append(f"flown arrivals differ from the plan by {run['max_arrival_difference_s']} s")
    if run["completion_time_s"] is None or \
            run["completion_time_s"] > REACHED_COMPLETION_S + COMPLETION_MARGIN_S:
        failures.append(f"completion {run['completion_time_s']} s > {REACHED_COMPLETION_S} s + margin")
    keys = ("formation_dev_mean_m", "formation_dev_max_m", "traj_dev_mean_m", "traj_dev_max_m")
    for u in run["uavs"]:
        if u["id"] not in REACHED:
            continue  # reported above as a wrong formation
        for key, reached in zip(keys, REACHED[u["id"]]):
            scale, offset = MAX_MARGIN if key.endswith("max_m") else MEAN_MARGIN
            limit = reached * scale + offset
            if u[key] > limit:
                failures.append(f"UAV {u['id']} {key} {u[key]:.3f} > {limit:.3f} (reached {reached})")
    assert not failures, "flies worse than reached: " + "; ".join(failures)


# s wall: swarm-eval writes the run's world within seconds; Chromium starts,
# loads the page and shows the swarm within a minute on a loaded machine.
WORLD_TIMEOUT_S = 120
PAGE_TIMEOUT_S = 60
EVAL_TIMEOUT_S = 1200  # s wall for the whole evaluation
# s of mission time the page is opened before its screenshot: the deviation
# plot draws what the page received, and Chromium takes 5-10 s of wall time
# (15-30 s of mission at 3 simulated seconds per wall second) to start and
# connect on a loaded machine.
PAGE_HISTORY_S = 45.0


def console_state(base):
    try:
        with urllib.request.urlopen(base + "/api/state", timeout=10) as r:
            return json.loads(r.read())
    except OSError:
        return None  # 503 before the first push, or not listening yet


def shoot_console(args, out_dir, evaluation):
    """Starts swarm-console on the run's domain and world, shoots its page at
    mission time args.console_at into the run directory; returns the
    screenshot's path. Stops the console before returning."""
    from page_probe import Page
    run_dir = os.path.join(out_dir, "run-000")  # swarm-eval's first run
    world = os.path.join(run_dir, "world.yaml")
    wait_for(lambda: os.path.exists(world) or evaluation.poll() is not None, WORLD_TIMEOUT_S,
             period_s=0.5, what=f"swarm-eval's {world}")
    port_file = os.path.join(out_dir, "console-port")
    console = subprocess.Popen(
        [os.path.join(args.bin_dir, "swarm-console"), "--port", "0", "--port-file", port_file,
         "--domain-id", str(args.domain_id), "--world", world],
        env=env_with_local_dds(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        start_new_session=True)
    try:
        wait_for(lambda: read_file(port_file).strip(), 30, what="the console's port file")
        base = f"http://127.0.0.1:{int(read_file(port_file))}"

        def at_mission_time(t_s):
            s = console_state(base)
            t = s and s["clock"]["mission_time_s"]
            return evaluation.poll() is not None or (t is not None and t >= t_s)
        opened_at = max(0.0, args.console_at - PAGE_HISTORY_S)
        wait_for(lambda: at_mission_time(opened_at), EVAL_TIMEOUT_S, period_s=1.0,
                 what=f"mission time {opened_at} s")
        assert evaluation.poll() is None, "the run ended before the console's page was opened"
        page = Page(PAGE_TIMEOUT_S)
        try:
            page.open(base + "/")

            def shows_swarm():
                shown = page.shown()
                ok = (shown and shown["connection"] == "live" and len(shown["rows"]) == len(UAV_IDS)
                      and all(r["cells"][5] != "–" for r in shown["rows"]))
                return shown if ok else None
            wait_for(shows_swarm, PAGE_TIMEOUT_S, period_s=0.25,
                     what="the console's page showing 5 UAVs")
            wait_for(lambda: at_mission_time(args.console_at), EVAL_TIMEOUT_S, period_s=0.5,
                     what=f"mission time {args.console_at} s")
            shown = wait_for(shows_swarm, PAGE_TIMEOUT_S, period_s=0.25,
                             what="the console's page showing 5 UAVs")
            assert evaluation.poll() is None, "the run ended before the console's screenshot"
            assert sorted(r["id"] for r in shown["rows"]) == UAV_IDS, shown["rows"]
            shot = os.path.join(run_dir, "console-paper.png")
            page.screenshot(shot)
            span = page.evaluate("Math.max(0, ...Object.values(deviations).map("
                                 "(s) => s.length ? s[s.length - 1][0] - s[0][0] : 0))")
            print(f"console: {shown['clock']}, {shown['summary']}, deviation plot over {span:.1f} s; "
                  f"screenshot {shot}")
        finally:
            page.close()
        assert os.path.getsize(shot) > 10000, "screenshot is (nearly) empty"
        return shot
    finally:
        # The console's CPU time (user + system, /proc/PID/stat fields 14-15).
        fields = read_file(f"/proc/{console.pid}/stat").rsplit(")", 1)[-1].split()
        if len(fields) > 12:
            cpu_s = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
            print(f"console: {cpu_s:.1f} s CPU")
        stop_group(console)
        print(console.stdout.read()[-800:])


def cylinders(world):
    out = []
    for m in re.finditer(r"\{x: ([-\d.e]+), y: ([-\d.e]+), radius: ([-\d.e]+)", read_file(world)):
        out.append(tuple(float(v) for v in m.groups()))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=155)
    ap.add_argument("--console-at", type=float, default=None,
                    help="mission time (s) at which swarm-console's page is shot (console-paper.png)")
    args = ap.parse_args()
    out_dir = tempfile.mkdtemp(prefix="swarm-paper-")
    started = time.monotonic()
    with open(os.path.join(out_dir, "eval.out"), "w") as eval_out, \
            open(os.path.join(out_dir, "eval.err"), "w") as eval_err:
        evaluation = subprocess.Popen(
            [os.path.join(args.bin_dir, "swarm-eval"), "--scenario", SCENARIO, "--runs", "1",
             "--out", out_dir, "--figures", "none", "--domain-id", str(args.domain_id),
             "--bin-dir", args.bin_dir, "--repo", REPO],
            stdout=eval_out, stderr=eval_err, text=True, start_new_session=True)
        try:
            shot = shoot_console(args, out_dir, evaluation) if args.console_at is not None else None
            evaluation.wait(timeout=max(1.0, EVAL_TIMEOUT_S - (time.monotonic() - started)))
        finally:
            if evaluation.poll() is None:
                stop_group(evaluation)
    out = subprocess.CompletedProcess(evaluation.args, evaluation.returncode,
                                      read_file(os.path.join(out_dir, "eval.out")),
                                      read_file(os.path.join(out_dir, "eval.err")))
    print(out.stdout[-4000:], out.stderr[-2000:])
    with open(os.path.join(out_dir, "results.json")) as f:
        run = json.load(f)["runs"][0]
    assert out.returncode == 0 and run["completed"], f"swarm-eval exit {out.returncode}: {run['failure']}"
    assert run["seed"] == 20250101, run["seed"]
    check_reached(run)
    if shot:
        print("console screenshot:", shot)
    run_dir = run["run_dir"]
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
    # The world the run flew (swarm-eval regenerates the seed's forest).
    for cx, cy, r in cylinders(run["world_file"] or WORLD):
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
