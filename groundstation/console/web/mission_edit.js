// swarm-console page, mission editing: load a POI file, add (click on the
// map in "add" mode), move (drag) and delete POIs, edit prize, window and
// required sensors in the table. Every edit sends the whole POI set to
// POST /api/plan; the server plans it with the ground station's planner or
// refuses it with the reason, and then the page returns to the plan it
// holds, so nothing planned is lost. Shares console.js's globals (token,
// the map view) as plain scripts do.
"use strict";

// Pixels within which a press on the map picks a POI to drag.
const PICK_RADIUS_PX = 10;
// Metres: new POIs are placed at this height unless the area says otherwise.
const NEW_POI_Z_M = 2.5;

let plan = null;   // the server's editor state (GET /api/plan), null before
let draft = [];    // the POIs as edited, the server's until an edit is sent
let addMode = false;
let dragging = null;  // {index} while a POI is dragged
let planBusy = false;

function apiHeaders() {
  const headers = { "Content-Type": "application/json" };
  if (token) headers.Authorization = "Bearer " + token;
  return headers;
}

function showPlanResult(text, isError) {
  const out = document.getElementById("plan-result");
  out.textContent = text;
  out.className = isError ? "error" : "";
}

function adoptPlan(state) {
  plan = state;
  draft = state.pois.map((p) => ({ ...p, position: p.position.slice() }));
  drawPlanPanel();
  dirty = true;  // redraw the map
}

async function fetchPlan() {
  const r = await fetch("/api/plan", { headers: apiHeaders() });
  const j = await r.json();
  if (r.ok) adoptPlan(j);
  else showPlanResult(j.error, true);
}

async function post(path, body, what) {
  if (planBusy) { showPlanResult("a plan is being computed, wait for it", true); return; }
  planBusy = true;
  showPlanResult(what + ": planning…", false);
  try {
    const r = await fetch(path, { method: "POST", headers: apiHeaders(), body: JSON.stringify(body) });
    const j = await r.json();
    if (j.ok) {
      adoptPlan(j);
      showPlanResult(what + ": planned (version " + j.version + ")", false);
    } else {
      showPlanResult(what + " refused: " + j.error + " (the previous plan is kept)", true);
      if (plan) adoptPlan(plan);  // back to what the server holds
    }
  } catch (e) {
    showPlanResult(what + " failed: " + e, true);
    if (plan) adoptPlan(plan);
  } finally {
    planBusy = false;
  }
}

function replan(what) { post("/api/plan", { pois: draft }, what); }

function planSummary() {
  const p = plan && plan.plan;
  if (!p) return "no plan";
  const quality = p.optimal ? "optimal" : p.prize_optimal ? "prize optimal"
      : "gap " + (100 * p.gap).toFixed(1) + " % to bound " + p.prize_bound;
  return "tour " + p.tour.join(" → ") + " | prize " + p.prize + " (" + quality + ") | travel " +
      p.travel_time_s.toFixed(1) + " s | back home at " + p.return_s.toFixed(1) + " s" +
      (p.not_planned.length ? " | not planned: " + p.not_planned.join(", ") : "");
}

function input(value, onChange, width) {
  const e = document.createElement("input");
  e.value = value;
  e.size = width;
  e.addEventListener("change", () => onChange(e.value));
  return e;
}

function drawPlanPanel() {
  const summary = document.getElementById("plan-summary");
  summary.textContent = planSummary();
  summary.dataset.version = plan ? plan.version : 0;
  summary.dataset.prize = plan && plan.plan ? plan.plan.prize : "";
  const source = document.getElementById("plan-source");
  source.textContent = plan ? plan.source.split("/").pop() : "–";
  source.title = plan ? plan.source : "";
  const body = document.querySelector("#edit-pois tbody");
  body.replaceChildren();
  draft.forEach((p, i) => {
    const tr = document.createElement("tr");
    tr.className = "edit-poi";
    tr.dataset.poi = p.id;
    const td = (child) => { const c = document.createElement("td"); c.appendChild(child); tr.appendChild(c); };
    const num = (key, get, set) => td(input(get(), (v) => {
      // Sent as typed: the server refuses what is not a number, with the reason.
      const n = v.trim() === "" ? NaN : Number(v);
      set(Number.isFinite(n) ? n : v);
      replan("POI " + p.id + " " + key);
    }, 5));
    td(document.createTextNode(p.id));
    td(input(p.name, (v) => { p.name = v; replan("POI " + p.id + " name"); }, 10));
    num("x", () => p.position[0].toFixed(1), (v) => { p.position[0] = v; });
    num("y", () => p.position[1].toFixed(1), (v) => { p.position[1] = v; });
    num("prize", () => p.prize, (v) => { p.prize = v; });
    num("window open", () => p.window_open_s, (v) => { p.window_open_s = v; });
    num("window close", () => p.window_close_s, (v) => { p.window_close_s = v; });
    td(input(p.sensors, (v) => { p.sensors = v; replan("POI " + p.id + " sensors"); }, 8));
    const del = document.createElement("button");
    del.textContent = "✕";
    del.title = "delete POI " + p.id;
    del.addEventListener("click", () => { draft.splice(i, 1); replan("delete POI " + p.id); });
    td(del);
    body.appendChild(tr);
  });
}

