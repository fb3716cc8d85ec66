// The collbing viewer: replays a trace (collbing view) or follows a live run (collbing run
// --serve). Everything shown is rebuilt from the trace records (docs/trace.md, schema 2).
'use strict';

const SCHEMA = 2;
const COLOURS = {
  floor: 'rgb(236,233,224)', wall: 'rgb(64,64,64)', cell: 'rgb(214,208,192)',
  cellLine: 'rgb(90,84,72)', A: 'rgb(230,159,0)', B: 'rgb(0,114,178)', C: 'rgb(0,158,115)',
  unknown: 'rgb(150,150,150)', SearcherAgent: 'rgb(240,228,66)', ACAgent: 'rgb(204,121,167)',
  BAgent: 'rgb(86,180,233)', failed: 'rgb(160,160,160)', outline: 'rgb(30,30,30)',
  message: 'rgba(40,40,40,0.35)', lost: 'rgba(213,94,0,0.9)', select: 'rgb(220,0,80)',
};

const $ = (id) => document.getElementById(id);

// --- the trace ---------------------------------------------------------------------------
const T = {
  mode: 'replay',
  records: [],       // every record, in trace order
  ends: [],          // ends[t]: index just past the last record with turn <= t
  maxTurn: 0,
  scene: null,
  start: null,
  names: [],         // robot names, in id order
  index: new Map(),  // name -> robot id
  poses: [],         // {turn, robots, blocks}
  jumps: { auction: [], failure: [], overlap: [] },
  final: null,       // "complete" / "incomplete" record
  msgs: [],          // send and lost records, in trace order
  msgFirst: [],      // msgFirst[t]: index in msgs of turn t's first one (if any)
};

class TraceError extends Error {}

function addRecord(rec, lineNo) {
  if (typeof rec !== 'object' || rec === null || Array.isArray(rec)) {
    throw new TraceError(`line ${lineNo}: a record must be a JSON object`);
  }
  if (!Number.isInteger(rec.turn) || typeof rec.type !== 'string') {
    throw new TraceError(`line ${lineNo}: a record needs a whole-number "turn" and a "type"`);
  }
  const n = T.records.length;
  if (n === 0) {
    if (rec.type !== 'start') {
      throw new TraceError(`line 1: a trace starts with a "start" record, found "${rec.type}"`);
    }
    if (rec.schema !== SCHEMA) {
      throw new TraceError(`line 1: trace schema ${rec.schema === undefined ? '1 (no "schema")' : rec.schema}` +
        `; this viewer reads schema ${SCHEMA}: record the run again with this collbing`);
    }
    T.start = rec;
  } else if (rec.turn < T.records[n - 1].turn) {
    throw new TraceError(`line ${lineNo}: turn ${rec.turn} after turn ${T.records[n - 1].turn}: records must be in turn order`);
  }
  if (rec.type === 'scene') {
    if (!rec.arena || !Array.isArray(rec.robots) || !Array.isArray(rec.structures)) {
      throw new TraceError(`line ${lineNo}: the scene record lacks arena, robots or structures`);
    }
    T.scene = rec;
    T.names = rec.robots.map((r) => r.name);
    T.names.forEach((name, i) => T.index.set(name, i));
  } else if (rec.type === 'poses') {
    if (!T.scene) throw new TraceError(`line ${lineNo}: poses before the scene record`);
    if (!Array.isArray(rec.robots) || rec.robots.length !== 3 * T.names.length) {
      throw new TraceError(`line ${lineNo}: poses record with ${rec.robots && rec.robots.length} robot numbers, expected ${3 * T.names.length}`);
    }
    T.poses.push(rec);
  } else if (rec.type === 'send' && rec.message === 'Auction') {
    pushJump('auction', rec.turn);
  } else if (rec.type === 'fail' || rec.type === 'recover') {
    pushJump('failure', rec.turn);
  } else if (rec.type === 'overlap') {
    pushJump('overlap', rec.turn);
  } else if (rec.type === 'complete' || rec.type === 'incomplete') {
    T.final = rec;
  }
  for (let t = T.ends.length; t < rec.turn; ++t) T.ends[t] = n;
  T.ends[rec.turn] = n + 1;
  if (rec.type === 'send' || rec.type === 'lost') {
    // Message records by turn, so drawing a turn's messages skips its other records.
    if (T.msgFirst[rec.turn] === undefined) T.msgFirst[rec.turn] = T.msgs.length;
    T.msgs.push(rec);
  }
  T.maxTurn = rec.turn;
  T.records.push(rec);
}

function pushJump(kind, turn) {
  const list = T.jumps[kind];
  if (list.length === 0 || list[list.length - 1] !== turn) list.push(turn);
}

function parseLines(text, firstLineNo) {
  const lines = text.split('\n');
  let lineNo = firstLineNo;
  for (const line of lines) {
    if (line.trim() !== '') {
      let rec;
      try {
        rec = JSON.parse(line);
      } catch (e) {
        throw new TraceError(`line ${lineNo}: not JSON (${e.message}): ${line.slice(0, 80)}`);
      }
      addRecord(rec, lineNo);
    }
    ++lineNo;
  }
  return lineNo;
}

