#!/usr/bin/env python3
"""Load of swarm-console on a large swarm (a command, not a test): starts the
swarm (deploy/launch_local.sh), the console with one page in headless
Chromium, and prints the console's CPU use (user + system time from
/proc/PID/stat over the wall time observed), the states the page merged per
second, and the page's drawing time per updated frame (map, deviation plot
and tables, performance.now() around each) and its frame interval.

  python3 tests/groundstation/console/measure_console_load.py --bin-dir build/bin \\
      --scenario config/scenarios/paper-25.yaml --agents 25 --duration 60 --domain-id 221

With --dispatch the swarm starts without a ground station and the mission is
planned by the console and dispatched from the page (DISPATCH + EXECUTE,
confirmed); --shots DIR keeps a screenshot of the page every --shot-period-s.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "integration"))
from swarm_testlib import REPO, env_with_local_dds, read_file, start_launcher, stop_group, wait_for
from page_probe import Page

# Wraps the page's drawing functions and counts merged states; the figures
# accumulate in window.loadProbe.
INSTRUMENT = """(() => {
  const p = window.loadProbe = { draw_ms: [], frame_ms: [], merges: 0, t0: performance.now() };
  const wrap = (f) => function (...a) { const t = performance.now(); const r = f(...a);
    p.pending = (p.pending || 0) + performance.now() - t; return r; };
  drawMap = wrap(drawMap); drawDeviation = wrap(drawDeviation); drawTables = wrap(drawTables);
  const m = merge; merge = function (msg) { p.merges++; return m(msg); };
  let last = null;
  const tick = (now) => {
    if (last !== null) p.frame_ms.push(now - last);
    last = now;
    if (p.pending !== undefined) { p.draw_ms.push(p.pending); p.pending = undefined; }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  return true; })()"""
COLLECT = """JSON.stringify({ draw_ms: loadProbe.draw_ms, frame_ms: loadProbe.frame_ms,
  merges: loadProbe.merges, elapsed_ms: performance.now() - loadProbe.t0,
  uavs: state ? state.uavs.length : 0 })"""


def cpu_s(pid):
    fields = read_file(f"/proc/{pid}/stat").rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def pct(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * len(v)))] if v else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", default=os.path.join(REPO, "build", "bin"))
    ap.add_argument("--scenario", default=os.path.join(REPO, "config", "scenarios", "paper-25.yaml"))
    ap.add_argument("--agents", type=int, default=25)
    ap.add_argument("--duration", type=float, default=60.0, help="simulated seconds")
    ap.add_argument("--domain-id", type=int, default=221)
    ap.add_argument("--screenshot", default=None, help="the page at the end")
    ap.add_argument("--dispatch", action="store_true",
                    help="plan and dispatch from the page (no ground station process)")
    ap.add_argument("--shots", default=None, help="folder for screenshots during the run")
    ap.add_argument("--shot-period-s", type=float, default=30.0)
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="console-load-")
    port_file = os.path.join(work, "port")
    launcher = start_launcher(args.bin_dir, args.scenario, os.path.join(work, "run"),
                              args.domain_id, agents=args.agents,
                              extra=("--duration", str(args.duration)) +
                              (("--no-groundstation",) if args.dispatch else ()))
    world = os.path.join(REPO, "config", "worlds", "paper_forest.yaml")
    plan_args = (["--scenario", args.scenario, "--agents", str(args.agents)] if args.dispatch
                 else [])
    console = subprocess.Popen(
        [os.path.join(args.bin_dir, "swarm-console"), "--port", "0", "--port-file", port_file,
         "--domain-id", str(args.domain_id), "--world", world, *plan_args],
        env=env_with_local_dds(), stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    page = None
    try:
        wait_for(lambda: os.path.exists(port_file) and read_file(port_file).strip(), 30,
                 what="the console's port file")
        page = Page(60)
        page.open(f"http://127.0.0.1:{int(read_file(port_file))}/")
        wait_for(lambda: (page.shown() or {}).get("connection") == "live", 60, what="the stream")
        if args.dispatch:
            wait_for(lambda: (page.shown() or {}).get("plan", {}).get("version", 0) >= 1, 120,
                     what="the plan on the page")
            wait_for(lambda: len((page.shown() or {}).get("rows", [])) == args.agents, 300,
                     period_s=1.0, what=f"{args.agents} agents waiting")
            page.evaluate('window.confirm = () => true; document.getElementById("dispatch").click()')
        wait_for(lambda: len((page.shown() or {}).get("rows", [])) == args.agents, 300,
                 period_s=1.0, what=f"{args.agents} UAVs on the page")
        page.evaluate(INSTRUMENT)
        c0, w0 = cpu_s(console.pid), time.monotonic()
        next_shot = w0
        if args.shots:
            os.makedirs(args.shots, exist_ok=True)
        while launcher.poll() is None:
            time.sleep(1.0)
            c1, w1 = cpu_s(console.pid), time.monotonic()
            if args.shots and w1 >= next_shot:
                clock = (page.shown() or {}).get("clock", "").replace(" ", "")
                page.screenshot(os.path.join(args.shots, f"console-{int(w1 - w0):04d}s-{clock}.png"))
                next_shot += args.shot_period_s
        if args.screenshot:
            page.screenshot(args.screenshot)
        figures = json.loads(page.evaluate(COLLECT))
    finally:
        if page:
            page.close()
        if console.poll() is None:
            console.terminate()
            console.wait(timeout=20)
        if launcher.poll() is None:
            stop_group(launcher)
    wall = w1 - w0
    d, f = figures["draw_ms"], figures["frame_ms"]
    print(f"UAVs on the page: {figures['uavs']}")
    print(f"console CPU: {100.0 * (c1 - c0) / wall:.1f} % of one core over {wall:.0f} s wall")
    print(f"states merged by the page: {1000.0 * figures['merges'] / figures['elapsed_ms']:.2f} per s")
    print(f"drawing per updated frame: median {pct(d, 0.5):.2f} ms, p95 {pct(d, 0.95):.2f} ms, "
          f"max {max(d):.2f} ms ({len(d)} frames)")
    print(f"frame interval: median {pct(f, 0.5):.1f} ms, p95 {pct(f, 0.95):.1f} ms, "
          f"max {max(f):.1f} ms ({len(f)} frames)")


if __name__ == "__main__":
    main()