// Called by console.js's drawMap with its transform: the plan's POIs
// (hollow, numbered) and tour (orange), so that the operator sees what a
// dispatch would fly next to what flies now.
function drawPlan(g, px, py) {
  if (!plan) return;
  if (plan.area) {
    g.strokeStyle = "#d0d7de"; g.setLineDash([2, 3]);
    const a = plan.area;
    g.strokeRect(px(a.min[0]), py(a.max[1]), px(a.max[0]) - px(a.min[0]), py(a.min[1]) - py(a.max[1]));
    g.setLineDash([]);
  }
  if (plan.plan) {
    g.strokeStyle = "#e36209"; g.lineWidth = 2;
    g.beginPath();
    plan.plan.route.forEach((p, i) => (i ? g.lineTo(px(p[0]), py(p[1])) : g.moveTo(px(p[0]), py(p[1]))));
    g.stroke(); g.lineWidth = 1;
  }
  g.strokeStyle = "#e36209"; g.fillStyle = "#e36209"; g.font = "10px sans-serif";
  for (const p of draft) {
    g.beginPath(); g.arc(px(p.position[0]), py(p.position[1]), 9, 0, 2 * Math.PI); g.stroke();
    g.fillText(String(p.id), px(p.position[0]) - 9, py(p.position[1]) + 19);
  }
}

// The world rectangle the editor needs on the map.
function planExtent(extend) {
  if (!plan) return;
  if (plan.area) { extend(plan.area.min[0], plan.area.min[1]); extend(plan.area.max[0], plan.area.max[1]); }
  for (const p of draft) extend(p.position[0], p.position[1]);
}

function mapPoint(ev) {
  const canvas = document.getElementById("map");
  const r = canvas.getBoundingClientRect();
  return [(ev.clientX - r.left) * canvas.width / r.width, (ev.clientY - r.top) * canvas.height / r.height];
}

function setupEditing() {
  const canvas = document.getElementById("map");
  canvas.addEventListener("mousedown", (ev) => {
    if (!mapView || !plan) return;
    const [cx, cy] = mapPoint(ev);
    if (addMode) {
      const [x, y] = mapView.toWorld(cx, cy);
      const id = draft.reduce((m, p) => Math.max(m, p.id), 0) + 1;
      const z = plan.area ? Math.min(Math.max(NEW_POI_Z_M, plan.area.min[2]), plan.area.max[2]) : NEW_POI_Z_M;
      draft.push({ id, name: "poi-" + id, position: [x, y, z], prize: 10, window_open_s: 0,
                   window_close_s: plan.plan ? Math.ceil(2 * plan.plan.return_s) : 600,
                   service_s: 3, sensors: "" });
      setAddMode(false);
      replan("add POI " + id);
      return;
    }
    const i = draft.findIndex((p) => Math.hypot(mapView.px(p.position[0]) - cx,
                                                mapView.py(p.position[1]) - cy) <= PICK_RADIUS_PX);
    if (i >= 0) { dragging = { index: i }; ev.preventDefault(); }
  });
  canvas.addEventListener("mousemove", (ev) => {
    if (!dragging || !mapView) return;
    const [x, y] = mapView.toWorld(...mapPoint(ev));
    draft[dragging.index].position[0] = x;
    draft[dragging.index].position[1] = y;
    dirty = true;
  });
  window.addEventListener("mouseup", () => {
    if (!dragging) return;
    const p = draft[dragging.index];
    dragging = null;
    replan("move POI " + p.id);
  });
  document.getElementById("add-poi").addEventListener("click", () => setAddMode(!addMode));
  document.getElementById("dispatch").addEventListener("click", dispatchPlan);
  document.getElementById("poi-file").addEventListener("change", async (ev) => {
    const f = ev.target.files[0];
    if (!f) return;
    post("/api/pois/load", { name: f.name, text: await f.text() }, "file " + f.name);
    ev.target.value = "";
  });
}

// The plan the page shows, flown through the ground station's dispatch
// (publish, EXECUTE once every agent holds it) after a confirmation; the
// version makes sure it is the plan the operator saw.
async function dispatchPlan() {
  if (!plan || !plan.plan) { showPlanResult("no plan to dispatch", true); return; }
  if (!confirm("Dispatch plan " + plan.version + " (" + planSummary() + ") and EXECUTE it?")) return;
  showPlanResult("dispatching plan " + plan.version + "…", false);
  try {
    const r = await fetch("/api/dispatch", {
      method: "POST", headers: apiHeaders(),
      body: JSON.stringify({ plan_version: plan.version, confirm: true }) });
    const j = await r.json();
    showPlanResult(j.ok ? j.message : "dispatch refused: " + j.error, !j.ok);
    if (j.ok) fetchPlan();  // with the dispatched mission's prizes
  } catch (e) {
    showPlanResult("dispatch failed: " + e, true);
  }
}

// The prize collected on the observed mission: on one this console
// dispatched, the dispatched plan's prizes of the POIs reached in their
// window; on another, the server's (the scenario's POI file, when the
// mission's POIs are its POIs), null with the reason otherwise.
function prizeCollected() {
  if (!state || !state.mission) return null;
  const d = plan && plan.dispatched;
  if (d && state.mission.mission_id === d.mission_id) {
    const prize = new Map(d.prizes);
    return state.mission.pois.filter((p) => p.status === "reached_in_window")
        .reduce((sum, p) => sum + (prize.get(p.id) || 0), 0);
  }
  return state.mission.prize ? state.mission.prize.collected : null;
}

function prizeNote() {
  const d = plan && plan.dispatched;
  if (!state || !state.mission) return "no mission observed";
  if (d && state.mission.mission_id === d.mission_id) return "prizes of the plan dispatched from this page";
  const p = state.mission.prize;
  return p ? (p.source ? "prizes from " + p.source : p.unknown_reason) : "";
}

function setAddMode(on) {
  addMode = on;
  const b = document.getElementById("add-poi");
  b.classList.toggle("active", on);
  b.textContent = on ? "click on the map…" : "add POI";
}

setupEditing();
fetchPlan().catch((e) => showPlanResult("no planning: " + e, true));
