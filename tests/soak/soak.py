#!/usr/bin/env python3
"""Fault soak: K seeded missions of tests/fault/data/fault_short.yaml, each
with a random combination of the fault suite's faults at random moments of
the route, then one table of what happened.

Faults (tests/fault/test_fault.py has each alone with its assertions):
  kill_member    SIGKILL a non-central agent
  kill_central   SIGKILL the central UAV (1): a central loss and re-election
  freeze         SIGSTOP a non-central agent, SIGCONT it a few seconds later
  restart_agent  SIGKILL a non-central agent, start its command line again
  gs_restart     SIGKILL the ground station, start it again

Each mission draws 1..--max-faults distinct faults (distinct victims) and a
moment for each in [FAULT_FROM_S, FAULT_TO_S] wall after the route began,
from random.Random(seed * 1000 + mission index). A mission with a restart
or a ground-station restart is paced at real time (--max-rtf 1, as
test_fault.py's restart cases: a restarted process plans for a few wall
seconds, and unpaced lockstep would fly most of the route meanwhile, or
all of it); the others run unpaced, as the fault suite does.

Per mission: completed (the ground station's report), collisions
(swarm-report), detection (wall s from a kill or stop to simworld's failure
declaration), re-formation (simulated s from a declaration until the
formation deviation of the agents never hit stays under REFORM_DEV_M for
REFORM_HOLD_S), rejoins (a frozen or restarted agent readmitted by simworld
and back in formation), data lost (POIs the report lists as not visited,
explored maps that were never written). The summary gives missions
completed, total collisions, detection and re-formation median and max,
rejoins, data lost. With --check the script fails unless every mission
completed without collision and every fault was detected.

  tests/soak/soak.py --bin-dir build/bin --missions 30 --seed 1 --domain-id 199
"""
import argparse
import csv
import json
import math
import os
import random
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "integration"))
from swarm_testlib import REPO, log_time, read_file, read_pids, start_launcher, stop_group, wait_for  # noqa: E402

SCENARIO = os.path.join(REPO, "tests", "fault", "data", "fault_short.yaml")
AGENTS = 5
CENTRAL = 1
FAULTS = ["kill_member", "kill_central", "freeze", "restart_agent", "gs_restart"]
FAULT_FROM_S = 0.5     # s wall after EXECUTING: the earliest fault
# s wall: the latest. Unpaced, the route takes ~20 s wall after EXECUTING
# on this machine (fault suite: 22-35 s per mission): a fault at 8 s still
# leaves the swarm a third of it to re-form.
FAULT_TO_S = 8.0
FREEZE_S = (2.5, 4.0)  # s wall stopped, as test_fault.py
DOWN_S = (0.5, 3.0)    # s wall from a kill to the restart (agent or ground station)
REFORM_DEV_M = 0.3     # m, formation deviation of a re-formed swarm (test_fault.py) ...
REFORM_HOLD_S = 2.0    # s simulated, held this long
MAX_RTF = 1.0          # default of --max-rtf
RUN_TIMEOUT_S = 240    # s wall per mission (default of --run-timeout-s)


def plan_mission(rng, max_faults):
    """The faults of one mission: [(time_s, kind, victim, extra_s)], sorted."""
    members = [i for i in range(1, AGENTS + 1) if i != CENTRAL]
    kinds = rng.sample(FAULTS, rng.randint(1, max_faults))
    victims = rng.sample(members, sum(k in ("kill_member", "freeze", "restart_agent") for k in kinds))
    plan = []
    for k in kinds:
        t = rng.uniform(FAULT_FROM_S, FAULT_TO_S)
        if k == "kill_central":
            plan.append((t, k, CENTRAL, 0.0))
        elif k == "gs_restart":
            plan.append((t, k, None, rng.uniform(*DOWN_S)))
        else:
            extra = rng.uniform(*FREEZE_S) if k == "freeze" else rng.uniform(*DOWN_S)
            plan.append((t, k, victims.pop(), 0.0 if k == "kill_member" else extra))
    return sorted(plan, key=lambda f: f[0])


def agent_command(bin_dir, domain_id, run_dir, v):
    """The launcher's agent command line (deploy/launch_local.sh), with files of its own."""
    return [os.path.join(bin_dir, "agent"), "--id", str(v), "--mode", "lockstep", "--config", SCENARIO,
            "--agents", str(AGENTS), "--domain-id", str(domain_id), "--log-level", "info",
            "--reference-log", os.path.join(run_dir, f"reference-{v}-restarted.csv"),
            "--planner-log", os.path.join(run_dir, f"planner-{v}-restarted.csv"),
            "--explored-map", os.path.join(run_dir, f"explored-{v}-restarted.bt")]


