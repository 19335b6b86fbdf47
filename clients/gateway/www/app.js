// The live page of contimo-gateway: the service (server-sent events from /v1/events), jobs, the robots' IK and
// plans (the JSON API under /v1). Plain JS, no build step; draw.js draws.
'use strict';

const state = { robots: {}, history: [], last: null, token: localStorage.getItem('contimo-token') || '', plan: null };
const $ = s => document.querySelector(s);

async function api(method, path, body) {
  const headers = { 'Content-Type': 'application/json' };
  if (state.token) headers.Authorization = 'Bearer ' + state.token;
  const r = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  if (r.status === 401) {
    state.token = prompt('This gateway needs its token') || '';
    localStorage.setItem('contimo-token', state.token);
  }
  let json = null;
  try { json = await r.json(); } catch (e) { json = { error: 'not JSON: HTTP ' + r.status }; }
  return { status: r.status, json };
}

// ---- live service ------------------------------------------------------------------------------------------------
const WINDOW_S = 300;

function opTotals(daemon) {
  const out = {};
  for (const [op, byStatus] of Object.entries(daemon.counts || {}))
    out[op] = Object.values(byStatus).reduce((a, b) => a + b, 0);
  return out;
}

function onLive(ev) {
  const now = ev.time, d = ev.daemons[0];
  $('#conn').textContent = ev.ready ? 'live' : 'daemon down';
  $('#conn').className = 'pill ' + (ev.ready ? 'ok' : 'down');
  if (d) {
    $('#daemon').textContent = `contimod ${d.instance_id} (version ${d.version}), up ${d.uptime_s.toFixed(0)} s, domain ${ev.domain}`;
    // Rates between two status samples, timed by the daemon's uptime (an event may repeat the last sample).
    const totals = opTotals(d), prev = state.last;
    if (!prev || prev.instance !== d.instance_id || d.uptime_s - prev.uptime > 0.5) {
      const rates = {};
      if (prev && prev.instance === d.instance_id)
        for (const [op, n] of Object.entries(totals)) rates[op] = Math.max(0, n - (prev.totals[op] || 0)) / (d.uptime_s - prev.uptime);
      state.last = { time: now, uptime: d.uptime_s, totals, instance: d.instance_id };
      state.history.push({ t: now, rates, latency: d.latency_us });
    }
    while (state.history.length && state.history[0].t < now - WINDOW_S) state.history.shift();
    tiles(d);
  } else {
    $('#daemon').textContent = 'no contimod status on domain ' + ev.domain;
  }
  charts(now);
  jobs(ev.jobs);
}

function tiles(d) {
  const items = [['workers', d.workers], ['queue', `${d.queue_depth} / ${d.queue_capacity}`], ['in flight', d.in_flight],
                 ['Ipopt pool', `${d.ipopt_workers} (${d.ipopt_restarts} restarts)`], ['jobs', `${d.jobs_running} running, ${d.jobs_kept} kept`],
                 ['warm cache', d.warm_cache], ['clients', d.clients], ['unroutable', d.unroutable], ['received', d.received]];
  $('#tiles').innerHTML = items.map(([k, v]) => `<div class="tile" data-key="${k}">${k}<b>${v}</b></div>`).join('');
}

function charts(now) {
  const series = {};
  for (const h of state.history)
    for (const [op, r] of Object.entries(h.rates)) (series[op] = series[op] || []).push([h.t - now, r]);
  for (const op of Object.keys(series)) if (series[op].every(p => p[1] === 0)) delete series[op];
  drawChart($('#rate'), series, { xlabel: 'seconds', empty: 'no requests yet' });
  const sel = $('#lat-op'), ops = new Set();
  state.history.forEach(h => Object.keys(h.latency || {}).forEach(op => ops.add(op)));
  for (const op of ops) if (![...sel.options].some(o => o.value === op)) sel.add(new Option(op, op));
  const op = sel.value, lat = { p50: [], p90: [], p99: [] };
  for (const h of state.history) {
    const l = (h.latency || {})[op];
    if (l && l.samples) for (const k of ['p50', 'p90', 'p99']) lat[k].push([h.t - now, l[k + '_us'] / 1000]);
  }
  drawChart($('#latency'), lat, { xlabel: 'seconds', empty: 'no ' + op + ' requests in the window' });
}

