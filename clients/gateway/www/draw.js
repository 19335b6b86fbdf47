// Drawing for the page: time-series charts and the two robots (planar to scale with arcs; the CDR as a rotatable
// orthographic projection), from the robot's description (GET /v1/robots/NAME) and an answer's pose, actuation
// and bending angles. Geometry as solver/MODELS.md §2.1 (CDR) and §4.1-4.3 (planar) define it. SI units.
'use strict';

const COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];

// Lines of (x, y) points: {label: [[x, y], ...]}; limits: [{y, label}] drawn dashed.
function drawChart(canvas, series, options = {}) {
  const g = canvas.getContext('2d'), w = canvas.width, h = canvas.height, pad = 34;
  g.clearRect(0, 0, w, h);
  const all = Object.values(series).flat();
  const limits = options.limits || [];
  if (!all.length) { g.fillStyle = '#999'; g.fillText(options.empty || 'no data yet', pad, h / 2); return; }
  let x0 = Math.min(...all.map(p => p[0])), x1 = Math.max(...all.map(p => p[0]));
  let y0 = Math.min(0, ...all.map(p => p[1]), ...limits.map(l => l.y));
  let y1 = Math.max(...all.map(p => p[1]), ...limits.map(l => l.y));
  if (x1 === x0) x1 = x0 + 1;
  if (y1 === y0) y1 = y0 + 1;
  const X = x => pad + (x - x0) / (x1 - x0) * (w - pad - 8), Y = y => h - 18 - (y - y0) / (y1 - y0) * (h - 30);
  g.strokeStyle = '#ccc'; g.fillStyle = '#666'; g.font = '10px sans-serif';
  g.beginPath(); g.moveTo(pad, 6); g.lineTo(pad, h - 18); g.lineTo(w - 8, h - 18); g.stroke();
  g.fillText(fmt(y1), 2, 12); g.fillText(fmt(y0), 2, h - 18);
  if (options.xlabel) g.fillText(options.xlabel, w - 60, h - 4);
  limits.forEach(l => {
    g.setLineDash([4, 3]); g.strokeStyle = '#b00';
    g.beginPath(); g.moveTo(pad, Y(l.y)); g.lineTo(w - 8, Y(l.y)); g.stroke(); g.setLineDash([]);
    g.fillStyle = '#b00'; g.fillText(l.label, w - 70, Y(l.y) - 2);
  });
  Object.entries(series).forEach(([label, points], i) => {
    g.strokeStyle = COLOURS[i % COLOURS.length]; g.lineWidth = 1.5; g.beginPath();
    points.forEach((p, k) => (k ? g.lineTo(X(p[0]), Y(p[1])) : g.moveTo(X(p[0]), Y(p[1]))));
    g.stroke(); g.lineWidth = 1;
    g.fillStyle = g.strokeStyle; g.fillText(label, pad + 6 + i * 70, 14);
  });
  if (options.marker !== undefined) {
    g.strokeStyle = '#000'; g.beginPath(); g.moveTo(X(options.marker), 6); g.lineTo(X(options.marker), h - 18); g.stroke();
  }
}

function fmt(v) { return Math.abs(v) >= 100 || v === 0 ? v.toFixed(0) : v.toPrecision(3); }

// ---- planar robot -----------------------------------------------------------------------------------------------
const rot = (a, [x, y]) => [Math.cos(a) * x - Math.sin(a) * y, Math.sin(a) * x + Math.cos(a) * y];
const add = (a, b) => a.map((v, i) => v + b[i]);

// Chain i's segment as points: an arc of length l_C bending by theta from B_i along R(psi_i) y, then the tip
// extension along the end tangent to M_i (MODELS.md §4.2).
function planarChain(d, i, theta) {
  const b = d.base, lc = d.segment.length, lce = d.segment.tip_extension, psi = b.chain_orientations[i];
  const B = [b.radius * Math.cos(b.angles[i]), b.radius * Math.sin(b.angles[i])];
  const pts = [];
  for (let k = 0; k <= 24; ++k) {
    const t = theta * k / 24, s = lc * k / 24;
    const local = Math.abs(theta) < 1e-9 ? [0, s] : [lc * (1 - Math.cos(t)) / theta, lc * Math.sin(t) / theta];
    pts.push(add(B, rot(psi, local)));
  }
  const end = pts[pts.length - 1], M = add(end, rot(psi, [lce * Math.sin(theta), lce * Math.cos(theta)]));
  return { B, arc: pts, M };
}