def gs_command(bin_dir, domain_id, run_dir):
    return [os.path.join(bin_dir, "groundstation"), "--config", SCENARIO, "--agents", str(AGENTS),
            "--domain-id", str(domain_id), "--report", os.path.join(run_dir, "report.md")]


def fly(args, run_dir, plan):
    """Flies one mission with its faults; returns (launcher output, fault walls, restarted procs)."""
    paced = any(kind in ("restart_agent", "gs_restart") for _, kind, _, _ in plan)
    launcher = start_launcher(args.bin_dir, SCENARIO, run_dir, args.domain_id, AGENTS,
                              ("--max-rtf", str(args.max_rtf)) if paced else ())
    # (wall time, action, victim); the actions of one fault in order.
    actions = []
    for t, kind, v, extra in plan:
        if kind in ("kill_member", "kill_central"):
            actions.append((t, "kill", v))
        elif kind == "freeze":
            actions += [(t, "stop", v), (t + extra, "cont", v)]
        elif kind == "restart_agent":
            actions += [(t, "kill", v), (t + extra, "restart", v)]
        else:
            actions += [(t, "kill_gs", None), (t + extra, "start_gs", None)]
    actions.sort(key=lambda a: a[0])
    fault_wall = {}   # victim -> wall time of its kill or stop
    procs = []
    started = time.monotonic()
    try:
        wait_for(lambda: "-> EXECUTING" in read_file(os.path.join(run_dir, "agent-1.log")), 120,
                 what="EXECUTING")
        t0 = time.monotonic()
        pids = read_pids(run_dir)
        for t, action, v in actions:
            time.sleep(max(0.0, t0 + t - time.monotonic()))
            if launcher.poll() is not None:
                break
            if action in ("kill", "stop"):
                fault_wall[v] = time.time()
                os.kill(pids[f"agent-{v}"], signal.SIGKILL if action == "kill" else signal.SIGSTOP)
            elif action == "cont":
                os.kill(pids[f"agent-{v}"], signal.SIGCONT)
            elif action == "restart":
                log = open(os.path.join(run_dir, f"agent-{v}-restarted.log"), "w")
                procs.append(subprocess.Popen(agent_command(args.bin_dir, args.domain_id, run_dir, v),
                                              stdout=log, stderr=subprocess.STDOUT))
            elif action == "kill_gs":
                os.kill(pids["groundstation"], signal.SIGKILL)
            else:
                log = open(os.path.join(run_dir, "groundstation-restarted.log"), "w")
                procs.append(subprocess.Popen(gs_command(args.bin_dir, args.domain_id, run_dir),
                                              stdout=log, stderr=subprocess.STDOUT))
        launcher.wait(timeout=max(10.0, args.run_timeout_s - (time.monotonic() - started)))
        for p in procs:
            p.wait(timeout=60)
    finally:
        # A frozen agent must not outlive the mission stopped.
        for t, action, v in actions:
            if action == "stop" and v in fault_wall:
                try:
                    os.kill(read_pids(run_dir)[f"agent-{v}"], signal.SIGCONT)
                except (ProcessLookupError, KeyError):
                    pass
        if launcher.poll() is None:
            stop_group(launcher, signal.SIGTERM, timeout_s=30)
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
    return launcher.stdout.read(), fault_wall, procs


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(l for l in f if not l.startswith("#")))


def formation_deviation(run_dir, agents, central):
    """[(t, worst deviation)] of `agents` against `central` (DESIGN.md), per tick both log."""
    rows = {}
    for i in agents:
        path = os.path.join(run_dir, f"reference-{i}.csv")
        if not os.path.exists(path):
            continue
        rows[i] = {r["time"]: r for r in read_rows(path) if r["global_valid"] == "1"}
    if central not in rows or len(rows) < 2:
        return []

    def vec(r, p):
        return (float(r[p + "_x"]), float(r[p + "_y"]), float(r[p + "_z"]))
    out = []
    for t in sorted(set.intersection(*[set(m) for m in rows.values()]), key=float):
        c = rows[central][t]
        worst = 0.0
        for i, m in rows.items():
            if i != central:
                r = m[t]
                worst = max(worst, abs(math.dist(vec(r, "est"), vec(c, "est")) -
                                       math.dist(vec(r, "global"), vec(c, "global"))))
        out.append((float(t), worst))
    return out


