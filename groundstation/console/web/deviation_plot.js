// swarm-console page: formation deviation of each UAV over time (the
// monitor's formation_deviation_m, m, against simulated time), drawn on a
// canvas under the map. Shares console.js's globals (uavColor).
"use strict";

// Simulated seconds shown, and between two kept samples: 240 points per UAV
// at most, so that 25 UAVs stay cheap to draw at the stream's 10 Hz.
const DEVIATION_WINDOW_S = 120;
const DEVIATION_SAMPLE_S = 0.5;
const PLOT_MARGIN = { left: 44, right: 10, top: 16, bottom: 22 };

const deviations = {};  // uav id -> [[sim time s, deviation m], ...]

// Called by console.js for every state it merges.
function recordDeviation(msg) {
  const t = msg.clock && msg.clock.sim_time_s;
  if (t === null || t === undefined) return;
  for (const u of msg.uavs) {
    if (u.formation_deviation_m === null || u.formation_deviation_m === undefined) continue;
    const series = deviations[u.id] || (deviations[u.id] = []);
    const last = series[series.length - 1];
    if (last && t < last[0]) series.length = 0;  // a new run: the clock went back
    else if (last && t - last[0] < DEVIATION_SAMPLE_S) continue;
    series.push([t, u.formation_deviation_m]);
    while (series.length && series[0][0] < t - DEVIATION_WINDOW_S) series.shift();
  }
}

function drawDeviation() {
  const canvas = document.getElementById("deviation");
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  let t1 = -Infinity, dmax = 0.5;
  for (const s of Object.values(deviations)) {
    for (const [t, d] of s) { t1 = Math.max(t1, t); dmax = Math.max(dmax, d); }
  }
  g.font = "10px sans-serif"; g.fillStyle = "#555";
  g.fillText("formation deviation per UAV, m (last " + DEVIATION_WINDOW_S + " s of simulated time)",
             PLOT_MARGIN.left, 11);
  if (!Number.isFinite(t1)) return;
  const t0 = t1 - DEVIATION_WINDOW_S;
  const w = canvas.width - PLOT_MARGIN.left - PLOT_MARGIN.right;
  const h = canvas.height - PLOT_MARGIN.top - PLOT_MARGIN.bottom;
  const px = (t) => PLOT_MARGIN.left + (t - t0) / DEVIATION_WINDOW_S * w;
  const py = (d) => PLOT_MARGIN.top + h - d / dmax * h;
  g.strokeStyle = "#eee"; g.lineWidth = 1;
  const dstep = [0.1, 0.2, 0.5, 1, 2, 5, 10].find((s) => s * h / dmax >= 20) || 20;
  for (let d = 0; d <= dmax; d += dstep) {
    g.beginPath(); g.moveTo(px(t0), py(d)); g.lineTo(px(t1), py(d)); g.stroke();
    g.fillText(d.toFixed(dstep < 1 ? 1 : 0), 4, py(d) + 3);
  }
  for (let t = Math.ceil(t0 / 20) * 20; t <= t1; t += 20) {
    g.beginPath(); g.moveTo(px(t), py(0)); g.lineTo(px(t), py(dmax)); g.stroke();
    g.fillText(t + " s", px(t) - 8, canvas.height - 6);
  }
  for (const [id, s] of Object.entries(deviations)) {
    if (s.length < 2) continue;
    g.strokeStyle = uavColor(Number(id)); g.lineWidth = 1.2;
    g.beginPath();
    s.forEach(([t, d], i) => (i ? g.lineTo(px(t), py(d)) : g.moveTo(px(t), py(d))));
    g.stroke();
  }
}
