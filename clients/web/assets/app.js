// The lab page of trishake-web: a card per bench from /api/benches, kept
// live by /api/stream (Server-Sent Events), plots drawn with uPlot.
"use strict";

const WINDOW_S = 10;          // the plots' rolling window
const COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c"];
const benches = new Map();    // id -> {el, plots, data, info, lastState, lastStateAt}
let gatewaySilent = new Set();
let tablesSilent = new Set();
let abortEnabled = false;     // /api/config: the gateway was started with --allow-abort
let lastTickAt = 0;
let frames = 0;

const $ = (root, sel) => root.querySelector(sel);
const mm = (m) => (1e3 * m).toFixed(3);
const mm2 = (m) => (1e3 * m).toFixed(2);
const fmt = (v, d = 3) => (v === null || v === undefined ? "–" : Number(v).toFixed(d));

function axisSeries(label, unit, n, dash) {
  const s = [];
  for (let i = 0; i < n; i++)
    s.push({ label: `${label}${i + 1}`, stroke: COLORS[i % 3], width: 1.5, dash: dash ? [4, 3] : undefined,
             value: (u, v) => (v == null ? "–" : v.toFixed(3) + " " + unit) });
  return s;
}
function limitSeries(label) {
  return [{ label: `+${label}`, stroke: "#c0392b", width: 1, dash: [2, 4] },
          { label: `−${label}`, stroke: "#c0392b", width: 1, dash: [2, 4] }];
}

// One plot: x = wall time (s), `cols` value columns.
function makePlot(el, title, series, yLabel) {
  const opts = {
    title, width: Math.max(el.clientWidth, 380), height: 190,
    scales: { x: { time: true } },
    series: [{}].concat(series),
    axes: [{}, { label: yLabel, size: 60 }],
    legend: { live: false },
    cursor: { show: false },
  };
  const data = [[]].concat(series.map(() => []));
  return { u: new uPlot(opts, data, el), data };
}

function newCard(id) {
  const el = document.getElementById("card").content.firstElementChild.cloneNode(true);
  el.dataset.bench = id;
  $(el, ".bench").textContent = id;
  document.getElementById("benches").appendChild(el);
  document.getElementById("none").hidden = true;
  const plots = {
    rho: makePlot($(el, ".rho"), "ρ commanded and measured", axisSeries("ρ", "mm", 3, false)
      .concat(axisSeries("ρm", "mm", 3, true)).concat(limitSeries("stroke")), "mm"),
    tau: makePlot($(el, ".tau"), "τ", axisSeries("τ", "N", 3, false).concat(limitSeries("peak")), "N"),
    pose: makePlot($(el, ".pose"), "pose", [
      { label: "x", stroke: COLORS[0], width: 1.5 }, { label: "y", stroke: COLORS[1], width: 1.5 },
      { label: "θ (mrad)", stroke: COLORS[2], width: 1.5 }], "mm, mrad"),
    err: makePlot($(el, ".err"), "tracking error (ρ − ρ measured)", axisSeries("e", "µm", 3, false), "µm"),
  };
  const b = { id, el, plots, info: null, lastState: null, lastStateAt: 0, dirty: false, history: new Map(),
              aborts: new Map() };
  benches.set(id, b);
  return b;
}

function bench(id) { return benches.get(id) || newCard(id); }

function modeBadge(el, mode) {
  el.textContent = mode || "?";
  el.className = "mode badge " + ({ IDLE: "ok", RUNNING: "run", RAMPING_DOWN: "warn", FAULT: "bad" }[mode] || "");
}

// A bench object of /api/benches or of a "bench" event.
function showBench(o) {
  const b = bench(o.bench);
  b.info = o;
  const l = o.limits, r = o.robot;
  $(b.el, ".server").textContent =
    `${o.host} pid ${o.pid} · trishaked ${o.version} · block ${o.block_size} · lead ${o.lead_time_s} s · ` +
    `stroke ±${mm(l.stroke_half_m)} mm · force ${l.force_peak_N} N · ` +
    `speed ${l.speed_max_mps === null ? "no limit" : mm(l.speed_max_mps) + " mm/s"}`;
  if (r) $(b.el, ".robot").textContent =
    `robot: base ${mm2(r.base_side_m)} mm, platform ${mm2(r.platform_side_m)} mm, link ${mm2(r.link_length_m)} mm; ` +
    `slider ${r.slider_mass_kg} kg, link ${r.link_mass_kg} kg, platform ${r.platform_mass_kg} kg`;
  modeBadge($(b.el, ".mode"), o.state);
  const q = (o.requests || []).filter((x) => x.queue_position > 0);
  $(b.el, ".queue").textContent = q.length ? `queue: ${q.map((x) => x.request_id).join(", ")}` : "queue: empty";
  showAborts(b, o.requests || []);
  const t = o.table;
  b.tableAt = t && o.table_age_s !== null ? performance.now() - 1000 * o.table_age_s : 0;
  $(b.el, ".table").textContent = t
    ? `table: ${t.mode} · ${t.plant} on ${t.host} · executed ${t.samples_executed} · late ${t.late_samples} · ` +
      `underruns ${t.underruns}` + (t.fault !== "NONE" ? ` · fault ${t.fault}: ${t.message}` : "")
    : "table: none";
  if (o.live) showLive(b, o.live, false);
}