// --- the model at the cursor: what every robot believes after turn `turn` --------------------
function newRobotModel() {
  return {
    failed: false, task: '', stage: '', goals: new Map(), tasks: new Map(), agents: null,
    self: '', auctions: new Map(), changed: 0,
  };
}

const M = { turn: -1, next: 0, robots: [], tick: 0 };

function resetModel() {
  M.turn = -1;
  M.next = 0;
  M.robots = T.names.map(() => newRobotModel());
}

function robotOf(name) {
  const i = T.index.get(name);
  return i === undefined ? null : M.robots[i];
}

function apply(rec) {
  let r;
  switch (rec.type) {
    case 'goal':
      r = robotOf(rec.robot);
      if (!r) return;
      if (rec.goal !== undefined) {
        r.goals.set(rec.id, { id: rec.id, label: rec.goal, parent: rec.parent, state: rec.state, params: rec.params || {} });
      } else {
        const g = r.goals.get(rec.id);
        if (g) g.state = rec.state;
      }
      r.changed = ++M.tick;
      break;
    case 'task_state':
      r = robotOf(rec.robot);
      if (!r) return;
      r.tasks.set(rec.task, { state: rec.to, by: rec.by || '' });
      if (rec.to === 'SelfAuctioned') r.auctions.set(rec.task, { turn: rec.turn, bids: new Map() });
      else r.auctions.delete(rec.task);
      r.changed = ++M.tick;
      break;
    case 'send':
      if (rec.message === 'Auction') {
        r = robotOf(rec.from);
        if (r && r.auctions.has(rec.task)) r.auctions.get(rec.task).own = rec.cost;
      } else if (rec.message === 'Bid' && rec.to) {
        r = robotOf(rec.to);
        const a = r && r.auctions.get(rec.task);
        if (a) { a.bids.set(rec.from, rec.cost); r.changed = ++M.tick; }
      }
      break;
    case 'stage':
      r = robotOf(rec.robot);
      if (!r) return;
      r.task = rec.task;
      r.stage = rec.stage;
      r.changed = ++M.tick;
      break;
    case 'fail':
    case 'recover':
      r = robotOf(rec.robot);
      if (!r) return;
      r.failed = rec.type === 'fail';
      r.changed = ++M.tick;
      break;
    case 'agents':
      r = robotOf(rec.robot);
      if (!r) return;
      r.agents = { turn: rec.turn, models: rec.models };
      r.self = rec.self;
      r.changed = ++M.tick;
      break;
    default:
      break;
  }
}

function seek(turn) {
  turn = Math.max(0, Math.min(turn, T.maxTurn));
  if (turn < M.turn) resetModel();
  const end = T.ends[turn] === undefined ? T.records.length : T.ends[turn];
  for (; M.next < end; ++M.next) apply(T.records[M.next]);
  M.turn = turn;
}

// Robot and block poses at `turn`, interpolated between poses records.
function posesAt(turn) {
  const P = T.poses;
  if (P.length === 0) return null;
  let lo = 0, hi = P.length - 1;
  if (turn <= P[0].turn) return { robots: P[0].robots, blocks: P[0].blocks, exact: turn === P[0].turn };
  if (turn >= P[hi].turn) return { robots: P[hi].robots, blocks: P[hi].blocks, exact: turn === P[hi].turn };
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (P[mid].turn <= turn) lo = mid; else hi = mid;
  }
  const a = P[lo], b = P[hi];
  if (a.turn === turn) return { robots: a.robots, blocks: a.blocks, exact: true };
  const f = (turn - a.turn) / (b.turn - a.turn);
  const robots = new Array(a.robots.length);
  for (let i = 0; i < a.robots.length; i += 3) {
    robots[i] = a.robots[i] + (b.robots[i] - a.robots[i]) * f;
    robots[i + 1] = a.robots[i + 1] + (b.robots[i + 1] - a.robots[i + 1]) * f;
    let dh = b.robots[i + 2] - a.robots[i + 2];
    const twoPi = 2000 * Math.PI;
    dh -= Math.round(dh / twoPi) * twoPi;
    robots[i + 2] = a.robots[i + 2] + dh * f;
  }
  return { robots, blocks: f < 0.5 ? a.blocks : b.blocks, exact: false };
}

// --- view: canvas, zoom and pan -------------------------------------------------------------
const V = { scale: 20, ox: 0, oy: 0, dpr: 1, width: 0, height: 0, fitted: false };
const canvas = $('arena');
const ctx = canvas.getContext('2d');

function resize() {
  V.dpr = window.devicePixelRatio || 1;
  V.width = canvas.clientWidth;
  V.height = canvas.clientHeight;
  canvas.width = Math.round(V.width * V.dpr);
  canvas.height = Math.round(V.height * V.dpr);
  if (!V.fitted) fit();
  dirty = true;
}

