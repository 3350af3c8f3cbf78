// swarm-console page: keeps the state the server streams (/api/stream,
// Server-Sent Events: one full state, then deltas that append trail points
// and events and set or clear columns of the explored layer) and draws it.
// The access token, when the console requires one, comes in the page
// address as #token=... and goes with every API request.
"use strict";

const POI_COLORS = {
  pending: "#888", passed: "#555", reached_in_window: "#2da44e", reached_late: "#d4a72c",
  missed: "#cf222e",
};
const UAV_COLORS = ["#0969da", "#cf222e", "#2da44e", "#8250df", "#d4a72c", "#1b7c83",
                    "#bf3989", "#953800", "#57606a", "#116329"];
// Entries of the event log kept on the page, and points of a trail.
const MAX_EVENTS = 500;
const MAX_TRAIL_POINTS = 5000;
// Pixels around the drawn area.
const MAP_MARGIN_PX = 40;

const token = new URLSearchParams(location.hash.slice(1)).get("token");
let state = null;        // the newest state, trails merged
const trails = {};       // uav id -> [[x, y], ...]
let events = [];
let dirty = false;
// World rectangle shown: grows to contain everything seen, never shrinks
// (a steady frame while the swarm moves).
let bounds = null;
let world = null;        // obstacles of a world file, from the full state
// What the swarm has seen: the layer's fields from the full state, its
// columns ("ix,iy" -> [ix, iy, kz_lo, kz_hi]) kept up to date by the deltas.
let explored = null;
const exploredCells = new Map();
let exploredDrawn = 0;   // columns drawn in the newest frame (0 while hidden)
// The map's transform of the last drawing (world metres <-> canvas pixels),
// for the mission editor's clicks and drags (mission_edit.js).
let mapView = null;

function uavColor(id) { return UAV_COLORS[(id - 1) % UAV_COLORS.length]; }
function fmt(v, digits) { return v === null || v === undefined ? "–" : v.toFixed(digits); }

function merge(msg) {
  if (msg.type === "full" || state === null) {
    for (const k of Object.keys(trails)) delete trails[k];
    for (const u of msg.uavs) trails[u.id] = u.trail.slice();
    events = msg.events.slice();
    world = msg.world;
    mergeExplored(msg.explored, msg.type === "full");
  } else {
    mergeExplored(msg.explored, false);
    for (const u of msg.uavs) {
      const t = trails[u.id] || (trails[u.id] = []);
      for (const p of u.trail) t.push(p);
      if (t.length > MAX_TRAIL_POINTS) t.splice(0, t.length - MAX_TRAIL_POINTS);
    }
    for (const e of msg.events) events.push(e);
  }
  if (events.length > MAX_EVENTS) events.splice(0, events.length - MAX_EVENTS);
  recordDeviation(msg);
  state = msg;
  dirty = true;
}

// The explored layer of a full state (every column) or a delta (columns
// set and cleared since the previous push).
function mergeExplored(e, full) {
  if (full) {
    exploredCells.clear();
    explored = e ? Object.assign({}, e) : null;
    if (!e) return;
    for (let i = 0; i + 3 < e.cells.length; i += 4) {
      exploredCells.set(e.cells[i] + "," + e.cells[i + 1], e.cells.slice(i, i + 4));
    }
    delete explored.cells;
    return;
  }
  if (!e || !explored) return;  // a delta before any full state: nothing to add to
  for (let i = 0; i + 1 < e.clear.length; i += 2) {
    exploredCells.delete(e.clear[i] + "," + e.clear[i + 1]);
  }
  for (let i = 0; i + 3 < e.set.length; i += 4) {
    exploredCells.set(e.set[i] + "," + e.set[i + 1], e.set.slice(i, i + 4));
  }
  for (const k of ["count", "pending", "not_drawn", "updates_fused", "updates_rejected", "leaves"]) {
    explored[k] = e[k];
  }
}

function layerShown(id) {
  const box = document.getElementById(id);
  return !box || box.checked;
}

function extend(x, y) {
  if (!bounds) bounds = { x0: x - 5, x1: x + 5, y0: y - 5, y1: y + 5 };
  bounds.x0 = Math.min(bounds.x0, x - 2); bounds.x1 = Math.max(bounds.x1, x + 2);
  bounds.y0 = Math.min(bounds.y0, y - 2); bounds.y1 = Math.max(bounds.y1, y + 2);
}

