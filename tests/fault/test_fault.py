#!/usr/bin/env python3
"""Fault injection: one mission of tests/fault/data/fault_short.yaml
with a fault at a seeded random moment of the route, then checks from the
run's logs and ground truth that the swarm has no single point of failure.

Cases (--case):
  kill_member   SIGKILL one random non-central agent
  kill_central  SIGKILL the central UAV (1)
  kill_two      SIGKILL two random non-central agents at once
  kill_long_wait  kill_member with simworld waiting 3 s for the dead agent,
                longer than the agents' 2 s input timeout (fault_long_wait.yaml):
                the clock keep-alive keeps the survivors out of FAILSAFE
  freeze        SIGSTOP one random non-central agent for a few seconds, then
                SIGCONT: it is lost, and once continued it must not fly on
                stale state: it reports it was dropped, stands by, is
                readmitted by simworld once its body is down and rejoins
                its slot (never FAILSAFE)
  restart_agent SIGKILL one random non-central agent, start the same agent
                command line again after a seeded delay: the new process
                takes the mission as a late joiner, is readmitted and
                rejoins its slot
  realtime_central  real-time clock (no lockstep view): SIGKILL the central
                UAV; every survivor declares it lost from heartbeat age, DDS
                liveliness or deadline within REALTIME_DETECT_MAX_S and elects
                the same successor; the run is then stopped (real-time flight
                on a loaded 2-core machine is not what this checks)
  gs_restart    SIGKILL the ground station after EXECUTE, start a new one a
                moment later: the swarm completes without it, and the new
                one finds the mission flying, does not send EXECUTE again,
                follows it to the end and reports it completed

Each run asserts: the ground station reports the mission completed; every
survivor lands; zero collisions (simworld's events, UAV-UAV included, so
also with the failed UAV's body) and a minimum distance between survivors
and failed UAVs above two radii; simworld declares each victim failed within
DETECT_WALL_MAX_S of the fault; every survivor drops it at the same tick,
within DETECT_SIM_MAX_S of simulated time; after a central loss every
survivor elects the same new central (lowest id among the equal corners) at
that tick and its heartbeat carries the role to the ground station; the
survivors' global reference continues without a jump; the formation over
the survivors re-forms (formation deviation below REFORM_DEV_M for
REFORM_HOLD_S) within REFORM_MAX_S and stays within MAX_DEV_AFTER_M. The measured figures are printed
as one JSON line (FAULT_RESULT ...)."""
import argparse
import csv
import json
import math
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "integration"))
from swarm_testlib import (REPO, agents_by_id, log_time, monitor_snapshot, read_file,  # noqa: E402
                           read_pids, start_launcher, stop_group, wait_for)

