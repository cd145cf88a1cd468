// natlm view's page: draws what the server sends over /ws (see natlm/view/view_feed.hpp): per robot
// the heading likelihood as a polar plot and a waterfall over time (and, where the log or the robot
// has them, its latest camera frame with the kinematic horizon), the field with every robot's
// hypotheses and the team summaries, and the rates, drops and delays. Plain canvas drawing.
"use strict";
const COLOURS = ["#1565c0", "#c62828", "#2e7d32", "#ef6c00", "#6a1b9a", "#00838f", "#5d4037"];
const FIELD = { length: 9.0, width: 6.0, border: 0.7 };
const robots = new Map(); // "domain/player" -> panel state
const poses = new Map(); // "domain/player" -> last pose message
const team = new Map(); // player -> last team summary
const delays = []; // ms from the writer's stamp to this page, last 200 heading messages
const arrivals = []; // page times of the last heading messages (for the rate)
let dirty = false;
let messages = 0;
let socket = null;

function colourOf(player) { return COLOURS[(player - 1 + COLOURS.length) % COLOURS.length]; }

function robotPanel(m) {
  const key = `${m.domain}/${m.player}`;
  let r = robots.get(key);
  if (r) return r;
  const div = document.createElement("div");
  div.className = "robot";
  div.dataset.key = key;
  div.style.setProperty("--c", colourOf(m.player));
  div.innerHTML = `<div><span class="label">robot ${m.player} (domain ${m.domain})</span>
    peak <span class="peak">-</span>&deg;, confidence <span class="conf">-</span>, stamp <span class="stamp">-</span></div>
    <canvas class="polar" width="220" height="220"></canvas><canvas class="waterfall" width="360" height="220"></canvas>
    <img class="camera" alt="camera frame" hidden>`;
  document.getElementById("robots").appendChild(div);
  r = { key, div, polar: div.querySelector(".polar"), waterfall: div.querySelector(".waterfall"),
        camera: div.querySelector(".camera"), last: null, rows: [] };
  robots.set(key, r);
  return r;
}

function onHeading(m) {
  const r = robotPanel(m);
  r.last = m;
  r.rows.push(m.p);
  if (r.rows.length > r.waterfall.height) r.rows.shift();
  r.div.dataset.stamp = String(m.stamp_us);
  r.div.dataset.peak = String(m.peak_deg);
  r.div.querySelector(".peak").textContent = m.peak_deg.toFixed(1);
  r.div.querySelector(".conf").textContent = m.confidence.toFixed(2);
  r.div.querySelector(".stamp").textContent = String(m.stamp_us);
  const now = Date.now();
  if (m.pub_ms > 0) delays.push(now - m.pub_ms); // (live only: 0 from a log)
  if (delays.length > 200) delays.shift();
  arrivals.push(now);
  while (arrivals.length && arrivals[0] < now - 2000) arrivals.shift();
}

// A camera frame: the server serves its JPEG (horizon green, occluder boxes red) at m.url. It is
// loaded aside and takes the shown one's place once loaded, so the panel never shows a half image.
function onCamera(m) {
  const r = robotPanel(m);
  const next = new Image();
  next.className = "camera";
  next.alt = "camera frame";
  next.height = 220;
  next.onload = () => {
    r.camera.replaceWith(next);
    r.camera = next;
    r.div.dataset.cameraStamp = String(m.stamp_us);
  };
  next.src = m.url;
}

function drawPolar(r) {
  const c = r.polar.getContext("2d");
  const w = r.polar.width, cx = w / 2, cy = w / 2, R = w / 2 - 12;
  c.clearRect(0, 0, w, w);
  c.strokeStyle = "#bbb";
  for (const f of [0.33, 0.66, 1]) { c.beginPath(); c.arc(cx, cy, R * f, 0, 2 * Math.PI); c.stroke(); }
  const m = r.last;
  if (!m) return;
  // Field heading: 0 deg along +x (right), counter-clockwise; canvas y points down.
  c.beginPath();
  for (let k = 0; k <= m.p.length; k++) {
    const a = ((k % m.p.length) * 360 / m.p.length) * Math.PI / 180;
    const rr = R * m.p[k % m.p.length] / 1000;
    const x = cx + rr * Math.cos(a), y = cy - rr * Math.sin(a);
    if (k === 0) c.moveTo(x, y); else c.lineTo(x, y);
  }
  c.closePath();
  c.fillStyle = colourOf(m.player) + "55";
  c.strokeStyle = colourOf(m.player);
  c.fill();
  c.stroke();
  const a = m.peak_deg * Math.PI / 180;
  c.beginPath(); c.moveTo(cx, cy); c.lineTo(cx + R * Math.cos(a), cy - R * Math.sin(a)); c.strokeStyle = "#000"; c.stroke();
}