function fit() {
  if (!T.scene) return;
  const a = T.scene.arena;
  const margin = a.wall + 1;
  V.scale = Math.min(V.width / (a.width + 2 * margin), V.height / (a.height + 2 * margin));
  V.ox = (V.width - a.width * V.scale) / 2;
  V.oy = (V.height + a.height * V.scale) / 2;
  V.fitted = true;
  dirty = true;
}

// World metres (y up) to CSS pixels of the canvas (y down).
function toScreen(x, y) { return [V.ox + x * V.scale, V.oy - y * V.scale]; }
function toWorld(px, py) { return [(px - V.ox) / V.scale, (V.oy - py) / V.scale]; }

let dragging = null;
canvas.addEventListener('mousedown', (e) => { dragging = { x: e.clientX, y: e.clientY, moved: false }; });
window.addEventListener('mouseup', (e) => {
  if (dragging && !dragging.moved) clickAt(e);
  dragging = null;
});
window.addEventListener('mousemove', (e) => {
  if (!dragging) return;
  const dx = e.clientX - dragging.x, dy = e.clientY - dragging.y;
  if (Math.abs(dx) + Math.abs(dy) > 3) dragging.moved = true;
  if (dragging.moved) {
    V.ox += dx; V.oy += dy; dragging.x = e.clientX; dragging.y = e.clientY; dirty = true;
  }
});
canvas.addEventListener('wheel', (e) => {
  e.preventDefault();
  const rect = canvas.getBoundingClientRect();
  const px = e.clientX - rect.left, py = e.clientY - rect.top;
  const [wx, wy] = toWorld(px, py);
  V.scale *= Math.exp(-e.deltaY * 0.0015);
  V.scale = Math.max(0.2, Math.min(V.scale, 400));
  V.ox = px - wx * V.scale;
  V.oy = py + wy * V.scale;
  dirty = true;
}, { passive: false });

function clickAt(e) {
  if (!T.scene) return;
  const rect = canvas.getBoundingClientRect();
  const [wx, wy] = toWorld(e.clientX - rect.left, e.clientY - rect.top);
  const p = posesAt(M.turn);
  if (!p) return;
  const rad = T.scene.robot_radius;
  let best = -1, bestD = (rad * 1.6) ** 2;
  for (let i = 0; i < T.names.length; ++i) {
    const dx = p.robots[3 * i] / 1000 - wx, dy = p.robots[3 * i + 1] / 1000 - wy;
    const d = dx * dx + dy * dy;
    if (d < bestD) { bestD = d; best = i; }
  }
  if (best >= 0) select(e.shiftKey ? 1 : 0, T.names[best]);
}

// --- drawing -----------------------------------------------------------------------------
let dirty = true;
let labelBoxes = [];  // the labels drawn last, in screen pixels (window.collbingViewer.labels())
const shown = { messages: true, sonar: false, labels: true };