function drawMap() {
  const canvas = document.getElementById("map");
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  const m = state.mission;
  // The obstacles, not the world's bounds, which may be far larger than the
  // area flown.
  if (world) for (const c of world.cylinders) extend(c[0], c[1]);
  if (explored) {
    for (const c of exploredCells.values()) {
      extend((c[0] + 0.5) * explored.leaf_m, (c[1] + 0.5) * explored.leaf_m);
    }
  }
  if (m) {
    extend(m.home[0], m.home[1]);
    for (const p of m.tour) extend(p[0], p[1]);
  }
  for (const u of state.uavs) if (u.position) extend(u.position[0], u.position[1]);
  planExtent(extend);
  if (!bounds) return;
  // One scale for x and y (metres are metres in both directions), y up.
  const w = canvas.width - 2 * MAP_MARGIN_PX, h = canvas.height - 2 * MAP_MARGIN_PX;
  const s = Math.min(w / (bounds.x1 - bounds.x0), h / (bounds.y1 - bounds.y0));
  // Centred in the axis with room to spare.
  const ox = MAP_MARGIN_PX + (w - (bounds.x1 - bounds.x0) * s) / 2;
  const oy = MAP_MARGIN_PX + (h - (bounds.y1 - bounds.y0) * s) / 2;
  const px = (x) => ox + (x - bounds.x0) * s;
  const py = (y) => canvas.height - oy - (y - bounds.y0) * s;
  const b0 = { x0: bounds.x0, y0: bounds.y0 };
  mapView = { px, py, toWorld: (cx, cy) => [b0.x0 + (cx - ox) / s, b0.y0 + (canvas.height - oy - cy) / s] };
  // Grid with labels in metres.
  const step = [1, 2, 5, 10, 20, 50, 100].find((d) => d * s >= 40) || 200;
  g.strokeStyle = "#eee"; g.fillStyle = "#999"; g.font = "10px sans-serif"; g.lineWidth = 1;
  for (let x = Math.ceil(bounds.x0 / step) * step; x <= bounds.x1; x += step) {
    g.beginPath(); g.moveTo(px(x), py(bounds.y0)); g.lineTo(px(x), py(bounds.y1)); g.stroke();
    g.fillText(x + " m", px(x) + 2, py(bounds.y0) + 12);
  }
  for (let y = Math.ceil(bounds.y0 / step) * step; y <= bounds.y1; y += step) {
    g.beginPath(); g.moveTo(px(bounds.x0), py(y)); g.lineTo(px(bounds.x1), py(y)); g.stroke();
    g.fillText(y + " m", px(bounds.x0) - 28, py(y) - 2);
  }
  const showWorld = layerShown("show-world"), showExplored = layerShown("show-explored");
  if (world && showWorld) {
    g.fillStyle = "#b08d57";
    for (const c of world.cylinders) {
      g.beginPath(); g.arc(px(c[0]), py(c[1]), Math.max(1, c[2] * s), 0, 2 * Math.PI); g.fill();
    }
    for (const b of world.boxes) {
      g.fillRect(px(b[0]), py(b[3]), (b[2] - b[0]) * s, (b[3] - b[1]) * s);
    }
    g.fillStyle = "#7a5c2e";
    g.fillText(world.label + ", " + world.cylinders.length + " cylinders, " + world.boxes.length +
               " boxes", MAP_MARGIN_PX, 14);
  }
  // The swarm's own view over the world file's: squares of the map's leaf
  // edge, translucent so that the trees they stand for show through.
  exploredDrawn = 0;
  if (explored && showExplored) {
    const r = explored.leaf_m, side = Math.max(1, r * s);
    g.fillStyle = "#1b7c83"; g.globalAlpha = 0.7;
    for (const c of exploredCells.values()) {
      g.fillRect(px(c[0] * r), py((c[1] + 1) * r), side, side);
      ++exploredDrawn;
    }
    g.globalAlpha = 1; g.fillStyle = "#12555a";
    g.fillText(explored.label + ": " + exploredCells.size + " columns of " + r + " m, " +
               explored.updates_fused + " updates fused, " + explored.updates_rejected + " refused" +
               (explored.not_drawn ? ", " + explored.not_drawn + " columns not drawn (max_cells)" : "") +
               (explored.note ? " — " + explored.note : ""), MAP_MARGIN_PX, 28);
  }
  if (m) {
    g.setLineDash([6, 4]); g.strokeStyle = "#6e7781"; g.lineWidth = 1.5;
    g.beginPath();
    m.tour.forEach((p, i) => (i ? g.lineTo(px(p[0]), py(p[1])) : g.moveTo(px(p[0]), py(p[1]))));
    g.stroke(); g.setLineDash([]);
    g.fillStyle = "#000"; g.fillRect(px(m.home[0]) - 6, py(m.home[1]) - 6, 12, 12);
    for (const p of m.pois) {
      g.fillStyle = POI_COLORS[p.status] || "#888";
      g.beginPath(); g.arc(px(p.position[0]), py(p.position[1]), 7, 0, 2 * Math.PI); g.fill();
      g.fillStyle = "#000"; g.fillText("P" + p.id, px(p.position[0]) + 9, py(p.position[1]) - 6);
    }
  }
  drawPlan(g, px, py);
  for (const [id, t] of Object.entries(trails)) {
    if (t.length < 2) continue;
    g.strokeStyle = uavColor(Number(id)); g.globalAlpha = 0.5; g.lineWidth = 1.2;
    g.beginPath();
    t.forEach((p, i) => (i ? g.lineTo(px(p[0]), py(p[1])) : g.moveTo(px(p[0]), py(p[1]))));
    g.stroke(); g.globalAlpha = 1;
  }
  const byId = {};
  for (const u of state.uavs) byId[u.id] = u;
  g.strokeStyle = "#0969da"; g.lineWidth = 1;
  for (const l of state.formation_lines) {
    const a = byId[l.from], b = byId[l.to];
    if (!a || !b || !a.position || !b.position) continue;
    g.beginPath(); g.moveTo(px(a.position[0]), py(a.position[1]));
    g.lineTo(px(b.position[0]), py(b.position[1])); g.stroke();
  }
  for (const u of state.uavs) {
    if (!u.position) continue;
    const x = px(u.position[0]), y = py(u.position[1]);
    const yaw = u.heading_rad || 0;
    g.save(); g.translate(x, y); g.rotate(-yaw);
    g.fillStyle = u.status === "lost" ? "#aaa" : uavColor(u.id);
    g.beginPath(); g.moveTo(10, 0); g.lineTo(-6, 6); g.lineTo(-3, 0); g.lineTo(-6, -6);
    g.closePath(); g.fill(); g.restore();
    if (u.role === "central") {
      g.strokeStyle = "#000"; g.beginPath(); g.arc(x, y, 13, 0, 2 * Math.PI); g.stroke();
    }
    g.fillStyle = "#000"; g.fillText(String(u.id), x + 12, y + 12);
  }
}