function jobs(list) {
  const body = $('#jobs tbody');
  body.innerHTML = (list || []).map(j => {
    const pct = Math.round(j.progress * 100), live = j.state === 'running' || j.state === 'queued';
    return `<tr id="job-${j.job_id}" data-state="${j.state}"><td>${j.job_id}</td><td>${j.kind}</td><td>${j.robot}</td>` +
           `<td class="state">${j.state}</td><td><div class="bar" data-progress="${pct}"><div style="width:${pct}%"></div></div> ${pct}%</td>` +
           `<td>${j.elapsed_s.toFixed(1)} s</td><td>${live ? `<button class="cancel" data-id="${j.job_id}">cancel</button>` : ''}</td></tr>`;
  }).join('');
  for (const j of list || [])
    if (j.state === 'completed' && !state.shown?.[j.job_id]) showJobPicture(j.job_id);
}

async function showJobPicture(id) {
  (state.shown = state.shown || {})[id] = true;
  const r = await api('GET', `/v1/jobs/${id}?svg=1`);
  if (r.status === 200 && r.json.svg) {
    const res = r.json.result || {};
    const what = res.area_mm2 !== undefined ? `area ${res.area_mm2.toFixed(0)} mm²` :
                 res.runs ? `volume ${(res.runs[0].volume_mm3 / 1e6).toFixed(3)} dm³` : '';
    $('#job-picture').innerHTML = `<p>job ${id}: ${what}</p><img alt="workspace of job ${id}" width="480" src="data:image/svg+xml;base64,${btoa(r.json.svg)}">`;
  }
}

function connect() {
  const url = '/v1/events' + (state.token ? '?access_token=' + encodeURIComponent(state.token) : '');
  const es = new EventSource(url);
  es.onmessage = m => onLive(JSON.parse(m.data));
  es.onerror = () => { $('#conn').textContent = 'reconnecting…'; $('#conn').className = 'pill down'; };
}

// ---- robots and IK -----------------------------------------------------------------------------------------------
async function loadRobots() {
  const r = await api('GET', '/v1/robots');
  if (r.status !== 200) return setTimeout(loadRobots, 1000);
  for (const name of r.json.robots) {
    const d = await api('GET', '/v1/robots/' + name);
    if (d.status === 200) state.robots[name] = d.json;
  }
  document.querySelectorAll('select.robots').forEach(sel => {
    sel.innerHTML = Object.keys(state.robots).map(n => `<option>${n}</option>`).join('');
  });
  $('#plan-robot').value = state.robots.planar ? 'planar' : $('#plan-robot').value;
  robotChanged();
}

function robotChanged() {
  const d = state.robots[$('#ik-robot').value];
  if (!d) return;
  const cdr = d.type === 'cdr';
  $('#pose-label').textContent = cdr ? 'position x, y, z [m]' : 'pose x, y [m], phi [rad]';
  drawRobot($('#robot-view'), d, null, null, null);
}

function triple(text) {
  const v = text.split(',').map(Number);
  return v.length === 3 && v.every(Number.isFinite) ? v : null;
}