// The abort buttons of a card: one per live request (running or queued),
// kept across the bench events (several a second) so that a click, and a
// button disabled while its abort is under way, are not lost.
function showAborts(b, live) {
  const box = $(b.el, ".aborts");
  const want = abortEnabled ? live : []; // every request not final yet
  const ids = new Set(want.map((x) => x.request_id));
  for (const [id, btn] of b.aborts) if (!ids.has(id) && !btn.disabled) { btn.remove(); b.aborts.delete(id); }
  for (const x of want) {
    if (b.aborts.has(x.request_id)) continue;
    const btn = document.createElement("button");
    btn.className = "abort";
    btn.dataset.request = x.request_id;
    btn.textContent = x.queue_position > 0 ? `Abort queued ${x.request_id}` : `Abort ${x.request_id}`;
    btn.addEventListener("click", () => abortRequest(b, x.request_id, btn));
    b.aborts.set(x.request_id, btn);
    box.appendChild(btn);
  }
}

async function abortRequest(b, id, btn) {
  if (!window.confirm(`Abort ${id} on ${b.id}? A running motion ramps down to rest.`)) return;
  const out = $(b.el, ".abort-outcome");
  btn.disabled = true;
  out.className = "abort-outcome";
  out.textContent = `aborting ${id}…`;
  try {
    const r = await fetch("/api/abort", { method: "POST", headers: { "Content-Type": "application/json" },
                                          body: JSON.stringify({ bench: b.id, request_id: id }) });
    const a = await r.json();
    out.textContent = r.ok ? `abort sent: ${id} ${a.state}` : `abort of ${id} failed (${r.status}): ${a.error}`;
    if (!r.ok) out.className = "abort-outcome bad";
  } catch (e) {
    out.textContent = `abort of ${id} failed: ${e}`;
    out.className = "abort-outcome bad";
  }
  btn.remove();
  b.aborts.delete(id);
}

function showLive(b, s, fromStream) {
  b.lastState = s;
  if (fromStream) b.lastStateAt = performance.now();
  modeBadge($(b.el, ".mode"), s.mode);
  $(b.el, ".request").textContent = s.request_id ? `running ${s.request_id}` : "idle";
  const p = $(b.el, "progress");
  p.value = s.samples_total ? s.samples_done / s.samples_total : 0;
  $(b.el, ".progress").textContent = s.samples_total ? `${s.samples_done}/${s.samples_total}` : "";
}

function push(plot, x, ys) {
  const d = plot.data;
  d[0].push(x);
  for (let i = 0; i < ys.length; i++) d[i + 1].push(ys[i]);
  while (d[0].length && d[0][0] < x - WINDOW_S) for (const col of d) col.shift();
}

function onState(s) {
  const b = bench(s.bench);
  showLive(b, s, true);
  const x = s.wall_ms / 1e3, info = b.info;
  const stroke = info ? 1e3 * info.limits.stroke_half_m : null;
  const force = info ? info.limits.force_peak_N : null;
  const meas = s.measured ? s.rho_measured_m.map((v) => 1e3 * v) : [null, null, null];
  push(b.plots.rho, x, s.rho_m.map((v) => 1e3 * v).concat(meas, [stroke, stroke === null ? null : -stroke]));
  push(b.plots.tau, x, s.tau_N.concat([force, force === null ? null : -force]));
  push(b.plots.pose, x, [1e3 * s.pose[1], 1e3 * s.pose[2], 1e3 * s.pose[0]]);
  push(b.plots.err, x, s.measured ? s.error_m.map((v) => 1e6 * v) : [null, null, null]);
  b.states = (b.states || 0) + 1;
  b.dirty = true;
}

function peaks(sum) {
  if (!sum) return "";
  return `ρ ${sum.peak_rho_m.map(mm).join("/")} mm · τ ${sum.peak_tau_N.map((v) => fmt(v, 1)).join("/")} N` +
    (sum.n_violations ? ` · ${sum.n_violations} violation(s)` : "");
}
function tracking(sum) {
  if (!sum || !sum.tracking) return "";
  const t = sum.tracking;
  return `rms ${t.rms_m.map((v) => fmt(1e6 * v, 1)).join("/")} µm · peak ${t.peak_m.map((v) => fmt(1e6 * v, 1)).join("/")} µm`;
}