SCENARIO = os.path.join(REPO, "tests", "fault", "data", "fault_short.yaml")
LONG_WAIT_SCENARIO = os.path.join(REPO, "tests", "fault", "data", "fault_long_wait.yaml")
LONG_WAIT_ANSWER_TIMEOUT_S = 3.0  # simworld.lockstep.answer_timeout_s there
AGENTS = 5
CENTRAL = 1
UAV_RADIUS_M = 0.3
# s wall from the fault to simworld's failure declaration: the 1 s DDS
# liveliness lease of the heartbeat (the 0.5 s answer timeout runs within
# it) plus scheduling on a loaded 2-core machine.
DETECT_WALL_MAX_S = 1.5
# s simulated from simworld's declaration to every survivor's drop: the
# next tick (lockstep: the clock does not advance while simworld waits).
DETECT_SIM_MAX_S = 0.011
REFORM_DEV_M = 0.3     # m, formation deviation of a re-formed swarm ...
REFORM_HOLD_S = 2.0    # s simulated ... held this long
REFORM_MAX_S = 8.0     # s simulated from the loss
# Rejoin (freeze, restart_agent): the rejoiner's formation deviation against
# the central (DESIGN.md) is under REJOIN_DEV_M for REFORM_HOLD_S within
# REJOIN_MAX_S of its readmission: a climb of about 2-3 s, then the planner
# closes on the moving slot at up to its 3 m/s limit against the slot's
# 2 m/s (up to ~15 m behind: ~15 s), plus settling.
REJOIN_DEV_M = 0.5
REJOIN_MAX_S = 25.0
# restart_agent paces lockstep at real time (simworld --max-rtf): a restart
# is a wall-time event (the new process starts and plans the mission: ~0.7 s
# CPU, several s wall on a loaded 2-core machine), and unpaced lockstep
# running at ~4x real time would let the swarm fly 30 s or more of its
# 60 s route meanwhile, as a real swarm does not. Pacing changes when ticks
# are published, not what is simulated.
RESTART_MAX_RTF = 1.0
# gs_restart paces lockstep too, for the same reason: the new ground station
# starts, plans and discovers the agents in wall seconds, and unpaced it
# could come back after the last landing. Twice real time leaves the 68 s
# route 34 s of wall time against the at most 3 s down plus its start-up.
GS_RESTART_MAX_RTF = 2.0
# m: largest formation deviation of the survivors after a loss. A survivor
# whose slot path crosses the failed UAV's body detours around it by up to
# the planner's avoidance distance D_r (1.5 m, config/planner); the planner
# also lags its slot at the route's last turn (0.6 m without any fault here).
MAX_DEV_AFTER_M = 2.0
RUN_TIMEOUT_S = 150    # s wall for the whole mission
# s wall, real time: agent.membership.lost_after_s and the heartbeat
# deadline/liveliness lease are 1 s; the kill can come up to one heartbeat
# period (0.2 s) after the last heartbeat.
REALTIME_DETECT_MAX_S = 1.3
# The global reference is continuous: between two ticks it moves at most
# the cruise speed (2 m/s) times dt (0.01 s) with a margin.
MAX_REFERENCE_STEP_M = 0.05


def parse_args():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, required=True)
    ap.add_argument("--case", required=True,
                    choices=["kill_member", "kill_central", "kill_two", "kill_long_wait", "freeze",
                             "restart_agent", "gs_restart", "realtime_central"])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--keep", action="store_true", help="keep the run directory")
    args = ap.parse_args()
    assert 190 <= args.domain_id <= 199, "tests/fault owns DDS domains 190-199"
    return args


def read_rows(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines))


def log_lines(run_dir, name):
    return read_file(os.path.join(run_dir, f"{name}.log")).splitlines()


def check_gs_restart(args, run_dir, report, restarted_gs, wall_s):
    """The swarm finished without its ground station; the restarted one
    followed the flying mission without a second EXECUTE."""
    assert restarted_gs.returncode == 0, f"restarted ground station exited {restarted_gs.returncode}"
    log = read_file(os.path.join(run_dir, "groundstation-restarted.log"))
    assert "is already flying" in log, log[-2000:]
    assert "EXECUTE sent" not in log, "the restarted ground station sent EXECUTE again"
    assert "restarted during the mission" in report, report
    for i in range(1, AGENTS + 1):
        assert re.search(rf"\| {i} \| (central|member) \| LANDED \|", report), (i, report)
    # Exactly one EXECUTE reached the agents (the first ground station's).
    for i in range(1, AGENTS + 1):
        agent_log = read_file(os.path.join(run_dir, f"agent-{i}.log"))
        assert agent_log.count("-> TAKEOFF") == 1, f"agent {i} took off {agent_log.count('-> TAKEOFF')} times"
    metrics = json.loads(subprocess.run(
        [os.path.join(args.bin_dir, "swarm-report"), run_dir, "--config", SCENARIO, "--json"],
        capture_output=True, text=True, timeout=60, check=True).stdout)
    assert metrics["collisions"] == 0, metrics
    reached = len(re.findall(r"POI \d+ .*reached", log))
    result = {"case": args.case, "seed": args.seed, "completed": True, "collisions": 0,
              "wall_s": round(wall_s, 1), "pois_seen_after_restart": reached}
    print("FAULT_RESULT " + json.dumps(result))
    if not args.keep:
        subprocess.run(["rm", "-rf", run_dir], check=False)
    print("PASS")