function drawPlanar(canvas, d, pose, bending, options = {}) {
  const g = canvas.getContext('2d'), w = canvas.width, h = canvas.height;
  if (!options.keep) g.clearRect(0, 0, w, h);
  const scale = Math.min(w, h) / (2.6 * d.base.radius), X = p => [w / 2 + p[0] * scale, h / 2 - p[1] * scale];
  const line = (a, b, colour, width = 2) => {
    g.strokeStyle = colour; g.lineWidth = width; g.beginPath(); g.moveTo(...X(a)); g.lineTo(...X(b)); g.stroke(); g.lineWidth = 1;
  };
  const P = !pose ? [] : [0, 1, 2].map(i => add([pose[0], pose[1]], rot(pose[2], [d.platform.joint_radius * Math.cos(d.platform.joint_angles[i]),
                                                                      d.platform.joint_radius * Math.sin(d.platform.joint_angles[i])])));
  for (let i = 0; i < 3; ++i) {
    const c = planarChain(d, i, bending ? bending[i] : 0);
    g.fillStyle = '#555'; g.fillRect(...X(c.B).map(v => v - 4), 8, 8);
    g.strokeStyle = COLOURS[i]; g.lineWidth = 3; g.beginPath();
    c.arc.forEach((p, k) => (k ? g.lineTo(...X(p)) : g.moveTo(...X(p)))); g.stroke(); g.lineWidth = 1;
    line(c.arc[c.arc.length - 1], c.M, COLOURS[i], 2);
    if (pose) line(c.M, P[i], '#888', 2);
    g.fillStyle = '#000'; g.beginPath(); g.arc(...X(c.M), 3, 0, 7); g.fill();
  }
  if (pose) {
    g.fillStyle = 'rgba(74,144,217,.35)'; g.strokeStyle = '#246'; g.beginPath();
    P.forEach((p, k) => (k ? g.lineTo(...X(p)) : g.moveTo(...X(p)))); g.closePath(); g.fill(); g.stroke();
    g.fillStyle = '#246'; g.beginPath(); g.arc(...X(pose), 3, 0, 7); g.fill();
  }
  g.fillStyle = '#666'; g.fillText('planar, to scale: ' + (0.1 * scale).toFixed(0) + ' px = 100 mm', 8, h - 8);
  return X;
}

// ---- CDR ---------------------------------------------------------------------------------------------------------
// Chain i from its slider S_i = q_i u_i: the proximal joint (length L) bends by theta in the vertical plane
// towards e_i, the tube (length D) follows the end tangent, the distal joint bends back by theta (MODELS.md §2.1).
function cdrChain(d, i, q, theta, pose) {
  const a = d.guideways.inclination, b = d.guideways.azimuths[i], L = d.joints.length, D = d.tube.length;
  const S = [q * Math.cos(a) * Math.cos(b), q * Math.cos(a) * Math.sin(b), q * Math.sin(a)];
  const r = d.platform.attachment_radius[i], phi = d.platform.attachment_angles[i];
  const C = [pose[0] + r * Math.cos(phi), pose[1] + r * Math.sin(phi), pose[2]];
  let delta = Math.atan2(C[1] - S[1], C[0] - S[0]);  // the bending plane: towards the attachment point
  const e = [Math.cos(delta), Math.sin(delta)], pts = [S.slice()];
  let p = S.slice();
  const step = (angle, ds) => { p = [p[0] + Math.sin(angle) * e[0] * ds, p[1] + Math.sin(angle) * e[1] * ds, p[2] - Math.cos(angle) * ds]; pts.push(p); };
  const n = 12;
  for (let k = 0; k < n; ++k) step(theta * (k + 0.5) / n, L / n);
  const tubeStart = pts.length - 1;
  step(theta, D);
  for (let k = 0; k < n; ++k) step(theta * (1 - (k + 0.5) / n), L / n);
  return { S, C, pts, tubeStart, guide: [[0, 0, 0], [0.55 * Math.cos(a) * Math.cos(b), 0.55 * Math.cos(a) * Math.sin(b), 0.55 * Math.sin(a)]] };
}

const view = { yaw: 0.6, pitch: 0.35 };

function drawCdr(canvas, d, pose, actuation, bending) {
  const g = canvas.getContext('2d'), w = canvas.width, h = canvas.height, scale = h / 0.9;
  g.clearRect(0, 0, w, h);
  const project = ([x, y, z]) => {
    const cy = Math.cos(view.yaw), sy = Math.sin(view.yaw), cp = Math.cos(view.pitch), sp = Math.sin(view.pitch);
    const x1 = cy * x - sy * y, y1 = sy * x + cy * y;
    return [w / 2 + x1 * scale, h * 0.62 - (z * cp - y1 * sp) * scale];
  };
  const poly = (pts, colour, width) => {
    g.strokeStyle = colour; g.lineWidth = width; g.beginPath();
    pts.forEach((p, k) => (k ? g.lineTo(...project(p)) : g.moveTo(...project(p)))); g.stroke(); g.lineWidth = 1;
  };
  poly([[-0.15, 0, 0], [0.15, 0, 0]], '#ddd', 1); poly([[0, -0.15, 0], [0, 0.15, 0]], '#ddd', 1);
  for (let i = 0; i < 3; ++i) {
    const c = cdrChain(d, i, actuation ? actuation[i] : d.actuation.min, bending ? bending[i] : 0, pose || [0, 0, -0.3]);
    poly(c.guide, '#bbb', 4);
    poly(c.pts.slice(0, c.tubeStart + 1), COLOURS[i], 3);
    poly(c.pts.slice(c.tubeStart, c.tubeStart + 2), '#777', 5);
    poly(c.pts.slice(c.tubeStart + 1), COLOURS[i], 3);
    g.fillStyle = '#000'; g.beginPath(); g.arc(...project(c.S), 4, 0, 7); g.fill();
    if (pose) poly([c.pts[c.pts.length - 1], c.C], '#f0a', 1);  // the closure gap: zero at a solution
  }
  if (pose) {
    const r = d.platform.attachment_radius, a = d.platform.attachment_angles;
    const ring = [0, 1, 2, 0].map(i => [pose[0] + r[i] * Math.cos(a[i]), pose[1] + r[i] * Math.sin(a[i]), pose[2]]);
    poly(ring, '#246', 3);
  }
  g.fillStyle = '#666'; g.fillText('CDR, orthographic; drag to rotate', 8, h - 8);
}

function drawRobot(canvas, d, pose, actuation, bending) {
  if (!d) return;
  if (d.type === 'cdr') drawCdr(canvas, d, pose, actuation, bending);
  else drawPlanar(canvas, d, pose, bending);
}