function showRequest(b, q) {
  let row = b.history.get(q.request_id);
  const body = $(b.el, ".history tbody");
  if (!row) {
    row = document.createElement("tr");
    row.dataset.request = q.request_id;
    b.history.set(q.request_id, row);
    body.insertBefore(row, body.firstChild);
    while (body.rows.length > 100) { b.history.delete(body.lastChild.dataset.request); body.lastChild.remove(); }
  }
  const cells = [q.request_id, q.mode, q.state, q.reason, `${q.samples_done}/${q.samples_total}`,
                 peaks(q.summary), tracking(q.summary), q.client, q.message];
  row.replaceChildren(...cells.map((c, i) => {
    const td = document.createElement("td");
    td.textContent = c;
    if (i === 2) td.className = "state-" + c;
    return td;
  }));
}

async function loadAll() {
  const list = await (await fetch("/api/benches")).json();
  for (const o of list) {
    showBench(o);
    const reqs = await (await fetch(`/api/requests?bench=${encodeURIComponent(o.bench)}`)).json();
    const b = bench(o.bench);
    for (const q of reqs.slice().reverse()) showRequest(b, q);
  }
}

// A bench is silent when the gateway says so, or when no state has come for
// its silence time (three monitor periods, at least 1 s) while the gateway
// itself is heard; its table likewise (no TableState for 1 s).
function refresh() {
  const now = performance.now();
  const linkOk = now - lastTickAt < 2000;
  const link = document.getElementById("link");
  link.textContent = linkOk ? "live" : "gateway lost";
  link.className = "badge " + (linkOk ? "ok" : "bad");
  document.getElementById("clock").textContent = new Date().toISOString().slice(0, 19) + "Z";
  for (const b of benches.values()) {
    const rate = b.info ? b.info.monitor_rate_hz : 0;
    const after = Math.max(rate > 0 ? 3 / rate : 1, 1) * 1000;
    const silent = gatewaySilent.has(b.id) || !b.lastStateAt || now - b.lastStateAt > after;
    $(b.el, ".silent").hidden = !silent;
    const tableSilent = tablesSilent.has(b.id) || (b.tableAt > 0 && now - b.tableAt > 1000);
    $(b.el, ".table-silent").hidden = !tableSilent;
    b.el.classList.toggle("is-silent", silent);
    $(b.el, ".age").textContent = b.lastStateAt
      ? `state ${((now - b.lastStateAt) / 1000).toFixed(1)} s ago` : "no state yet";
  }
}

// Plots redrawn at most DRAW_HZ times a second: smooth to the eye, and a
// page left open all day costs its machine little.
const DRAW_HZ = 20;
let drawnAt = 0;
function draw(now) {
  requestAnimationFrame(draw);
  if (now - drawnAt < 1000 / DRAW_HZ - 2) return;
  drawnAt = now;
  frames++;
  for (const b of benches.values()) {
    if (!b.dirty) continue;
    b.dirty = false;
    for (const p of Object.values(b.plots)) p.u.setData(p.data);
  }
}

function follow() {
  const es = new EventSource("/api/stream");
  es.addEventListener("bench", (e) => showBench(JSON.parse(e.data)));
  es.addEventListener("state", (e) => onState(JSON.parse(e.data)));
  es.addEventListener("request", (e) => { const q = JSON.parse(e.data); showRequest(bench(q.bench), q); });
  es.addEventListener("tick", (e) => {
    const t = JSON.parse(e.data);
    lastTickAt = performance.now();
    gatewaySilent = new Set(t.silent);
    tablesSilent = new Set(t.table_silent);
  });
  es.addEventListener("resync", () => loadAll());
}

// For tests and bench-web: what the page holds and how fast it draws.
window.trishake = {
  points: (id, plot = "rho") => (benches.has(id) ? benches.get(id).plots[plot].data[0].length : 0),
  frames: () => frames,
  benches: () => [...benches.keys()],
  stateSeq: (id) => (benches.has(id) ? benches.get(id).states || 0 : 0),
};

follow();
fetch("/api/config").then((r) => r.json()).then((c) => { abortEnabled = c.abort_enabled === true; })
  .catch((e) => console.warn("trishake-web: /api/config:", e))
  .finally(() => loadAll().catch((e) => console.warn("trishake-web: loading the benches:", e)));
setInterval(refresh, 250);
requestAnimationFrame(draw);