def realtime_central(args, run_dir, survivors, delay_s):
    launcher = start_launcher(args.bin_dir, SCENARIO, run_dir, args.domain_id, AGENTS, extra=("--mode", "realtime"))
    try:
        wait_for(lambda: "-> EXECUTING" in read_file(os.path.join(run_dir, "agent-1.log")), 90, what="EXECUTING")
        time.sleep(delay_s)
        fault_wall = time.time()
        os.kill(read_pids(run_dir)[f"agent-{CENTRAL}"], signal.SIGKILL)
        successor = min(survivors)

        def all_elected():
            return all("central UAV is now" in read_file(os.path.join(run_dir, f"agent-{i}.log")) for i in survivors)
        wait_for(all_elected, 10, what="every survivor's election")
    finally:
        stop_group(launcher, signal.SIGTERM, timeout_s=40)
        launcher.stdout.read()
    detect = {}
    for i in survivors:
        lines = log_lines(run_dir, f"agent-{i}")
        lost = next(l for l in lines if f"peer {CENTRAL} lost" in l)
        elected = next(l for l in lines if "central UAV is now" in l)
        assert f"central UAV is now {successor} (was {CENTRAL})" in elected, elected
        detect[i] = round(log_time(lost) - fault_wall, 3)
        assert detect[i] <= REALTIME_DETECT_MAX_S, (i, detect[i], lost)
    gs = read_file(os.path.join(run_dir, "groundstation.log"))
    assert f"agent {successor} reports the central role" in gs, "ground station did not see the new central"
    print("FAULT_RESULT " + json.dumps({"case": args.case, "seed": args.seed, "victims": [CENTRAL],
                                        "detect_wall_s": detect, "central_after": successor}))
    if not args.keep:
        subprocess.run(["rm", "-rf", run_dir], check=False)
    print("PASS")


def first_tick(lines, text, word):
    """The tick of the first log line containing `text`, from its "tick N: <word>"; None if absent."""
    line = next((x for x in lines if text in x), None)
    return int(re.search(rf"tick (\d+): {word}", line).group(1)) if line else None


