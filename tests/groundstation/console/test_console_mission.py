#!/usr/bin/env python3
"""swarm-console on a real swarm, driven over HTTP and in headless Chromium.

The swarm runs without a ground station (launch_local.sh --no-groundstation)
beside five trunks, sharing its maps; the console, with an access token, the
scenario and its world file, plans its POI file and the operator's edits and
dispatches the mission. Checked:
- off loopback without a token the console refuses to start; with one,
  a request without it gets 401;
- /api requests without the token get 401, with a wrong one 403;
- the page shows the plan of the scenario's POI file; a POI moved in the
  page's table is replanned (a new plan version with the POI where it was
  put), an edit whose window closes before it opens is refused with the
  reason and the plan stays;
- DISPATCH + EXECUTE on the page (confirmed) flies the plan: every UAV
  EXECUTING mission 7 with position, heading, heartbeat age and link (rate,
  loss from sequence gaps), the
  mission's home and tour (with POI 2 where the page put it), the swarm
  at POI 1 within its window; the page, rendered by Chromium, has one row per
  UAV, a formation-deviation series per member and the prize collected (a screenshot is kept);
- the page's explored layer (the agents' map updates), labelled apart from
  the world file's: it appeared and grew during the flight, holds as many
  columns as the server counts, every column lies within
  EXPLORED_TOLERANCE_M of a world-file trunk's surface, and its toggle
  hides and shows it;
- a malformed or unconfirmed command is refused with its reason;
- a confirmed RETURN_HOME from the console brings the swarm home: every
  agent logs RETURN_HOME -> LANDING -> LANDED, the dispatched mission
  completes and in simworld's truth log every UAV ends landed at home in
  formation (the central UAV at home, each member at its formation distance
  from it, within LAND_RADIUS_M);
- the dispatch wrote the ground station's mission report (report.md in the
  run directory the console was given): completed, POI 1 in its window,
  prize 10."""
import argparse
import csv
import json
import math
import os
import re
import secrets
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "integration"))
from swarm_testlib import REPO, env_with_local_dds, read_file, start_launcher, stop_group, wait_for
from page_probe import Page

SCENARIO = os.path.join(HERE, "data", "console_mission.yaml")
WORLD = os.path.join(HERE, "data", "console_world.yaml")  # the scenario's world
MISSION_ID = 7  # console_mission.yaml
# m: where the page moves POI 2 (console_pois.csv has it at (-6, 6)).
MOVED_POI2_XY = (-8.0, 4.0)
AGENTS = 5
# m: a UAV sent home lands at its formation slot around home; the landing
# holds it well inside this (horizontal distance, truth log).
LAND_RADIUS_M = 1.0
# s for headless Chromium to start, load the page and show the swarm.
PAGE_TIMEOUT_S = 60
# m: how far the centre of a drawn explored column may lie from the surface
# of a world-file trunk. A column (0.4 m, the agents' explored-map leaf) is
# drawn for any occupied 0.1 m voxel in it, so its centre lies up to half
# its diagonal (0.28 m) from that voxel; the voxel's centre up to half a
# voxel diagonal (0.07 m) from the surface it was hit on; and the live map
# holds an occupied leaf up to one leaf (0.4 m) beside the one the
# surface is in (docs/architecture.md, the live map against the post-run
# merge: the local map's occlusion padding). 0.28 + 0.07 + 0.4 = 0.75 m.
EXPLORED_TOLERANCE_M = 0.75


def http(url, token=None, body=None):
    """(status, parsed JSON body) of one request."""
    req = urllib.request.Request(url, data=None if body is None else body.encode(),
                                 method="GET" if body is None else "POST")
    if token:
        req.add_header("Authorization", "Bearer " + token)
    if body is not None:
        req.add_header("Content-Type", "application/json")
    try:
        with urllib.request.urlopen(req, timeout=20) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


def world_cylinders(path):
    """[(x, y, radius), ...] of a world file (the format world_spec.hpp reads)."""
    return [tuple(float(v) for v in m.groups()) for m in re.finditer(
        r"\{x: ([-\d.e]+), y: ([-\d.e]+), radius: ([-\d.e]+)", read_file(path))]