function cell(tr, text) {
  const td = document.createElement("td"); td.textContent = text; tr.appendChild(td); return td;
}

// The link column: status, heartbeats received per second and the share
// lost (sequence gaps) over the console's link window; the details on hover.
function linkText(u) {
  const l = u.link;
  if (!l) return u.status;
  const loss = l.heartbeat_loss === null ? "– lost" : (l.heartbeat_loss * 100).toFixed(1) + " % lost";
  return u.status + " · " + l.heartbeat_rate_hz.toFixed(1) + " Hz · " + loss;
}

function linkTitle(u) {
  const l = u.link;
  if (!l) return "";
  return `last ${l.window_s} s: ${l.heartbeats_received} heartbeats received, ` +
    `${l.heartbeats_missed} missed (${l.heartbeats_missed_total} since the console started); ` +
    `DDS liveliness ${l.liveliness_alive === null ? "unknown" : l.liveliness_alive ? "alive" : "lost"}, ` +
    `deadline missed ${l.deadline_missed} times` + (l.restarts ? `, ${l.restarts} agent restarts` : "");
}

function drawTables() {
  const body = document.querySelector("#uavs tbody");
  body.replaceChildren();
  for (const u of state.uavs) {
    const tr = document.createElement("tr");
    tr.className = "uav-row " + u.status + (u.role === "central" ? " central" : "");
    tr.dataset.uav = u.id;
    tr.dataset.state = u.state;
    const p = u.position;
    cell(tr, u.id); cell(tr, u.role); cell(tr, u.state);
    cell(tr, linkText(u)).title = linkTitle(u);
    cell(tr, fmt(u.heartbeat_age_s, 2));
    cell(tr, p ? p.map((v) => v.toFixed(1)).join(", ") : "–");
    cell(tr, u.heading_rad === null ? "–" : (u.heading_rad * 180 / Math.PI).toFixed(0));
    cell(tr, fmt(u.speed_mps, 1)); cell(tr, fmt(u.formation_deviation_m, 2));
    cell(tr, fmt(u.flight_time_left_s, 0));
    body.appendChild(tr);
  }
  const pois = document.querySelector("#pois tbody");
  pois.replaceChildren();
  for (const p of (state.mission ? state.mission.pois : [])) {
    const tr = document.createElement("tr");
    tr.className = "poi-row " + p.status;
    tr.dataset.poi = p.id;
    cell(tr, p.id); cell(tr, p.window_open_s.toFixed(0) + "–" + p.window_close_s.toFixed(0));
    cell(tr, p.planned_arrival_s.toFixed(0)); cell(tr, fmt(p.arrival_s, 1));
    cell(tr, p.status.replaceAll("_", " "));
    pois.appendChild(tr);
  }
  const list = document.getElementById("events");
  list.replaceChildren();
  for (const e of events.slice().reverse()) {
    const li = document.createElement("li");
    li.className = "event " + e.kind;
    li.textContent = (e.sim_time_s === null ? "" : "t=" + e.sim_time_s.toFixed(1) + " s  ") + e.text;
    list.appendChild(li);
  }
  const c = state.clock;
  document.getElementById("clock").textContent = "sim t = " + fmt(c.sim_time_s, 1) + " s";
  document.getElementById("mission-clock").textContent = "mission t = " + fmt(c.mission_time_s, 1) + " s";
  document.getElementById("eta").textContent =
      "ETA " + (state.mission ? fmt(state.mission.eta_s, 0) + " s" : "–");
  const prize = prizeCollected();
  const prizeOut = document.getElementById("prize");
  prizeOut.textContent = "prize " + (prize === null ? "–" : prize);
  prizeOut.dataset.prize = prize === null ? "" : prize;
  prizeOut.title = prizeNote();
  const sw = state.swarm;
  const summary = document.getElementById("summary");
  summary.textContent = "mission " + (sw.mission_id ?? "–") + ", " + sw.live + " live, " + sw.lost +
      " lost, central " + (sw.central_id ?? "–") + ", last command " + (sw.last_command ?? "–");
  summary.dataset.uavCount = state.uavs.length;
  summary.dataset.live = sw.live;
}