def reform_time(dev, t_loss):
    """Simulated s from t_loss until the deviation stays under REFORM_DEV_M for REFORM_HOLD_S."""
    after = [(t, w) for t, w in dev if t >= t_loss]
    for k, (t, _) in enumerate(after):
        hold = [w for tt, w in after[k:] if tt <= t + REFORM_HOLD_S]
        if after[-1][0] - t >= REFORM_HOLD_S and all(w <= REFORM_DEV_M for w in hold):
            return max(0.0, t - t_loss)
    return None


def analyse(args, run_dir, plan, output, fault_wall, procs):
    report = read_file(os.path.join(run_dir, "report.md"))
    sim_log = read_file(os.path.join(run_dir, "simworld.log")).splitlines()
    r = {"completed": "outcome: completed" in report, "crashed": []}
    for m in re.finditer(r"(\S+) \(pid \d+\) exited with code (\d+)", output):
        name, code = m.group(1), int(m.group(2))
        killed = any(k in ("kill_member", "kill_central", "restart_agent") and name == f"agent-{v}"
                     for _, k, v, _ in plan) or (name == "groundstation" and
                                                 any(k == "gs_restart" for _, k, _, _ in plan))
        if code != 0 and not killed:
            r["crashed"].append(f"{name}={code}")
    r["crashed"] += [f"restarted={p.returncode}" for p in procs if p.returncode not in (0,)]
    try:
        metrics = json.loads(subprocess.run(
            [os.path.join(args.bin_dir, "swarm-report"), run_dir, "--config", SCENARIO, "--json"],
            capture_output=True, text=True, timeout=120, check=True).stdout)
        r["collisions"] = metrics["collisions"]
    except (subprocess.CalledProcessError, json.JSONDecodeError, KeyError) as e:
        r["collisions"] = None
        r["report_error"] = str(e)[:200]
    # Detection (wall) and the simulated moment of each declaration.
    r["detect_s"], declared_sim = {}, {}
    for v, wall in fault_wall.items():
        line = next((l for l in sim_log if f"agent {v} declared failed" in l and log_time(l) >= wall - 0.5),
                    None)
        r["detect_s"][v] = round(log_time(line) - wall, 3) if line else None
        if line:
            declared_sim[v] = float(re.search(r"declared failed at t=([0-9.]+) s", line).group(1))
    # Re-formation of the agents never hit, against the central of the end.
    hit = {v for _, k, v, _ in plan if v is not None}
    untouched = [i for i in range(1, AGENTS + 1) if i not in hit]
    central = CENTRAL if CENTRAL in untouched else min(untouched)
    dev = formation_deviation(run_dir, untouched, central)
    r["reform_s"] = {}
    for v, t in declared_sim.items():
        rt = reform_time(dev, t) if dev else None
        r["reform_s"][v] = round(rt, 2) if rt is not None else None
    # Rejoins.
    rejoiners = [v for _, k, v, _ in plan if k in ("freeze", "restart_agent")]
    r["rejoins_tried"] = len(rejoiners)
    r["rejoined"] = 0
    for v in rejoiners:
        k = next(k for _, k, vv, _ in plan if vv == v)
        log = read_file(os.path.join(run_dir, f"agent-{v}-restarted.log" if k == "restart_agent"
                                     else f"agent-{v}.log"))
        readmitted = any(f"agent {v} readmitted" in l for l in sim_log)
        if readmitted and "this UAV is back in formation" in log:
            r["rejoined"] += 1
    # Data lost.
    r["pois_not_visited"] = report.count("not visited")
    maps = 0
    for i in range(1, AGENTS + 1):
        names = [f"explored-{i}.bt"]
        if any(k == "restart_agent" and v == i for _, k, v, _ in plan):
            names.append(f"explored-{i}-restarted.bt")
        maps += sum(not os.path.exists(os.path.join(run_dir, n)) for n in names)
    r["maps_lost"] = maps
    return r