function draw() {
  ctx.setTransform(V.dpr, 0, 0, V.dpr, 0, 0);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, V.width, V.height);
  if (!T.scene) return;
  const s = T.scene, a = s.arena, k = V.scale;
  // Walls, then the floor.
  let [x0, y0] = toScreen(-a.wall, a.height + a.wall);
  ctx.fillStyle = COLOURS.wall;
  ctx.fillRect(x0, y0, (a.width + 2 * a.wall) * k, (a.height + 2 * a.wall) * k);
  [x0, y0] = toScreen(0, a.height);
  ctx.fillStyle = COLOURS.floor;
  ctx.fillRect(x0, y0, a.width * k, a.height * k);
  // Static obstacles (optional in the scene record): drawn as walls.
  ctx.fillStyle = COLOURS.wall;
  for (const [ox0, oy0, ox1, oy1] of s.obstacles || []) {
    const [px, py] = toScreen(ox0, oy1);
    ctx.fillRect(px, py, (ox1 - ox0) * k, (oy1 - oy0) * k);
  }
  // Structures and their cells: one path for all cells, filled and stroked once.
  ctx.lineWidth = 1;
  ctx.font = '12px system-ui, sans-serif';
  ctx.beginPath();
  for (const st of s.structures) {
    const h = st.cell_size / 2;
    for (let c = 0; c < st.cells; ++c) {
      const cx = st.origin[0] + st.direction[0] * st.cell_size * c;
      const cy = st.origin[1] + st.direction[1] * st.cell_size * c;
      const [px, py] = toScreen(cx - h, cy + h);
      ctx.rect(px, py, st.cell_size * k, st.cell_size * k);
    }
  }
  ctx.fillStyle = COLOURS.cell;
  ctx.fill();
  ctx.strokeStyle = COLOURS.cellLine;
  if (k * s.structures[0].cell_size > 3) ctx.stroke();
  ctx.fillStyle = COLOURS.cellLine;
  for (const st of s.structures) {
    const [lx, ly] = toScreen(st.origin[0] - st.cell_size / 2, st.origin[1] - st.cell_size / 2);
    ctx.fillText(st.name, lx, ly + 13);
  }
  const p = posesAt(M.turn);
  if (!p) return;
  // Blocks: colour by type once found, grey before; a white frame while held. One path per
  // colour; corners computed here rather than by canvas transforms (700 blocks stay cheap).
  const bs = s.block_size, w = bs * k, half = bs / 2;
  const onScreen = (px, py, m) => px > -m && py > -m && px < V.width + m && py < V.height + m;
  const paths = new Map();
  const held = [];
  const letters = [];
  for (let i = 0; i < s.blocks.length; ++i) {
    const bx = p.blocks[4 * i] / 1000, by = p.blocks[4 * i + 1] / 1000;
    const ang = p.blocks[4 * i + 2] / 1000, flags = p.blocks[4 * i + 3];
    const [px, py] = toScreen(bx, by);
    if (!onScreen(px, py, w)) continue;
    const key = (flags & 1) ? s.blocks[i] : 'unknown';
    if (!paths.has(key)) paths.set(key, new Path2D());
    const path = paths.get(key);
    const c = Math.cos(ang) * half * k, d = Math.sin(ang) * half * k;
    // Corners of the square rotated by `ang` (screen y points down).
    path.moveTo(px + c - d, py - d - c);
    path.lineTo(px - c - d, py + d - c);
    path.lineTo(px - c + d, py + d + c);
    path.lineTo(px + c + d, py - d + c);
    path.closePath();
    if (flags & 2) held.push([px, py]);
    if (w > 9) letters.push([px, py, (flags & 1) ? s.blocks[i] : '?']);
  }
  ctx.lineWidth = 1;
  ctx.strokeStyle = COLOURS.outline;
  for (const [key, path] of paths) {
    ctx.fillStyle = COLOURS[key];
    ctx.fill(path);
    if (w > 4) ctx.stroke(path);
  }
  if (held.length) {
    ctx.beginPath();
    for (const [px, py] of held) ctx.rect(px - w / 2 - 1, py - w / 2 - 1, w + 2, w + 2);
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 2;
    ctx.stroke();
  }
  if (letters.length) {
    ctx.fillStyle = '#fff';
    ctx.font = `bold ${Math.min(14, w * 0.7) | 0}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    for (const [px, py, t] of letters) ctx.fillText(t, px, py);
    ctx.textAlign = 'start';
    ctx.textBaseline = 'alphabetic';
  }
  const rad = s.robot_radius;
  const pos = (i) => [p.robots[3 * i] / 1000, p.robots[3 * i + 1] / 1000];
  const r = Math.max(rad * k, 1.5);
  // Screen positions of the robots in view (null for the others).
  const screen = T.names.map((_, i) => {
    const q = toScreen(...pos(i));
    return onScreen(q[0], q[1], r + 40) ? q : null;
  });
  if (shown.sonar && s.sonar) {
    const sonar = new Path2D();
    const sr = s.sonar.range * k;
    for (let i = 0; i < T.names.length; ++i) {
      if (M.robots[i].failed || !screen[i]) continue;
      const [px, py] = screen[i];
      sonar.moveTo(px + sr, py);
      sonar.arc(px, py, sr, 0, 2 * Math.PI);
    }
    ctx.strokeStyle = 'rgba(106,90,205,0.35)';
    ctx.lineWidth = 1;
    ctx.stroke(sonar);
  }
  if (shown.messages) drawMessages(pos, rad);
  // Robots: one path per colour keeps 600 robots cheap.
  const groups = new Map();
  for (let i = 0; i < T.names.length; ++i) {
    if (!screen[i]) continue;
    const key = M.robots[i].failed ? 'failed' : s.robots[i].type;
    if (!groups.has(key)) groups.set(key, new Path2D());
    const [px, py] = screen[i];
    const path = groups.get(key);
    path.moveTo(px + r, py);
    path.arc(px, py, r, 0, 2 * Math.PI);
  }
  ctx.strokeStyle = COLOURS.outline;
  ctx.lineWidth = 1;
  for (const [key, path] of groups) {
    // An agent type without a colour of its own (foraging's Collector) is drawn as a searcher,
    // as the frames draw it.
    ctx.fillStyle = COLOURS[key] || COLOURS.SearcherAgent;
    ctx.fill(path);
    if (r > 3) ctx.stroke(path);
  }
  // Headings, failure crosses.
  ctx.beginPath();
  for (let i = 0; i < T.names.length; ++i) {
    if (!screen[i]) continue;
    const [px, py] = screen[i];
    const h = p.robots[3 * i + 2] / 1000;
    if (r > 2) {
      ctx.moveTo(px, py);
      ctx.lineTo(px + Math.cos(h) * r * 1.3, py - Math.sin(h) * r * 1.3);
    }
    if (M.robots[i].failed) {
      ctx.moveTo(px - r, py - r); ctx.lineTo(px + r, py + r);
      ctx.moveTo(px + r, py - r); ctx.lineTo(px - r, py + r);
    }
  }
  ctx.strokeStyle = COLOURS.outline;
  ctx.lineWidth = r > 4 ? 2 : 1;
  ctx.stroke();
  // Selection rings.
  sel.forEach((name, slot) => {
    const i = T.index.get(name);
    if (i === undefined) return;
    const [px, py] = toScreen(...pos(i));
    ctx.beginPath();
    ctx.arc(px, py, r + 4, 0, 2 * Math.PI);
    ctx.strokeStyle = COLOURS.select;
    ctx.lineWidth = 2;
    ctx.stroke();
    ctx.fillStyle = COLOURS.select;
    ctx.font = 'bold 12px system-ui, sans-serif';
    ctx.fillText(slot === 0 ? 'L' : 'R', px + r + 5, py - r - 2);
  });
  // Labels: name and stage, only when robots are big enough to tell apart. Each label takes the
  // first of six places round its robot that overlaps no label placed before it; the selected
  // robots go first, and a label with no free place is left out (zoom in to see it).
  labelBoxes = [];
  if (shown.labels && r >= 6) {
    ctx.font = '11px system-ui, sans-serif';
    const order = [];
    for (const name of sel) {
      const i = T.index.get(name);
      if (i !== undefined && screen[i]) order.push(i);
    }
    for (let i = 0; i < T.names.length; ++i) {
      if (screen[i] && !sel.includes(T.names[i])) order.push(i);
    }
    const h = 13;
    const free = (x, y, w) => labelBoxes.every((b) =>
      x >= b.x + b.w || b.x >= x + w || y >= b.y + b.h || b.y >= y + h);
    for (const i of order) {
      const [px, py] = screen[i];
      const m = M.robots[i];
      const text = m.failed ? `${T.names[i]} (failed)` :
        (m.task ? `${T.names[i]}: ${shortTask(m.task)}${m.stage ? ' / ' + m.stage : ''}` : T.names[i]);
      const w = ctx.measureText(text).width + 4;
      const places = [
        [px + r + 2, py + 2], [px + r + 2, py - h - 2], [px - r - 2 - w, py + 2],
        [px - r - 2 - w, py - h - 2], [px - w / 2, py + r + 2], [px - w / 2, py - r - h - 2],
      ];
      const at = places.find(([x, y]) => free(x, y, w));
      if (!at) continue;
      labelBoxes.push({ robot: T.names[i], x: at[0], y: at[1], w, h });
      ctx.fillStyle = 'rgba(255,255,255,0.75)';
      ctx.fillRect(at[0], at[1], w, h);
      ctx.fillStyle = '#191919';
      ctx.fillText(text, at[0] + 2, at[1] + 10);
    }
  }
}

function shortTask(id) {
  const i = id.indexOf('(');
  return i < 0 ? id : id.slice(0, i);
}

// Messages sent in the last turn: a line to the recipient, a ring round a broadcaster; lost
// copies (recorded when the radio delivers, one turn later) dashed.
function drawMessages(pos, rad) {
  const t = M.turn;
  const k = V.scale;
  const ring = Math.max(rad * 2.2 * k, 4);
  const sent = new Path2D(), lost = new Path2D();
  const first = T.msgFirst[t];
  for (let n = first === undefined ? T.msgs.length : first; n < T.msgs.length; ++n) {
    const rec = T.msgs[n];
    if (rec.turn !== t) break;
    if (rec.type === 'send') {
      const a = T.index.get(rec.from);
      if (a === undefined) continue;
      const [ax, ay] = toScreen(...pos(a));
      if (rec.to) {
        const b = T.index.get(rec.to);
        if (b === undefined) continue;
        const [bx, by] = toScreen(...pos(b));
        sent.moveTo(ax, ay); sent.lineTo(bx, by);
      } else {
        sent.moveTo(ax + ring, ay);
        sent.arc(ax, ay, ring, 0, 2 * Math.PI);
      }
    } else if (rec.type === 'lost') {
      const a = T.index.get(rec.from), b = T.index.get(rec.to);
      if (a === undefined || b === undefined) continue;
      const [ax, ay] = toScreen(...pos(a));
      const [bx, by] = toScreen(...pos(b));
      lost.moveTo(ax, ay); lost.lineTo(bx, by);
    }
  }
  ctx.lineWidth = 1;
  ctx.strokeStyle = COLOURS.message;
  ctx.stroke(sent);
  ctx.strokeStyle = COLOURS.lost;
  ctx.setLineDash([5, 4]);
  ctx.stroke(lost);
  ctx.setLineDash([]);
}

// --- organization panels ---------------------------------------------------------------------
const sel = ['', ''];
const panelDrawn = [{ key: '' }, { key: '' }];

function select(slot, name) {
  sel[slot] = name;
  $(slot === 0 ? 'pick-a' : 'pick-b').value = name;
  panelDrawn[0].key = panelDrawn[1].key = panelDrawn[0].beliefs = panelDrawn[1].beliefs = '';
  dirty = true;
}

function esc(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
}

function paramsText(params) {
  const keys = Object.keys(params);
  return keys.length ? '(' + keys.map((k) => `${k}=${params[k]}`).join(', ') + ')' : '';
}

// Messages in and out of `name`, newest first, found by walking back from the cursor.
function lastMessages(name, limit) {
  const out = [], inn = [];
  const end = T.ends[M.turn] === undefined ? T.records.length : T.ends[M.turn];
  const lostTo = new Set();
  for (let n = end - 1; n >= 0 && (out.length < limit || inn.length < limit) && n > end - 200000; --n) {
    const r = T.records[n];
    if (r.type === 'lost' && r.to === name) lostTo.add(`${r.turn - 1}|${r.from}|${r.message}|${r.task}`);
    if (r.type !== 'send') continue;
    if (r.from === name) {
      if (out.length < limit) out.push(r);
    } else if ((!r.to || r.to === name) && inn.length < limit && r.turn < M.turn) {
      if (!lostTo.has(`${r.turn}|${r.from}|${r.message}|${r.task}`)) inn.push(r);
    }
  }
  return { out, inn };
}

function msgLine(r, who) {
  const cost = r.cost !== undefined ? ` cost ${(+r.cost).toFixed(2)}` : '';
  return `<div>${r.turn} ${esc(who)} <b>${esc(r.message)}</b> ${esc(shortTask(r.task))}${esc(r.task.slice(shortTask(r.task).length))}${cost}</div>`;
}

function goalTreeHtml(m, other) {
  if (m.goals.size === 0) return '<div class="none">no goal tree (this allocator keeps none, or not started)</div>';
  const kids = new Map();
  for (const g of m.goals.values()) {
    const p = g.parent;
    if (!kids.has(p)) kids.set(p, []);
    kids.get(p).push(g);
  }
  // Instance ids and numbers follow each replica's creation order: goals are matched across
  // robots by goal name and parameters, as task ids match.
  const identity = (g) => g.label.replace(/\[\d+\]$/, '') + paramsText(g.params);
  const others = new Map();
  if (other) for (const g of other.goals.values()) others.set(identity(g), g);
  let html = '';
  const walk = (parent, depth) => {
    for (const g of kids.get(parent) || []) {
      const o = other && others.get(identity(g));
      const differs = other && (!o || o.state !== g.state);
      html += `<div class="g${differs ? ' diff' : ''}" data-goal="${g.id}" style="padding-left:${depth * 14}px">` +
        `${esc(g.label)} <span class="st ${g.state}">${g.state}</span> <span class="params">${esc(paramsText(g.params))}</span></div>`;
      walk(g.id, depth + 1);
    }
  };
  walk(-1, 0);
  return html;
}

function renderPanel(slot) {
  const name = sel[slot];
  const el = $(slot === 0 ? 'org-a' : 'org-b');
  const i = T.index.get(name);
  if (i === undefined) {
    if (panelDrawn[slot].key !== 'none') {
      el.innerHTML = '<div class="none">Click a robot, or pick one above' + (slot ? ' (shift-click puts it here)' : '') + '.</div>';
      panelDrawn[slot].key = 'none';
    }
    return;
  }
  const m = M.robots[i];
  const otherName = sel[1 - slot];
  const oi = T.index.get(otherName);
  const other = oi === undefined ? null : M.robots[oi];
  const beliefs = `${name}|${m.changed}|${other ? other.changed : ''}|${otherName}`;
  const key = `${beliefs}|${M.turn}`;
  const drawn = panelDrawn[slot];
  if (drawn.key === key) return;
  // While playing, a panel whose beliefs did not change (only the turn: position, messages) is
  // redrawn at most 4 times a second: a robot of a large team has hundreds of goals.
  const now = performance.now();
  if (drawn.beliefs === beliefs && now - (drawn.at || 0) < 250) return;
  drawn.key = key;
  drawn.beliefs = beliefs;
  drawn.at = now;
  const def = T.scene.robots[i];
  const p = posesAt(M.turn);
  const x = p ? (p.robots[3 * i] / 1000).toFixed(2) : '?', y = p ? (p.robots[3 * i + 1] / 1000).toFixed(2) : '?';
  let html = `<h2>${esc(name)} <small>${esc(def.type)}</small></h2>`;
  html += `<div>${m.failed ? '<b style="color:#b71c1c">FAILED</b>' : 'alive'} at (${x}, ${y}); ` +
    `plan: <b data-field="task">${esc(m.task ? shortTask(m.task) : 'none')}</b>` +
    `${m.stage ? ' / stage <b data-field="stage">' + esc(m.stage) + '</b>' : ''}; self ${esc(m.self || '?')}</div>`;
  html += `<div class="none">capabilities: ${esc(def.capabilities.join(', '))}</div>`;
  html += `<h3>goal tree (own replica)</h3><div class="goals" data-robot="${esc(name)}">${goalTreeHtml(m, other)}</div>`;
  html += '<h3>task models</h3>';
  if (m.tasks.size === 0) html += '<div class="none">none yet</div>';
  else {
    html += '<table><tr><th>task</th><th>state</th></tr>';
    for (const [task, v] of m.tasks) {
      const o = other && other.tasks.get(task);
      const differs = other && (!o || o.state !== v.state || o.by !== v.by);
      html += `<tr class="${differs ? 'diff' : ''}"><td>${esc(task)}</td><td>${esc(v.state)}${v.by ? '(' + esc(v.by) + ')' : ''}</td></tr>`;
    }
    html += '</table>';
  }
  html += '<h3>open auctions</h3>';
  if (m.auctions.size === 0) html += '<div class="none">none</div>';
  for (const [task, a] of m.auctions) {
    const bids = [...a.bids].map(([who, c]) => `${esc(who)} ${(+c).toFixed(2)}`).join(', ');
    html += `<div>${esc(task)} since turn ${a.turn}: own ${a.own !== undefined ? (+a.own).toFixed(2) : '?'}; bids: ${bids || 'none yet'}</div>`;
  }
  html += '<h3>agent models</h3>';
  if (!m.agents) html += `<div class="none">${T.names.length > 64 ? 'not recorded for teams over 64 robots' : 'none recorded yet'}</div>`;
  else {
    html += `<div class="none">as of turn ${m.agents.turn}</div><table><tr><th>agent</th><th>state</th><th>believed at</th><th>task</th><th>heard</th></tr>`;
    for (const [id, state, ax, ay, task, heard] of m.agents.models) {
      html += `<tr><td>${esc(id)}</td><td>${esc(state)}</td><td>(${(ax / 1000).toFixed(1)}, ${(ay / 1000).toFixed(1)})</td><td>${esc(shortTask(task))}</td><td>${heard}</td></tr>`;
    }
    html += '</table>';
  }
  const msgs = lastMessages(name, 8);
  html += '<h3>last messages out</h3><div class="msgs">' + (msgs.out.map((r) => msgLine(r, r.to ? '→ ' + r.to : '→ all')).join('') || '<span class="none">none</span>') + '</div>';
  html += '<h3>last messages in</h3><div class="msgs">' + (msgs.inn.map((r) => msgLine(r, '← ' + r.from)).join('') || '<span class="none">none</span>') + '</div>';
  el.innerHTML = html;
}

function fillPickers() {
  for (const id of ['pick-a', 'pick-b']) {
    const s = $(id);
    s.innerHTML = '<option value="">(none)</option>' + T.names.map((n) => `<option>${esc(n)}</option>`).join('');
    s.onchange = () => select(id === 'pick-a' ? 0 : 1, s.value);
  }
}

// --- playback ------------------------------------------------------------------------------
const P = { playing: false, speed: 10, last: 0, acc: 0, live: null };

function setTurn(turn) {
  seek(turn);
  $('turn').textContent = M.turn;
  $('timeline').value = M.turn;
  dirty = true;
}

function frame(now) {
  if (P.playing && T.mode === 'replay') {
    const dt = Math.min(0.25, (now - P.last) / 1000);
    if (P.speed === 0) {
      setTurn(M.turn + T.scene.pose_period);
    } else {
      P.acc += dt * P.speed / T.scene.turn_seconds;
      const whole = Math.floor(P.acc);
      if (whole > 0) { P.acc -= whole; setTurn(M.turn + whole); }
    }
    if (M.turn >= T.maxTurn) P.playing = false;
  }
  P.last = now;
  if (dirty) {
    dirty = false;
    draw();
    publish();
  }
  renderPanel(0);
  renderPanel(1);
  requestAnimationFrame(frame);
}

function control(command, value) {
  if (T.mode === 'live') {
    const body = new URLSearchParams({ command, value: value === undefined ? '' : String(value) });
    fetch('/control', { method: 'POST', body }).then((r) => r.json()).then(liveStatus).catch(() => {});
    return;
  }
  if (command === 'start') { P.playing = true; P.acc = 0; }
  else if (command === 'pause') P.playing = false;
  else if (command === 'step') { P.playing = false; setTurn(M.turn + 1); }
  else if (command === 'speed') P.speed = value;
  dirty = true;
}

function liveStatus(s) {
  if (!P.live) {
    // The page's speed menu starts at the run's speed (collbing run --speed).
    const option = [...$('speed').options].find((o) => +o.value === s.speed);
    if (option) $('speed').value = option.value;
  }
  P.live = s;
  // Turns without records still count: once every record sent so far has arrived, the run's
  // own turn is the page's.
  if (T.scene && s.lines === T.records.length && s.turn > T.maxTurn) {
    for (let t = T.ends.length; t <= s.turn; ++t) T.ends[t] = T.records.length;
    T.maxTurn = s.turn;
    setTurn(T.maxTurn);
  }
  $('summary').textContent = `${s.finished ? 'run over' : s.running ? 'running' : 'paused'} · speed ${s.speed === 0 ? 'max' : s.speed + 'x'}`;
}

function jump(kind) {
  const list = T.jumps[kind];
  const next = list.find((t) => t > M.turn);
  if (next === undefined) { flash(`no ${kind} after turn ${M.turn}`); return; }
  P.playing = false;
  setTurn(next);
}

function flash(text) {
  $('summary').textContent = text;
}

// What tests (and curious users) can read: window.collbingViewer.
function publish() {
  if (!T.scene || M.robots.length === 0 || window.collbingViewer && window.collbingViewer.error) return;
  const p = posesAt(M.turn);
  window.collbingViewer = {
    ready: true,
    mode: T.mode,
    turn: M.turn,
    maxTurn: T.maxTurn,
    playing: T.mode === 'live' ? !!(P.live && P.live.running) : P.playing,
    posesExact: p ? p.exact : false,
    selected: sel.slice(),
    robots: T.names.map((name, i) => ({
      name, type: T.scene.robots[i].type,
      x: p ? p.robots[3 * i] / 1000 : null, y: p ? p.robots[3 * i + 1] / 1000 : null,
      heading: p ? p.robots[3 * i + 2] / 1000 : null,
      failed: M.robots[i].failed, task: M.robots[i].task, stage: M.robots[i].stage,
    })),
    toScreen: (x, y) => toScreen(x, y),
    goals: (name) => { const r = robotOf(name); return r ? [...r.goals.values()].map((g) => ({ ...g })) : null; },
    tasks: (name) => { const r = robotOf(name); return r ? Object.fromEntries([...r.tasks].map(([k, v]) => [k, v.state])) : null; },
    seek: (t) => { P.playing = false; setTurn(t); },
    labels: () => labelBoxes.map((b) => ({ ...b })),
  };
}

function showError(text) {
  const e = $('error');
  e.textContent = text;
  e.hidden = false;
  window.collbingViewer = { ready: false, error: text };
}

// --- loading -------------------------------------------------------------------------------
function started() {
  if (!T.scene) throw new TraceError('the trace has no "scene" record after its "start" record');
  resetModel();
  fillPickers();
  V.fitted = false;
  resize();
  $('source').textContent = `${T.names.length} robots, ${T.scene.blocks.length} blocks, seed ${T.start.seed}`;
}

async function loadReplay(info) {
  T.mode = 'replay';
  $('mode').textContent = 'replay';
  $('source').textContent = info.trace;
  const res = await fetch('/trace');
  if (!res.ok) throw new TraceError(`cannot load the trace: ${res.status} ${await res.text()}`);
  const text = await res.text();
  if (text.trim() === '') throw new TraceError(`${info.trace} is empty: not a collbing trace`);
  parseLines(text, 1);
  started();
  $('timeline').max = T.maxTurn;
  $('maxturn').textContent = ` / ${T.maxTurn}`;
  $('summary').textContent = T.final ? (T.final.type === 'complete' ? `tower complete at turn ${T.final.turn}` : `not complete: ${T.final.reason}`) : '';
  setTurn(0);
}

function loadLive() {
  T.mode = 'live';
  $('mode').textContent = 'live';
  $('timeline').disabled = true;
  let lineNo = 1;
  const es = new EventSource('/events');
  es.onmessage = (e) => {
    try {
      const hadScene = !!T.scene;
      lineNo = parseLines(e.data, lineNo);
      if (!hadScene && T.scene) started();
      if (T.scene) setTurn(T.maxTurn);
    } catch (err) {
      es.close();
      showError(err.message);
    }
  };
  es.addEventListener('status', (e) => {
    liveStatus(JSON.parse(e.data));
    dirty = true;
  });
  es.onerror = () => { if (P.live && P.live.finished) return; flash('connection to the run lost'); };
}

function wire() {
  $('play').onclick = () => control('start');
  $('pause').onclick = () => control('pause');
  $('step').onclick = () => control('step');
  $('speed').onchange = () => control('speed', +$('speed').value);
  $('timeline').oninput = () => { P.playing = false; setTurn(+$('timeline').value); };
  $('next-auction').onclick = () => jump('auction');
  $('next-failure').onclick = () => jump('failure');
  $('next-overlap').onclick = () => jump('overlap');
  $('fit').onclick = fit;
  $('show-messages').onchange = (e) => { shown.messages = e.target.checked; dirty = true; };
  $('show-sonar').onchange = (e) => { shown.sonar = e.target.checked; dirty = true; };
  $('show-labels').onchange = (e) => { shown.labels = e.target.checked; dirty = true; };
  window.addEventListener('resize', resize);
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); control((T.mode === 'live' ? P.live && P.live.running : P.playing) ? 'pause' : 'start'); }
    if (e.key === '.') control('step');
  });
  P.speed = +$('speed').value;
}

async function main() {
  wire();
  resize();
  requestAnimationFrame(frame);
  try {
    const info = await (await fetch('/info')).json();
    if (info.mode === 'live') loadLive();
    else await loadReplay(info);
  } catch (err) {
    showError(err instanceof TraceError ? `This trace cannot be shown: ${err.message}` : `Error: ${err.message}`);
  }
}

main();