function drawWaterfall(r) {
  const c = r.waterfall.getContext("2d");
  const w = r.waterfall.width, h = r.waterfall.height;
  const img = c.createImageData(w, h);
  const rows = r.rows;
  for (let i = 0; i < rows.length; i++) {
    const row = rows[rows.length - 1 - i]; // newest on top
    for (let x = 0; x < w; x++) {
      const v = row[Math.floor(x * row.length / w)] / 1000;
      const o = 4 * (i * w + x);
      img.data[o] = 255 * Math.min(1, 2 * v);
      img.data[o + 1] = 255 * Math.max(0, 2 * v - 1);
      img.data[o + 2] = 80 * (1 - v);
      img.data[o + 3] = 255;
    }
  }
  c.putImageData(img, 0, 0);
}

function drawField() {
  const cv = document.getElementById("field");
  const c = cv.getContext("2d");
  const L = FIELD.length + 2 * FIELD.border, W = FIELD.width + 2 * FIELD.border;
  const s = Math.min(cv.width / L, cv.height / W);
  const X = (x) => cv.width / 2 + x * s, Y = (y) => cv.height / 2 - y * s;
  c.fillStyle = "#2e7d32";
  c.fillRect(0, 0, cv.width, cv.height);
  c.strokeStyle = "#fff";
  c.lineWidth = 2;
  c.strokeRect(X(-FIELD.length / 2), Y(FIELD.width / 2), FIELD.length * s, FIELD.width * s);
  c.beginPath(); c.moveTo(X(0), Y(FIELD.width / 2)); c.lineTo(X(0), Y(-FIELD.width / 2)); c.stroke();
  c.beginPath(); c.arc(X(0), Y(0), 0.75 * s, 0, 2 * Math.PI); c.stroke();
  c.lineWidth = 1;
  let hyps = 0, mates = 0;
  for (const m of poses.values()) {
    hyps += m.hyps.length;
    m.hyps.forEach(([wgt, x, y, th], i) => {
      const a = th * Math.PI / 180, rad = 4 + 10 * wgt;
      c.globalAlpha = i === 0 ? 1 : 0.45;
      c.fillStyle = colourOf(m.player);
      c.beginPath(); c.arc(X(x), Y(y), rad, 0, 2 * Math.PI); c.fill();
      c.strokeStyle = "#000";
      c.beginPath(); c.moveTo(X(x), Y(y)); c.lineTo(X(x) + 2 * rad * Math.cos(a), Y(y) - 2 * rad * Math.sin(a)); c.stroke();
    });
  }
  c.globalAlpha = 1;
  for (const m of team.values()) {
    mates++;
    const a = m.theta_deg * Math.PI / 180;
    c.strokeStyle = colourOf(m.player);
    c.lineWidth = 3;
    c.beginPath(); c.arc(X(m.x_m), Y(m.y_m), 12, 0, 2 * Math.PI); c.stroke();
    c.beginPath(); c.moveTo(X(m.x_m), Y(m.y_m)); c.lineTo(X(m.x_m) + 20 * Math.cos(a), Y(m.y_m) - 20 * Math.sin(a)); c.stroke();
    c.lineWidth = 1;
  }
  document.body.dataset.fieldHypotheses = String(hyps);
  document.body.dataset.fieldTeammates = String(mates);
}