def final_states(run_dir):
    """uav id -> its last row of simworld's truth log."""
    last = {}
    with open(os.path.join(run_dir, "truth", "states.csv")) as f:
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            last[int(row["uav_id"])] = row
    return last


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=176)
    ap.add_argument("--out-dir", default=None, help="where the screenshot is kept")
    args = ap.parse_args()
    console_bin = os.path.join(args.bin_dir, "swarm-console")
    work = tempfile.mkdtemp(prefix="swarm-console-")
    out_dir = args.out_dir or work
    os.makedirs(out_dir, exist_ok=True)
    token = secrets.token_urlsafe(24)
    token_file = os.path.join(work, "token")
    with open(token_file, "w") as f:
        f.write(token + "\n")

    # Off loopback without a token: refused before anything listens.
    refused = subprocess.run([console_bin, "--bind", "0.0.0.0", "--port", "0", "--domain-id",
                              str(args.domain_id), "--duration", "1"],
                             env=env_with_local_dds(), capture_output=True, text=True, timeout=30)
    assert refused.returncode == 2 and "access_token" in refused.stderr, refused
    # Off loopback with the token: it listens, and a request without the
    # token is refused (the request itself goes to 127.0.0.1: nothing is
    # sent to any other address).
    off_port_file = os.path.join(work, "port-off-loopback")
    off = subprocess.Popen([console_bin, "--bind", "0.0.0.0", "--port", "0", "--port-file",
                            off_port_file, "--token-file", token_file, "--domain-id",
                            str(args.domain_id), "--duration", "5"],
                           env=env_with_local_dds(), stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        wait_for(lambda: os.path.exists(off_port_file) and read_file(off_port_file).strip(), 10,
                 what="the off-loopback console's port file")
        off_base = f"http://127.0.0.1:{int(read_file(off_port_file))}"
        assert http(off_base + "/api/state")[0] == 401
        assert http(off_base + "/api/state", token="x" * len(token))[0] == 403
    finally:
        stop_group(off)

    run_dir = os.path.join(work, "run")
    port_file = os.path.join(work, "port")
    launcher = start_launcher(args.bin_dir, SCENARIO, run_dir, args.domain_id, agents=AGENTS,
                              extra=("--no-groundstation",))
    console = subprocess.Popen(
        [console_bin, "--port", "0", "--port-file", port_file, "--token-file", token_file,
         "--domain-id", str(args.domain_id), "--scenario", SCENARIO, "--agents", str(AGENTS),
         "--run-dir", run_dir, "--world", WORLD],
        env=env_with_local_dds(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        start_new_session=True)
    try:
        wait_for(lambda: os.path.exists(port_file) and read_file(port_file).strip(), 30,
                 what="the console's port file")
        base = f"http://127.0.0.1:{int(read_file(port_file))}"

        # The token rule on every /api request.
        assert http(base + "/api/state")[0] == 401
        assert http(base + "/api/state", token="x" * len(token))[0] == 403
        # 503 until the first push (push_period_s after the start), then 200.
        wait_for(lambda: http(base + "/api/state?token=" + token)[0] == 200, 10,
                 what="the first state")
        status, body = http(base + "/api/command",
                            body=json.dumps({"command": "LAND", "mission_id": MISSION_ID,
                                             "confirm": True}))
        assert status == 401, (status, body)

        # The plan of the scenario's POI file, made at the console's start.
        status, first = http(base + "/api/plan", token=token)
        assert status == 200 and first["version"] == 1, (status, first)
        assert sorted(first["plan"]["tour"]) == [1, 2] and first["plan"]["optimal"], first["plan"]

        # Columns of the page's explored layer, sampled during the flight.
        explored_columns = []

        def sample_explored():
            e = (page.shown() or {}).get("explored")
            if e:
                explored_columns.append(e["columns"])

        def explored_grew():
            positive = [c for c in explored_columns if c > 0]
            return positive and max(positive) > positive[0]

        def executing():
            sample_explored()
            s = http(base + "/api/state", token=token)[1]
            uavs = s["uavs"]
            ok = (len(uavs) == AGENTS and s["mission"] is not None and
                  all(u["state"] == "EXECUTING" and u["position"] and
                      u["heading_rad"] is not None for u in uavs))
            return s if ok else None

        # The page in a real browser: edit, replan, dispatch; then one row
        # per UAV, all EXECUTING, the central one marked, the stream
        # connected, the mission's POIs.
        page = Page(PAGE_TIMEOUT_S)
        try:
            page.open(base + "/#token=" + token)
            wait_for(lambda: (page.shown() or {}).get("plan", {}).get("edit_rows") == 2,
                     PAGE_TIMEOUT_S, period_s=0.25, what="the page showing the plan")

            def edit(poi, column, value):
                page.evaluate(f"""(() => {{
                  const tr = document.querySelector('#edit-pois tr[data-poi="{poi}"]');
                  const i = tr.querySelectorAll("input")[{column}];
                  i.value = "{value}"; i.dispatchEvent(new Event("change")); }})()""")
            # Columns of the edit table's inputs: name, x, y, prize, opens, closes, sensors.
            edit(2, 1, MOVED_POI2_XY[0])
            wait_for(lambda: page.shown()["plan"]["version"] == 2, 30, period_s=0.25,
                     what="the plan after moving POI 2 in x")
            edit(2, 2, MOVED_POI2_XY[1])
            shown = wait_for(lambda: (lambda s: s if s["plan"]["version"] == 3 else None)(page.shown()),
                             30, period_s=0.25, what="the plan after moving POI 2 in y")
            print("page plan:", json.dumps(shown["plan"]))
            planned = http(base + "/api/plan", token=token)[1]
            poi2 = next(p for p in planned["pois"] if p["id"] == 2)
            assert poi2["position"][:2] == list(MOVED_POI2_XY), poi2
            assert [MOVED_POI2_XY[0], MOVED_POI2_XY[1], 2.0] in planned["plan"]["route"], planned["plan"]
            # Refused on the page with the reason; the plan stays.
            edit(2, 5, -1)
            shown = wait_for(lambda: (lambda s: s if "refused" in s["plan"]["result"] else None)(
                page.shown()), 30, period_s=0.25, what="the refused edit")
            assert "closes at -1 s, before it opens at 0 s" in shown["plan"]["result"], shown["plan"]
            assert shown["plan"]["version"] == 3 and shown["plan"]["edit_rows"] == 2, shown["plan"]
            assert http(base + "/api/plan", token=token)[1]["version"] == 3
            # Dispatch needs the confirmation and the plan the page shows.
            status, body = http(base + "/api/dispatch", token=token,
                                body=json.dumps({"plan_version": 2, "confirm": True}))
            assert status == 409 and "not the current plan 3" in body["error"], (status, body)
            page.evaluate('window.confirm = () => true; document.getElementById("dispatch").click()')
            state = wait_for(executing, 150, period_s=0.5,
                             what=f"{AGENTS} UAVs EXECUTING the dispatched mission")
            assert state["schema"] == "swarm-console/1"
            assert state["mission"]["mission_id"] == MISSION_ID
            tour_xy = [p[:2] for p in state["mission"]["tour"]]
            assert list(MOVED_POI2_XY) in tour_xy, tour_xy
            assert state["swarm"]["central_id"] == 1
            # The server's prizes come from the scenario's POI file only for
            # the POIs as the file has them: POI 2 was moved on the page.
            assert "POI 2 of mission 7 lies elsewhere" in (
                state["mission"]["prize"]["unknown_reason"] or ""), state["mission"]["prize"]
            assert len(state["formation_lines"]) == AGENTS - 1
            for u in state["uavs"]:
                assert u["heartbeat_age_s"] is not None and u["heartbeat_age_s"] < 2.0, u
                # The link: heartbeats in the window and their loss (a
                # fraction; loopback loses few if any).
                link = u["link"]
                assert link["heartbeats_received"] > 0 and link["heartbeat_rate_hz"] > 0, link
                assert link["heartbeat_loss"] is not None and 0 <= link["heartbeat_loss"] < 1, link
            print("state:", json.dumps(state["swarm"]), state["clock"])

            def poi1_reached():
                sample_explored()
                s = http(base + "/api/state", token=token)[1]
                p = next(p for p in s["mission"]["pois"] if p["id"] == 1)
                return p if p["status"] == "reached_in_window" else None
            print("POI 1:", json.dumps(wait_for(poi1_reached, 90, period_s=0.5,
                                                what="the swarm at POI 1 in its window")))

            def page_shows_swarm():
                shown = page.shown()
                ok = (shown and shown["connection"] == "live" and len(shown["rows"]) == AGENTS and
                      all(r["state"] == "EXECUTING" for r in shown["rows"]))
                return shown if ok else None
            shown = wait_for(page_shows_swarm, PAGE_TIMEOUT_S, period_s=0.25,
                             what="the page showing the swarm")
            print("page:", json.dumps(shown)[:1500])
            assert sorted(r["id"] for r in shown["rows"]) == list(range(1, AGENTS + 1))
            assert [r["id"] for r in shown["rows"] if "central" in r["cls"]] == [1]
            # The link column: status, heartbeat rate and the share lost.
            for r in shown["rows"]:
                assert re.fullmatch(r"live · \d+\.\d Hz · \d+\.\d % lost", r["cells"][3]), r
            assert shown["events"] > 0
            # The deviation plot holds a series per member (the central UAV has none).
            assert shown["deviation_series"] == AGENTS - 1, shown["deviation_series"]
            # The explored layer, apart from the world file's and labelled
            # as the swarm's: it appeared and grew during the flight (the
            # trunks beyond POI 1 come into view at the hover at the latest).
            wait_for(lambda: sample_explored() or explored_grew(), 30, period_s=0.25,
                     what=f"the explored layer growing (columns seen: {explored_columns})")
            print("explored columns during the flight:", explored_columns)
            shown = page.shown()
            e, w = shown["explored"], shown["world"]
            assert e["label"] == "explored by the swarm (agents' depth, live)", e
            assert w["label"] == "world file (simulation): console_world", w
            # The page's columns, built from the full state and the deltas,
            # are as many as the server counts.
            assert e["columns"] == e["count"] == e["drawn"] > 0, e
            # Every drawn column lies at a world-file trunk.
            leaf_m, cells = page.explored_cells()
            trunks = world_cylinders(WORLD)
            nearest = [min(math.hypot((c[0] + 0.5) * leaf_m - x, (c[1] + 0.5) * leaf_m - y) - r
                           for x, y, r in trunks) for c in cells]
            seen = {min(range(len(trunks)), key=lambda k: math.hypot(
                (c[0] + 0.5) * leaf_m - trunks[k][0], (c[1] + 0.5) * leaf_m - trunks[k][1]))
                for c in cells}
            print(f"explored: {len(cells)} columns of {leaf_m} m, farthest {max(nearest):.2f} m "
                  f"from a trunk's surface, trunks seen {sorted(seen)} of {len(trunks)}")
            assert max(nearest) <= EXPLORED_TOLERANCE_M, sorted(nearest)[-10:]
            # Each layer has its toggle.
            page.evaluate('document.getElementById("show-explored").click()')
            wait_for(lambda: page.shown()["explored"]["drawn"] == 0, 10, period_s=0.1,
                     what="the explored layer hidden")
            page.evaluate('document.getElementById("show-explored").click()')
            wait_for(lambda: page.shown()["explored"]["drawn"] > 0, 10, period_s=0.1,
                     what="the explored layer shown again")
            # POI 1 (prize 10) reached in its window on the dispatched mission
            # (the page may be a push behind the state read above).
            shown = wait_for(lambda: (lambda s: s if s["prize"] == "10" else None)(page.shown()),
                             10, period_s=0.25, what="the page showing prize 10")
            shot = os.path.join(out_dir, "console-dispatched.png")
            page.screenshot(shot)
        finally:
            page.close()
        assert os.path.getsize(shot) > 10000, "screenshot is (nearly) empty"
        print("screenshot:", shot)

        # Refused commands say why; nothing is sent.
        for bad, reason in [('{"command": "RETURN_HOME", "mission_id": 7}', "confirm"),
                            ('{"command": "RETURN_HOME", "mission_id": 8, "confirm": true}',
                             "not the observed"),
                            ("{broken", "not valid JSON")]:
            status, body = http(base + "/api/command", token=token, body=bad)
            assert status in (400, 409) and reason in body["error"], (bad, status, body)

        status, body = http(base + "/api/command", token=token,
                            body=json.dumps({"command": "RETURN_HOME", "mission_id": MISSION_ID,
                                             "confirm": True}))
        print("command:", status, body)
        assert status == 200 and body["ok"] and body["seq"] >= 1000, body
        code = launcher.wait(timeout=300)
        # The dispatch node in the console follows the mission to its end.
        final = wait_for(lambda: (lambda s: s if any("dispatch: mission 7 completed" in e["text"]
                                                     for e in s["events"]) else None)(
            http(base + "/api/state", token=token)[1]), 20, period_s=0.25,
            what="the dispatched mission completed")
    finally:
        # The console first: stop_group raises when the launcher hangs, and
        # the console must not outlive the test either way.
        if console.poll() is None:
            stop_group(console)
        if launcher.poll() is None:
            stop_group(launcher)
    print(launcher.stdout.read()[-1500:])
    print(console.stdout.read()[-1500:])
    assert code == 0, f"launcher exit code {code}"
    assert final["swarm"]["last_command"] == "RETURN_HOME", final["swarm"]
    texts = [e["text"] for e in final["events"]]
    assert any("RETURN_HOME from 127.0.0.1" in t for t in texts), texts[-20:]
    assert any("-> RETURN_HOME" in t for t in texts), texts[-20:]
    for i in range(1, AGENTS + 1):
        log = read_file(os.path.join(run_dir, f"agent-{i}.log"))
        for step in ("-> RETURN_HOME (RETURN_HOME command", "-> LANDING", "-> LANDED"):
            assert step in log, f"agent {i}: no '{step}'"
    # Home in formation: the central UAV lands at home, every member at its
    # formation distance from it (the formation turns with the way home, so
    # a member's slot is not where it took off).
    home = state["mission"]["home"]
    desired = {u["id"]: u["desired_distance_m"] for u in state["uavs"]}
    last = final_states(run_dir)
    assert sorted(last) == list(range(1, AGENTS + 1)), sorted(last)
    for uid in sorted(last):
        d = ((float(last[uid]["px"]) - home[0]) ** 2 + (float(last[uid]["py"]) - home[1]) ** 2) ** 0.5
        want = desired[uid] if desired[uid] is not None else 0.0
        print(f"UAV {uid}: landed {last[uid]['landed']}, {d:.2f} m from home (formation distance {want:.2f} m)")
        assert last[uid]["landed"] == "1" and abs(d - want) < LAND_RADIUS_M, (uid, d, want)
    # The ground station's report, written by the console's dispatch.
    report_file = os.path.join(run_dir, "report.md")
    assert any("report " + report_file in t for t in texts), texts[-5:]
    report = read_file(report_file)
    print(report[:1200])
    assert "# Mission 7 report" in report and "- outcome: completed" in report, report
    # POI 1's row: reached in its window; POI 2 not visited (sent home first).
    assert re.search(r"^\| 1 \| hover-point \| 10 \| .* \| yes \|", report, re.M), report
    assert re.search(r"^\| 2 \| corner \| 5 \| .* \| not visited \|", report, re.M), report
    assert "- prize collected: 10\n" in report, report
    print("PASS")


if __name__ == "__main__":
    main()