function frame() {
  if (dirty && state) {
    drawMap();
    drawDeviation();
    drawTables();
    dirty = false;
  }
  requestAnimationFrame(frame);
}

function connect() {
  const conn = document.getElementById("connection");
  const source = new EventSource("/api/stream" + (token ? "?token=" + encodeURIComponent(token) : ""));
  source.onopen = () => { conn.textContent = "live"; conn.dataset.state = "live"; };
  source.onmessage = (ev) => merge(JSON.parse(ev.data));
  // EventSource reconnects by itself; the server then sends a full state.
  source.onerror = () => { conn.textContent = "connection lost, retrying"; conn.dataset.state = "lost"; };
}

async function sendCommand(kind) {
  const out = document.getElementById("command-result");
  if (!state || !state.mission) { out.textContent = "no mission observed yet"; out.className = "error"; return; }
  const id = state.mission.mission_id;
  if (!confirm("Send " + kind + " to the whole swarm of mission " + id + "?")) return;
  out.textContent = "sending " + kind + "…"; out.className = "";
  const headers = { "Content-Type": "application/json" };
  if (token) headers.Authorization = "Bearer " + token;
  try {
    const r = await fetch("/api/command", {
      method: "POST", headers,
      body: JSON.stringify({ command: kind, mission_id: id, confirm: true }),
    });
    const j = await r.json();
    out.textContent = j.ok ? j.message : "refused: " + (j.error || j.message);
    out.className = j.ok ? "" : "error";
  } catch (e) {
    out.textContent = "failed: " + e; out.className = "error";
  }
}

for (const id of ["show-world", "show-explored"]) {
  document.getElementById(id).addEventListener("change", () => { dirty = true; });
}
for (const b of document.querySelectorAll("#controls button")) {
  b.addEventListener("click", () => sendCommand(b.dataset.command));
}
connect();
requestAnimationFrame(frame);