async function solveIk(e) {
  e && e.preventDefault();
  const name = $('#ik-robot').value, d = state.robots[name], pose = triple($('#ik-pose').value);
  const out = $('#ik-answer');
  if (!pose) { out.innerHTML = '<p class="error">give three numbers separated by commas</p>'; return; }
  const body = { robot: name };
  body[d.type === 'cdr' ? 'position' : 'pose'] = pose;
  const r = await api('POST', '/v1/ik', body);
  state.ik = r.json;
  if (r.status !== 200 && !r.json.status) { out.innerHTML = `<p class="error" id="ik-status">${r.json.error}</p>`; return; }
  const a = r.json, ok = a.status === 'ok', s = a.singularity || {};
  const v = x => (x || []).map(n => n.toFixed(6)).join(', ');
  const rows = [['status', `<span id="ik-status" class="${ok ? '' : 'refused'}">${a.status}</span>`],
                ['message', a.message || ''], ['actuation [m]', `<span id="ik-actuation">${v(a.actuation)}</span>`],
                ['bending angle [deg]', (a.bending_angle || []).map(t => (t * 180 / Math.PI).toFixed(3)).join(', ')],
                ['1/cond(A)', (s.inverse_condition_a ?? NaN).toFixed(4)], ['min |B|', (s.min_b ?? NaN).toFixed(4)],
                ['det A, det B signs', `${s.det_a_sign}, ${s.det_b_sign}`], ['near singular', s.near_singular],
                ['seed', a.seed_source], ['solve time', a.solve_time_us?.toFixed(1) + ' µs']];
  if (a.limit) rows.splice(2, 0, ['limit', `${a.limit.kind} of chain ${a.limit.chain}: ${a.limit.value.toFixed(4)} not in [${a.limit.lower.toFixed(4)}, ${a.limit.upper.toFixed(4)}]`]);
  out.innerHTML = '<table>' + rows.map(([k, x]) => `<tr><td>${k}</td><td>${x}</td></tr>`).join('') + '</table>';
  drawRobot($('#robot-view'), d, ok || a.status === 'limit_violation' ? a.position || a.pose : null, a.actuation, a.bending_angle);
}

function dragToRotate(canvas) {
  let from = null;
  canvas.addEventListener('mousedown', e => (from = [e.clientX, e.clientY]));
  window.addEventListener('mouseup', () => (from = null));
  canvas.addEventListener('mousemove', e => {
    if (!from) return;
    view.yaw += (e.clientX - from[0]) * 0.01;
    view.pitch = Math.max(-1.5, Math.min(1.5, view.pitch + (e.clientY - from[1]) * 0.01));
    from = [e.clientX, e.clientY];
    const d = state.robots[$('#ik-robot').value], a = state.ik;
    if (d && d.type === 'cdr') drawRobot(canvas, d, a && a.position, a && a.actuation, a && a.bending_angle);
  });
}

// ---- plans -------------------------------------------------------------------------------------------------------
function planSpec(form) {
  if (form.spec.value.trim()) return JSON.parse(form.spec.value);
  const segments = [], third = Number(form.third.value);
  let linking = 'rest_to_rest';
  if (form.line.value.trim()) {
    const [a, b] = form.line.value.split(':').map(triple);
    if (!a || !b) throw new Error('line: FROM:TO, each three numbers');
    segments.push({ line: { from: a, to: b } });
  }
  if (form.circle.value.trim()) {
    const c = triple(form.circle.value);
    if (!c) throw new Error('circle: cx,cy,r');
    segments.push({ circle: { centre: [c[0], c[1]], radius: c[2], third } });
    linking = 'continuous';
  }
  if (!segments.length) throw new Error('give a line, a circle or a spec');
  return { linking, v_max: Number(form.v_max.value), a_max: Number(form.a_max.value), segments };
}

async function plan(e) {
  e.preventDefault();
  const form = e.target, status = $('#plan-status');
  let spec;
  try { spec = planSpec(form); } catch (err) { status.innerHTML = `<span class="error">${err.message}</span>`; return; }
  const r = await api('POST', '/v1/plan', { robot: form.robot.value, spec });
  const t = r.json;
  if (!t.samples) { status.innerHTML = `<span class="error">${t.error || t.message}</span>`; return; }
  status.innerHTML = t.status === 'ok'
    ? `<span id="plan-result">ok: ${t.samples.length} samples, ${t.duration.toFixed(2)} s, ${t.length.toFixed(3)} m</span>`
    : `<span id="plan-result" class="refused">${t.status}: ${t.message}</span>`;
  state.plan = { t, spec, robot: state.robots[form.robot.value], start: performance.now() };
  planPlots();
  if (!state.animating) { state.animating = true; requestAnimationFrame(animate); }
}