function onStats(m) {
  const body = document.querySelector("#stats tbody");
  body.innerHTML = "";
  for (const [key, hz, bad, delay] of m.topics) {
    const tr = document.createElement("tr");
    tr.innerHTML = `<td>${key}</td><td>${hz.toFixed(1)}</td><td>${bad}</td><td>${delay.toFixed(1)}</td>`;
    body.appendChild(tr);
  }
  const sorted = [...delays].sort((a, b) => a - b);
  const median = sorted.length ? sorted[Math.floor(sorted.length / 2)] : 0;
  const rate = arrivals.length > 1 ? (arrivals.length - 1) / ((arrivals[arrivals.length - 1] - arrivals[0]) / 1000) : 0;
  document.body.dataset.rateHz = rate.toFixed(2);
  document.body.dataset.delayMs = median.toFixed(2);
  document.getElementById("page-stats").textContent =
    `page: ${rate.toFixed(1)} heading messages/s, ` + (sorted.length ? `median delay ${median.toFixed(1)} ms from the writer; ` : "") +
    `server sent ${m.sent}, dropped ${m.dropped}`;
}

function onFile(m) {
  const f = document.getElementById("file");
  f.hidden = false;
  const slider = document.getElementById("slider");
  slider.max = String(m.duration_s);
  if (document.activeElement !== slider) slider.value = String(m.position_s);
  document.getElementById("position").textContent = `${m.position_s.toFixed(1)} / ${m.duration_s.toFixed(1)} s`;
}

// The ring's panorama (natlm view --ring: /ring.png), each robot's peak and its view's width on it.
const ringImage = new Image();
let ringReady = false;
fetch("ring.png", { method: "HEAD" }).then((res) => {
  if (!res.ok) return;
  ringImage.onload = () => { ringReady = true; document.getElementById("ringpanel").hidden = false; schedule(); };
  ringImage.src = "ring.png";
}).catch(() => {});

function drawRing() {
  if (!ringReady) return;
  const cv = document.getElementById("ring"), c = cv.getContext("2d");
  const w = cv.width, h = cv.height - 20;
  c.clearRect(0, 0, cv.width, cv.height);
  c.drawImage(ringImage, 0, 0, w, h);
  const x = (deg) => (((deg % 360) + 360) % 360) / 360 * w;
  for (const r of robots.values()) {
    if (!r.last) continue;
    const col = colourOf(r.last.player);
    const a = x(r.last.peak_deg - 28), b = x(r.last.peak_deg + 28);
    const band = (y, hh) => { if (a <= b) c.fillRect(a, y, b - a, hh); else { c.fillRect(a, y, w - a, hh); c.fillRect(0, y, b, hh); } };
    c.fillStyle = col + "55";  // the view, over the panorama
    band(0, h);
    c.fillStyle = col;  // and a bar under it
    band(h, 4);
    c.strokeStyle = col; c.lineWidth = 2;
    c.beginPath(); c.moveTo(x(r.last.peak_deg), 0); c.lineTo(x(r.last.peak_deg), h); c.stroke();
  }
  c.fillStyle = "#222"; c.font = "11px sans-serif";
  for (const d of [0, 90, 180, 270]) c.fillText(`${d}°`, x(d) + 2, cv.height - 3);
  document.body.dataset.ring = "drawn";
}

function draw() {
  dirty = false;
  for (const r of robots.values()) { drawPolar(r); drawWaterfall(r); }
  drawField();
  drawRing();
  document.body.dataset.frames = String(Number(document.body.dataset.frames) + 1);
}

function onMessage(ev) {
  const m = JSON.parse(ev.data);
  messages++;
  document.body.dataset.messages = String(messages);
  if (m.t === "heading") onHeading(m);
  else if (m.t === "pose") poses.set(`${m.domain}/${m.player}`, m);
  else if (m.t === "team") team.set(m.player, m);
  else if (m.t === "stats") onStats(m);
  else if (m.t === "file") onFile(m);
  else if (m.t === "camera") onCamera(m);
  schedule();
}

function schedule() { if (!dirty) { dirty = true; requestAnimationFrame(draw); } }

function connect() {
  socket = new WebSocket(`ws://${location.host}/ws`);
  socket.onopen = () => { document.getElementById("status").textContent = "connected"; };
  socket.onclose = () => { document.getElementById("status").textContent = "disconnected, retrying"; setTimeout(connect, 1000); };
  socket.onmessage = onMessage;
}

document.getElementById("slider").addEventListener("change", (e) => {
  if (socket && socket.readyState === 1) socket.send(JSON.stringify({ seek_s: Number(e.target.value) }));
  for (const r of robots.values()) r.rows = [];
});
drawField();
connect();