def fmt_stats(values):
    vals = [v for v in values if v is not None]
    if not vals:
        return "-"
    return f"{statistics.median(vals):.2f} / {max(vals):.2f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--missions", type=int, default=30)
    ap.add_argument("--first", type=int, default=0,
                    help="index of the first mission (to fly one mission of a soak again)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-faults", type=int, default=3, choices=range(1, len(FAULTS) + 1))
    ap.add_argument("--domain-id", type=int, default=199)
    ap.add_argument("--json", help="also write every mission's figures to this file")
    ap.add_argument("--check", action="store_true",
                    help="fail unless every mission completed, without collision, every fault detected")
    ap.add_argument("--keep", action="store_true", help="keep the run directories")
    ap.add_argument("--max-rtf", type=float, default=MAX_RTF,
                    help="pace of the missions with a restart: at most this many times real time "
                         "(the CI check flies them at 2, as fault.gs_restart)")
    ap.add_argument("--run-timeout-s", type=float, default=RUN_TIMEOUT_S,
                    help="s wall per mission before it is stopped (a loaded machine runs the "
                         "paced missions slower than real time)")
    args = ap.parse_args()
    if not math.isfinite(args.max_rtf) or args.max_rtf <= 0:
        ap.error(f"--max-rtf must be a positive number of times real time, not {args.max_rtf}")
    results = []
    print("| mission | faults (wall s after EXECUTING: kind victim) | completed | collisions | "
          "detect max s | reform max s | rejoined | POIs not visited | maps lost | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for k in range(args.first, args.first + args.missions):
        rng = random.Random(args.seed * 1000 + k)
        plan = plan_mission(rng, args.max_faults)
        run_dir = tempfile.mkdtemp(prefix=f"swarm-soak-{k}-")
        started = time.monotonic()
        try:
            output, fault_wall, procs = fly(args, run_dir, plan)
            r = analyse(args, run_dir, plan, output, fault_wall, procs)
        # A bounded wait ran out: the mission did not start, or did not end
        # within --run-timeout-s (its processes are stopped); the soak goes on.
        except (AssertionError, subprocess.TimeoutExpired) as e:
            r = {"completed": False, "crashed": [], "collisions": None, "detect_s": {}, "reform_s": {},
                 "rejoins_tried": 0, "rejoined": 0, "pois_not_visited": None, "maps_lost": None,
                 "error": str(e)[:200]}
        r["wall_s"] = round(time.monotonic() - started, 1)
        r["mission"] = k
        r["faults"] = [{"t": round(t, 2), "kind": kind, "victim": v} for t, kind, v, _ in plan]
        results.append(r)
        faults = ", ".join(f"{t:.1f}: {kind}{'' if v is None else ' ' + str(v)}" for t, kind, v, _ in plan)
        detect = [d for d in r["detect_s"].values()]
        reform = [d for d in r["reform_s"].values()]
        print(f"| {k} | {faults} | {'yes' if r['completed'] else 'NO'}"
              f"{' crashed ' + ' '.join(r['crashed']) if r['crashed'] else ''} | {r['collisions']} | "
              f"{max([d for d in detect if d is not None], default='-')}"
              f"{' (undetected)' if None in detect else ''} | "
              f"{max([d for d in reform if d is not None], default='-')}"
              f"{' (not re-formed)' if None in reform else ''} | {r['rejoined']}/{r['rejoins_tried']} | "
              f"{r['pois_not_visited']} | {r['maps_lost']} | {r['wall_s']} |", flush=True)
        if args.keep:
            print(f"run directory of mission {k}: {run_dir}", flush=True)
        else:
            subprocess.run(["rm", "-rf", run_dir], check=False)
        if args.json:  # after every mission: a long soak stopped early keeps its figures
            with open(args.json, "w") as f:
                json.dump(results, f, indent=1)
    detect = [d for r in results for d in r["detect_s"].values()]
    reform = [d for r in results for d in r["reform_s"].values()]
    completed = sum(r["completed"] for r in results)
    collisions = sum(r["collisions"] or 0 for r in results)
    print()
    print(f"missions completed: {completed} of {len(results)}"
          f" (crashed processes in {sum(bool(r['crashed']) for r in results)})")
    print(f"collisions: {collisions}"
          f"{' (report failed in ' + str(sum(r['collisions'] is None for r in results)) + ')' if any(r['collisions'] is None for r in results) else ''}")
    print(f"detection, wall s (median / max): {fmt_stats(detect)} over {len(detect)} losses"
          f" ({sum(d is None for d in detect)} undetected)")
    print(f"re-formation, simulated s (median / max): {fmt_stats(reform)}"
          f" ({sum(d is None for d in reform)} not re-formed)")
    print(f"rejoins: {sum(r['rejoined'] for r in results)} of {sum(r['rejoins_tried'] for r in results)}")
    print(f"data lost: {sum(r['pois_not_visited'] or 0 for r in results)} POIs not visited, "
          f"{sum(r['maps_lost'] or 0 for r in results)} explored maps not written")
    if args.check:
        ok = (completed == len(results) and collisions == 0 and None not in detect
              and all(r["collisions"] is not None for r in results))
        print("PASS" if ok else "FAIL")
        sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