def main():
    global SCENARIO
    args = parse_args()
    detect_max_s = DETECT_WALL_MAX_S
    if args.case == "kill_long_wait":
        SCENARIO = LONG_WAIT_SCENARIO
        # The liveliness rule waits answer_timeout_s since the last answer.
        detect_max_s = LONG_WAIT_ANSWER_TIMEOUT_S + (DETECT_WALL_MAX_S - 1.0)
    rng = random.Random(args.seed)
    members = [i for i in range(1, AGENTS + 1) if i != CENTRAL]
    if args.case in ("kill_member", "kill_long_wait", "freeze", "restart_agent"):
        victims = [rng.choice(members)]
    elif args.case in ("kill_central", "realtime_central"):
        victims = [CENTRAL]
    elif args.case == "gs_restart":
        victims = []
    else:
        victims = sorted(rng.sample(members, 2))
    delay_s = rng.uniform(0.5, 5.0)      # s wall after EXECUTING begins
    freeze_s = rng.uniform(2.5, 4.0)     # s wall, freeze only
    gs_down_s = rng.uniform(0.5, 3.0)    # s wall without a ground station, gs_restart only
    restart_s = rng.uniform(0.5, 3.0)    # s wall from the kill to the restart, restart_agent only
    rejoins = args.case in ("freeze", "restart_agent")
    survivors = [i for i in range(1, AGENTS + 1) if i not in victims]
    print(f"case {args.case} seed {args.seed}: victims {victims}, fault {delay_s:.2f} s into the route"
          + (f", frozen {freeze_s:.2f} s" if args.case == "freeze" else "")
          + (f", restarted after {restart_s:.2f} s" if args.case == "restart_agent" else ""))

    run_dir = tempfile.mkdtemp(prefix=f"swarm-fault-{args.case}-")
    started = time.monotonic()
    if args.case == "realtime_central":
        realtime_central(args, run_dir, survivors, delay_s)
        return
    extra = (("--max-rtf", str(RESTART_MAX_RTF)) if args.case == "restart_agent" else
             ("--max-rtf", str(GS_RESTART_MAX_RTF)) if args.case == "gs_restart" else ())
    launcher = start_launcher(args.bin_dir, SCENARIO, run_dir, args.domain_id, AGENTS, extra)
    output = ""
    restarted_gs = None
    restarted_agent = None
    try:
        wait_for(lambda: "-> EXECUTING" in read_file(os.path.join(run_dir, "agent-1.log")), 90,
                 what="EXECUTING")
        time.sleep(delay_s)
        pids = read_pids(run_dir)
        sig = signal.SIGSTOP if args.case == "freeze" else signal.SIGKILL
        fault_wall = time.time()
        for v in victims:
            os.kill(pids[f"agent-{v}"], sig)
        if args.case == "gs_restart":
            os.kill(pids["groundstation"], signal.SIGKILL)
            time.sleep(gs_down_s)
            # The same command line as the launcher's, with a log of its own.
            with open(os.path.join(run_dir, "groundstation-restarted.log"), "w") as log:
                restarted_gs = subprocess.Popen(
                    [os.path.join(args.bin_dir, "groundstation"), "--config", SCENARIO, "--agents", str(AGENTS),
                     "--domain-id", str(args.domain_id), "--report", os.path.join(run_dir, "report.md")],
                    stdout=log, stderr=subprocess.STDOUT)
        if args.case == "freeze":
            time.sleep(freeze_s)
            os.kill(pids[f"agent-{victims[0]}"], signal.SIGCONT)
        if args.case == "restart_agent":
            time.sleep(restart_s)
            v = victims[0]
            # The launcher's agent command line (deploy/launch_local.sh), with
            # files of its own so that the first process's stay readable.
            with open(os.path.join(run_dir, f"agent-{v}-restarted.log"), "w") as log:
                restarted_agent = subprocess.Popen(
                    [os.path.join(args.bin_dir, "agent"), "--id", str(v), "--mode", "lockstep",
                     "--config", SCENARIO, "--agents", str(AGENTS), "--domain-id", str(args.domain_id),
                     "--log-level", "info",
                     "--reference-log", os.path.join(run_dir, f"reference-{v}-restarted.csv"),
                     "--planner-log", os.path.join(run_dir, f"planner-{v}-restarted.csv"),
                     "--explored-map", os.path.join(run_dir, f"explored-{v}-restarted.bt")],
                    stdout=log, stderr=subprocess.STDOUT)
        if args.case == "kill_central":
            # swarm-monitor, a passive observer, sees the new central's role.
            successor = min(survivors)
            wait_for(lambda: "central UAV is now" in read_file(os.path.join(run_dir, f"agent-{successor}.log")),
                     20, what="the election")
            monitor = agents_by_id(monitor_snapshot(args.bin_dir, args.domain_id, window_s=1.0))
            print("monitor after the kill:", {i: (a["status"], a["role"], a["state"]) for i, a in monitor.items()})
        launcher.wait(timeout=max(10.0, RUN_TIMEOUT_S - (time.monotonic() - started)))
        if restarted_gs:
            restarted_gs.wait(timeout=30)
        if restarted_agent:
            restarted_agent.wait(timeout=30)
    finally:
        if launcher.poll() is None:
            stop_group(launcher, signal.SIGTERM, timeout_s=30)
        for p in (restarted_gs, restarted_agent):
            if p and p.poll() is None:
                p.kill()
                p.wait()
        output = launcher.stdout.read()
    wall_s = time.monotonic() - started
    print(output[-2500:])

    # 1. The mission completed without the victims; every survivor landed.
    report = read_file(os.path.join(run_dir, "report.md"))
    assert "outcome: completed" in report, report
    for i in survivors:
        log = read_file(os.path.join(run_dir, f"agent-{i}.log"))
        assert "-> LANDED" in log, f"survivor {i} did not land"
        # Nobody took simworld's wait for a dead agent for a lost simulator.
        assert "-> FAILSAFE" not in log, f"survivor {i} went FAILSAFE"
    for name in ["simworld"] + [f"agent-{i}" for i in survivors]:
        assert re.search(rf"{name} \(pid \d+\) exited with code 0", output), f"{name} did not exit 0"
    if args.case == "gs_restart":
        check_gs_restart(args, run_dir, report, restarted_gs, wall_s)
        return
    assert re.search(r"groundstation \(pid \d+\) exited with code 0", output), "groundstation did not exit 0"

    # 2. Detection: simworld's declaration (wall) and every survivor's view (sim tick).
    sim_lines = log_lines(run_dir, "simworld")
    if args.case == "restart_agent":
        m = re.search(r"([0-9.]+) s simulated in ([0-9.]+) s wall", "\n".join(sim_lines))
        assert m, "simworld printed no run summary"
        assert float(m.group(1)) <= RESTART_MAX_RTF * float(m.group(2)) * 1.01, \
            f"lockstep ran faster than --max-rtf {RESTART_MAX_RTF}: {m.group(0)}"
    declared = {}
    for v in victims:
        line = next((l for l in sim_lines if f"agent {v} declared failed" in l), None)
        assert line, f"simworld never declared agent {v} failed"
        declared[v] = (log_time(line) - fault_wall,
                       float(re.search(r"declared failed at t=([0-9.]+) s", line).group(1)))
        assert declared[v][0] <= detect_max_s, (v, declared[v], line)
    lost_tick = {}
    for i in survivors:
        for v in victims:
            line = next((l for l in log_lines(run_dir, f"agent-{i}") if f"peer {v} lost" in l), None)
            assert line, f"survivor {i} never dropped {v}"
            m = re.search(r"t=([0-9.]+) s tick (\d+): peer", line)
            t_lost, tick = float(m.group(1)), int(m.group(2))
            assert 0.0 <= t_lost - declared[v][1] <= DETECT_SIM_MAX_S, (i, v, t_lost, declared[v])
            lost_tick.setdefault(v, set()).add(tick)
    for v, ticks in lost_tick.items():
        assert len(ticks) == 1, f"survivors dropped {v} at different ticks: {ticks} (view not deterministic)"

    # 3. Central: the same successor everywhere, at the loss tick; the ground
    # station sees the role.
    central = CENTRAL
    if CENTRAL in victims:
        central = min(survivors)  # equal corner capabilities: lowest id
        for i in survivors:
            line = next((l for l in log_lines(run_dir, f"agent-{i}") if "central UAV is now" in l), None)
            assert line and f"central UAV is now {central} (was {CENTRAL})" in line, (i, line)
            assert int(re.search(r"tick (\d+):", line).group(1)) in lost_tick[CENTRAL], line
        for i in survivors:
            assert monitor[i]["status"] == "live", monitor[i]
            assert monitor[i]["role"] == ("central" if i == central else "member"), monitor[i]
            assert monitor[i]["state"] in ("EXECUTING", "RETURN_HOME", "LANDING", "LANDED"), monitor[i]
        assert CENTRAL not in monitor or monitor[CENTRAL]["status"] == "lost", monitor[CENTRAL]
        gs = read_file(os.path.join(run_dir, "groundstation.log"))
        assert f"agent {central} reports the central role" in gs, "ground station did not see the new central"
        assert re.search(rf"\| {central} \| central \|", report), report

    # 4. Rejoin: the continued (freeze) or restarted agent is readmitted by
    # simworld, every agent sees it at the same tick, it lands and exits 0.
    rejoin = None
    if rejoins:
        v = victims[0]
        rejoiner_log = f"agent-{v}-restarted" if args.case == "restart_agent" else f"agent-{v}"
        log = read_file(os.path.join(run_dir, f"{rejoiner_log}.log"))
        if args.case == "freeze":
            assert "dropped this agent from the swarm" in log, "continued agent acted on stale state"
            assert "standing by to rejoin" in log, "continued agent did not stand by"
        else:
            assert restarted_agent.returncode == 0, f"restarted agent exited {restarted_agent.returncode}"
        assert "-> FAILSAFE" not in log, "the rejoiner went FAILSAFE"
        assert "-> LANDED" in log, "the rejoiner did not land"
        line = next((l for l in sim_lines if f"agent {v} readmitted" in l), None)
        assert line, f"simworld never readmitted agent {v}"
        m = re.search(r"readmitted at t=([0-9.]+) s tick (\d+)", line)
        readmit_t, readmit_tick = float(m.group(1)), int(m.group(2))
        assert readmit_t > declared[v][1], (readmit_t, declared[v])
        seen = {}
        for i in survivors:
            seen[i] = first_tick(log_lines(run_dir, f"agent-{i}"), f"peer {v} rejoined", "peer")
            assert seen[i] is not None, f"agent {i} never saw {v} rejoin"
        seen[v] = first_tick(log.splitlines(), "simworld readmitted this agent", "simworld")
        assert seen[v] is not None, "the rejoiner never saw its readmission"
        assert set(seen.values()) == {readmit_tick}, f"rejoin seen at different ticks: {seen}"
        assert re.search(r"-> TAKEOFF.*EXECUTE", log.split("simworld readmitted this agent")[1]), \
            "the rejoiner did not take off after its readmission"
        if args.case == "freeze":
            assert re.search(rf"agent-{v} \(pid \d+\) exited with code 0", output), "the rejoiner did not exit 0"
        # Back into the formation term at the same tick on every agent (the
        # rule uses per-tick data only).
        back = {}
        for i in survivors:
            back[i] = first_tick(log_lines(run_dir, f"agent-{i}"), f"peer {v} is back in formation",
                                 "peer")
            assert back[i] is not None, f"agent {i} never took {v} back into the formation"
        back[v] = first_tick(log.splitlines(), "this UAV is back in formation", "this")
        assert back[v] is not None, "the rejoiner never found itself back in formation"
        assert len(set(back.values())) == 1, f"back in formation at different ticks: {back}"
        rejoin = {"victim": v, "log": rejoiner_log, "t": readmit_t, "tick": readmit_tick,
                  "formation_tick": back[v]}

    # 5. Safety from ground truth: no collision events; survivors never came
    # within two radii of each other or of a failed UAV's body.
    metrics = json.loads(subprocess.run(
        [os.path.join(args.bin_dir, "swarm-report"), run_dir, "--config", SCENARIO, "--json"],
        capture_output=True, text=True, timeout=60, check=True).stdout)
    assert metrics["collisions"] == 0, metrics
    states = read_rows(os.path.join(run_dir, "truth", "states.csv"))
    by_time = {}
    for r in states:
        by_time.setdefault(r["time"], {})[int(r["uav_id"])] = (float(r["px"]), float(r["py"]), float(r["pz"]))
    fault_sim = min(d[1] for d in declared.values())
    min_to_victim = math.inf
    for t, pos in by_time.items():
        if float(t) < fault_sim:
            continue
        for s in survivors:
            for v in victims:
                if s in pos and v in pos:
                    min_to_victim = min(min_to_victim, math.dist(pos[s], pos[v]))
    assert min_to_victim > 2 * UAV_RADIUS_M, f"a survivor came within {min_to_victim:.2f} m of a failed UAV"

    # 6. Global reference continuity and re-formation, from the reference logs.
    refs = {i: read_rows(os.path.join(run_dir, f"reference-{i}.csv")) for i in survivors}
    max_step = 0.0
    for i, rows in refs.items():
        prev = None
        for r in rows:
            if r["global_valid"] != "1":
                prev = None
                continue
            g = (float(r["global_x"]), float(r["global_y"]), float(r["global_z"]))
            if prev is not None:
                max_step = max(max_step, math.dist(g, prev))
            prev = g
    assert max_step <= MAX_REFERENCE_STEP_M, f"global reference jumped by {max_step:.3f} m"
    # Formation deviation (DESIGN.md) of the survivors against the current
    # central, per tick of the route after the loss.
    rows_at = {i: {r["time"]: r for r in rows if r["global_valid"] == "1"} for i, rows in refs.items()}
    times = sorted(set.intersection(*[set(m) for m in rows_at.values()]), key=float)
    after = [t for t in times if float(t) >= fault_sim]
    assert after, "no route left after the fault"
    dev = []
    for t in after:
        c = rows_at[central][t]
        pc = (float(c["est_x"]), float(c["est_y"]), float(c["est_z"]))
        gc = (float(c["global_x"]), float(c["global_y"]), float(c["global_z"]))
        worst = 0.0
        for i in survivors:
            if i == central:
                continue
            r = rows_at[i][t]
            p = (float(r["est_x"]), float(r["est_y"]), float(r["est_z"]))
            g = (float(r["global_x"]), float(r["global_y"]), float(r["global_z"]))
            worst = max(worst, abs(math.dist(p, pc) - math.dist(g, gc)))
        dev.append((float(t), worst))
    reform_at = None
    for k in range(len(dev)):
        hold = [w for t, w in dev[k:] if t <= dev[k][0] + REFORM_HOLD_S]
        if dev[-1][0] - dev[k][0] >= REFORM_HOLD_S and all(w <= REFORM_DEV_M for w in hold):
            reform_at = dev[k][0]
            break
    assert reform_at is not None, f"formation never re-formed (last deviation {dev[-1][1]:.2f} m)"
    reform_s = max(0.0, reform_at - fault_sim)
    assert reform_s <= REFORM_MAX_S, f"re-formation took {reform_s:.2f} s"
    max_dev = max(w for _, w in dev)
    assert max_dev <= MAX_DEV_AFTER_M, f"formation deviation reached {max_dev:.2f} m after the loss"

    # 7. The rejoiner back in its slot: its formation deviation against the
    # central under REJOIN_DEV_M for REFORM_HOLD_S within REJOIN_MAX_S.
    back_in_slot_s = None
    if rejoin:
        ref_file = ("reference-{}-restarted.csv" if args.case == "restart_agent" else "reference-{}.csv")
        rows_v = {r["time"]: r for r in read_rows(os.path.join(run_dir, ref_file.format(rejoin["victim"])))
                  if r["global_valid"] == "1"}
        times_v = sorted((t for t in rows_v if t in rows_at[central] and float(t) >= rejoin["t"]), key=float)
        assert times_v, "no route left after the readmission"
        dev_v = []
        for t in times_v:
            c, r = rows_at[central][t], rows_v[t]
            pc = (float(c["est_x"]), float(c["est_y"]), float(c["est_z"]))
            gc = (float(c["global_x"]), float(c["global_y"]), float(c["global_z"]))
            p = (float(r["est_x"]), float(r["est_y"]), float(r["est_z"]))
            g = (float(r["global_x"]), float(r["global_y"]), float(r["global_z"]))
            dev_v.append((float(t), abs(math.dist(p, pc) - math.dist(g, gc))))
        for k in range(len(dev_v)):
            hold = [w for t, w in dev_v[k:] if t <= dev_v[k][0] + REFORM_HOLD_S]
            if dev_v[-1][0] - dev_v[k][0] >= REFORM_HOLD_S and all(w <= REJOIN_DEV_M for w in hold):
                back_in_slot_s = dev_v[k][0] - rejoin["t"]
                break
        assert back_in_slot_s is not None, \
            f"the rejoiner never got back in its slot (last deviation {dev_v[-1][1]:.2f} m)"
        assert back_in_slot_s <= REJOIN_MAX_S, f"the rejoiner took {back_in_slot_s:.2f} s to its slot"

    result = {
        "case": args.case, "seed": args.seed, "victims": victims, "completed": True,
        "collisions": metrics["collisions"], "wall_s": round(wall_s, 1),
        "detect_wall_s": {v: round(d[0], 3) for v, d in declared.items()},
        "detect_sim_s": {v: round(d[1], 3) for v, d in declared.items()},
        "reform_s": round(reform_s, 2),
        "max_formation_dev_after_m": round(max_dev, 3),
        "min_dist_to_failed_m": round(min_to_victim, 2),
        "max_reference_step_m": round(max_step, 4), "central_after": central,
    }
    if rejoin:
        result.update({"readmit_tick": rejoin["tick"], "readmit_t_s": rejoin["t"],
                       "readmit_after_fault_sim_s": round(rejoin["t"] - declared[rejoin["victim"]][1], 2),
                       "back_in_slot_s": round(back_in_slot_s, 2)})
    print("FAULT_RESULT " + json.dumps(result))
    if not args.keep:
        subprocess.run(["rm", "-rf", run_dir], check=False)
    else:
        print("run directory:", run_dir)
    print("PASS")


if __name__ == "__main__":
    main()