function planPlots(at) {
  const { t, spec } = state.plan, s = t.samples;
  const pos = { x: [], y: [], third: [] }, vel = { v: [] }, acc = { a: [] };
  for (const p of s) {
    pos.x.push([p.t, p.pose[0]]); pos.y.push([p.t, p.pose[1]]); pos.third.push([p.t, p.pose[2]]);
    vel.v.push([p.t, p.v]); acc.a.push([p.t, p.a]);
  }
  drawChart($('#plan-position'), pos, { xlabel: 'position vs t [s]', marker: at });
  drawChart($('#plan-velocity'), vel, { xlabel: 'v [m/s] vs t', marker: at, limits: [{ y: spec.v_max, label: 'v_max' }] });
  drawChart($('#plan-acceleration'), acc, { xlabel: 'a [m/s²] vs t', marker: at,
                                            limits: [{ y: spec.a_max, label: 'a_max' }, { y: -(spec.d_max || spec.a_max), label: '-d_max' }] });
}

function animate(now) {
  const p = state.plan;
  if (!p) { state.animating = false; return; }
  const s = p.t.samples, canvas = $('#plan-view'), g = canvas.getContext('2d');
  if (!s.length) {  // refused: the robot at rest, and where (planar: a cross at the failing pose) and why
    drawRobot(canvas, p.robot, null, null, null);
    const f = p.t.failure;
    if (f) {
      g.fillStyle = g.strokeStyle = '#b00';
      g.fillText(`refused at sample ${f.sample} (t = ${f.time.toFixed(2)} s): ${f.kind}`, 10, 20);
      if (p.robot.type === 'planar') {
        const scale = Math.min(canvas.width, canvas.height) / (2.6 * p.robot.base.radius);
        const X = canvas.width / 2 + f.pose[0] * scale, Y = canvas.height / 2 - f.pose[1] * scale;
        g.lineWidth = 2; g.beginPath(); g.moveTo(X - 6, Y - 6); g.lineTo(X + 6, Y + 6); g.moveTo(X + 6, Y - 6); g.lineTo(X - 6, Y + 6); g.stroke(); g.lineWidth = 1;
      }
    }
    state.animating = false;
    return;
  }
  const duration = s[s.length - 1].t, time = ((now - p.start) / 1000) % Math.max(duration, 0.1);
  let k = 0;
  while (k + 1 < s.length && s[k + 1].t <= time) ++k;
  const cur = s[k];
  drawRobot(canvas, p.robot, cur.pose, cur.actuation, cur.bending_angle);
  // The path from above, in the robot's frame (planar: to the same scale).
  g.strokeStyle = '#d62728'; g.lineWidth = 1.5; g.beginPath();
  if (p.robot.type === 'planar') {
    const scale = Math.min(canvas.width, canvas.height) / (2.6 * p.robot.base.radius);
    s.forEach((q, i) => { const X = canvas.width / 2 + q.pose[0] * scale, Y = canvas.height / 2 - q.pose[1] * scale; i ? g.lineTo(X, Y) : g.moveTo(X, Y); });
  }
  g.stroke(); g.lineWidth = 1;
  g.fillStyle = '#000'; g.fillText(`t = ${cur.t.toFixed(2)} s, sample ${k}`, 10, 16);
  canvas.dataset.sample = k;
  if (k % 5 === 0) planPlots(cur.t);
  requestAnimationFrame(animate);
}

// ---- wiring ------------------------------------------------------------------------------------------------------
window.addEventListener('DOMContentLoaded', () => {
  $('#ik-form').addEventListener('submit', solveIk);
  $('#ik-robot').addEventListener('change', robotChanged);
  $('#plan-form').addEventListener('submit', plan);
  $('#lat-op').addEventListener('change', () => charts(state.last ? state.last.time : 0));
  $('#job-form').addEventListener('submit', async e => {
    e.preventDefault();
    const f = e.target;
    const r = await api('POST', '/v1/jobs', { kind: 'workspace', robot: f.robot.value, resolution: Number(f.resolution.value), phi: Number(f.phi.value) });
    $('#job-error').textContent = r.status === 202 ? '' : r.json.error;
  });
  $('#jobs').addEventListener('click', async e => {
    if (!e.target.classList.contains('cancel')) return;
    e.target.disabled = true;
    await api('DELETE', '/v1/jobs/' + e.target.dataset.id);
  });
  dragToRotate($('#robot-view'));
  connect();
  loadRobots();
});
