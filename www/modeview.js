// The mode view: which motion flutters, and how it grows. After an analysis the
// flutter root is selected (or, without flutter, in-vacuo mode 1); a click on a branch
// of the U-g or U-ω graph selects the root there, a click on a legend entry the
// in-vacuo mode of that branch (U = 0). The mesh view then animates the root's motion:
// the deformed wing (the body fixed) over the undeformed one ghosted, coloured by the
// unsteady ΔC_p of that root, with a colour bar; beside it the tip section plunging and
// pitching in 2-D with the amplitudes and the phase of twist relative to plunge (and on a
// flap, the flap turning about its hinge). Below,
// the free response at a chosen speed (U_F marked on the control): tip deflection and
// twist against time, growing or decaying at the least-stable root's rate.
//
// Everything is computed by the analysis worker's kept model (pool.js; Model.root,
// Model.timeResponse: no rebuild) and drawn by the wasm module (drawMode, drawSection,
// drawTimeResponse).
import { drawMode, drawSection, drawTimeResponse, meshPanels, lastPlotsFigure } from '../pkg/bemrom.js';
import { $ } from './dom.js';
import { fmt } from './format.js';
import { ANALYSIS, post } from './pool.js';
// One period of the animation on screen, whatever the root's frequency.
const PERIOD_MS = 2000;

let last = null; // the page's last result { config, analysis, ... }
let mesh = null; // meshPanels(last.config)
let root = null; // the selected root (Model.root)
let rootError = null;
let response = null; // the last time response
let pendingRoot = 0;
let pendingTime = 0;
let playing = true;
let phase = 0;
let t0 = performance.now();
let frame = 0;
let onSelect = () => {};
let onPlain = () => {};
let timeTimer = 0;
// While the worker runs an analysis the animation draws no frames, and after a live step
// (a structural input as it changes) the root and the free response are asked for, and
// the animation goes on, only once the input has been still for SETTLE_MS. On a two-core
// machine the animation's drawing and the page's raster take the core the worker needs,
// and each step's root and response would be computed and drawn before the next step
// could run.
const SETTLE_MS = 250;
let busy = false;
let settleTimer = 0;

/// What the graphs ring: the selected root, or null.
export function selected() {
  if (!root) return null;
  return { speed: root.speed, damping: root.eigenvalue[0], frequency: root.eigenvalue[1] };
}

/// `changed()` redraws the graphs (the ring), `plain()` the plain mesh (meshview.js).
export function init({ changed, plain }) {
  onSelect = changed;
  onPlain = plain;
  $('mode-play').addEventListener('click', () => {
    playing = !playing;
    $('mode-play').textContent = playing ? 'Pause' : 'Play';
    if (playing) {
      t0 = performance.now() - (phase / (2 * Math.PI)) * PERIOD_MS;
      loop();
    }
  });
  $('mode-scale').addEventListener('input', () => draw());
  $('mode-colour').addEventListener('change', () => draw());
  $('mode-show').addEventListener('change', () => {
    if ($('mode-show').value === 'mesh') stop();
    else loop();
    if (!draw()) onPlain();
  });
  $('plots').addEventListener('click', (e) => pick(e));
  $('tr-speed').addEventListener('input', () => {
    $('tr-speed-value').value = Number($('tr-speed').value).toFixed(3);
    requestTime(60);
  });
  $('tr-speed-value').addEventListener('change', () => {
    const v = Number($('tr-speed-value').value);
    if (Number.isFinite(v)) $('tr-speed').value = String(v);
    requestTime(0);
  });
  $('tr-initial').addEventListener('change', () => requestTime(0));
  $('tr-duration').addEventListener('change', () => requestTime(0));
  $('tr-at-uf').addEventListener('click', () => {
    const f = last?.analysis.flutter;
    if (!f) return;
    // The free response is the ROM's: it is neutral at the ROM's crossing.
    const u = neutral(f);
    $('tr-speed').value = String(u);
    $('tr-speed-value').value = String(u);
    requestTime(0);
  });
}

/// The speed at which the ROM's flutter root is neutral: the roots, the motion and the
/// free response are the ROM's, and U_F the full-order model's flutter point found from
/// the ROM's crossing (docs/method.md §3.11).
export function neutral(f) {
  return f.rom_speed ?? f.speed;
}

/// An analysis starts: no animation frames until its result (or failure), and a live
/// step's pending requests are dropped (they would be the last result's).
export function hold() {
  busy = true;
  clearTimeout(settleTimer);
}

/// The analysis ended without a result (an error, or cancelled).
export function resume() {
  busy = false;
}

/// A new result: select its flutter root (or in-vacuo mode 1) and compute the free
/// response just past U_F (or at the middle of the range); after a live step, once the
/// input has been still for SETTLE_MS (until then the last root stays on view, still);
/// after a run, in the next task, so that the graphs are on the page first (settling
/// builds the mesh for the mode view and posts the questions, work of the main thread).
export function onResult(result, live = false) {
  clearTimeout(settleTimer);
  settleTimer = setTimeout(() => settle(result), live ? SETTLE_MS : 0);
}

function settle(result) {
  busy = false;
  last = result;
  root = null;
  response = null;
  try {
    mesh = meshPanels(result.config);
  } catch {
    mesh = null;
  }
  $('dynamics').hidden = false;
  $('mode-show').disabled = false;
  const f = result.analysis.flutter;
  select(f ? neutral(f) : 0, f ? f.branch : 1, f ? 'the flutter point' : 'in-vacuo mode 1 (no flutter in the range)');
  const { min, max } = result.config.speeds;
  const s = $('tr-speed');
  s.min = String(Math.min(min, 0.05 * max));
  s.max = String(max);
  s.step = String((max - Number(s.min)) / 400);
  const start = f ? Math.min(max, 1.04 * neutral(f)) : 0.5 * (min + max);
  s.value = String(start);
  $('tr-speed-value').value = start.toFixed(3);
  // U_F marked on the speed control: a tick (the datalist) and its label.
  $('tr-ticks').replaceChildren(...(f ? [Object.assign(document.createElement('option'), { value: String(f.speed), label: 'U_F' })] : []));
  $('tr-uf').textContent = f ? `U_F = ${fmt(f.speed, 3)}` : 'no U_F in the range';
  $('tr-at-uf').disabled = !f;
  const initial = $('tr-initial');
  const keep = initial.value;
  initial.replaceChildren(
    new Option('tip twist (static, under a tip torque)', 'tip-twist'),
    new Option('tip plunge (static, under a tip force)', 'tip-plunge'),
    ...result.analysis.frequencies.map((w, i) => new Option(`in-vacuo mode ${i + 1} (ω = ${fmt(w, 3)})`, `mode:${i + 1}`)),
  );
  if ([...initial.options].some((o) => o.value === keep)) initial.value = keep;
  requestTime(0);
}

/// Forget the results (a new run started with other inputs, or an error).
export function clear() {
  last = null;
  root = null;
  response = null;
  stop();
  $('dynamics').hidden = true;
  $('mode-show').value = 'mode';
  $('mode-info').textContent = '';
}

// The worker's answers (a request lost to a cancel is not answered: the last root and
// response stay on view).
function onReply(data) {
  if (data.type === 'root' || data.type === 'root-error') {
    if (data.id !== pendingRoot) return;
    if (data.type === 'root') {
      root = data.root;
      rootError = null;
    } else {
      root = null;
      rootError = data.error.message;
    }
    describe();
    onSelect();
    if ($('mode-show').value === 'mode' && playing) loop();
    draw();
    return;
  }
  if (data.type === 'time' || data.type === 'time-error') {
    if (data.id !== pendingTime) return;
    if (data.type === 'time') {
      response = data.response;
      $('tr-error').textContent = '';
      const [re, im] = response.eigenvalue;
      $('tr-info').textContent =
        `least-stable root: branch ${response.branch}, λ = ${fmt(re, 4)} ${im < 0 ? '−' : '+'} ${fmt(Math.abs(im), 4)}i ω_θ: ` +
        (re < 0 ? `decays, halving every ${fmt(Math.LN2 / -re / (2 * Math.PI), 2)} periods` : `grows, doubling every ${fmt(Math.LN2 / re / (2 * Math.PI), 2)} periods`);
      $('timeview').dataset.speed = String(response.speed);
      $('timeview').dataset.rate = String(re);
    } else {
      response = null;
      $('tr-error').textContent = data.error.message;
      $('tr-info').textContent = '';
    }
    drawResponse();
  }
}

function select(speed, branch, why) {
  if (!last) return;
  $('mode-info').textContent = `computing the root of branch ${branch} at U = ${fmt(speed, 3)} (${why})…`;
  pendingRoot = post(ANALYSIS, { type: 'root', speed, branch }, onReply);
}

function requestTime(delay) {
  clearTimeout(timeTimer);
  timeTimer = setTimeout(() => {
    if (!last) return;
    // The number field holds the speed (the slider snaps to its steps).
    const speed = Number($('tr-speed-value').value);
    if (!(speed > 0)) {
      $('tr-error').textContent = 'the speed must be above 0';
      return;
    }
    pendingTime = post(ANALYSIS, {
      type: 'time',
      spec: { speed, duration: Number($('tr-duration').value), initial: $('tr-initial').value, amplitude: Math.PI / 180 },
    }, onReply);
  }, delay);
}

function describe() {
  const info = $('mode-info');
  if (!root) {
    info.textContent = rootError ? `No mode: ${rootError}` : '';
    return;
  }
  const t = root.tip;
  const f = root.tip_flap; // the flap at the tip, or null
  const amp = (v) => Math.hypot(v[0], v[1]);
  const [re, im] = root.eigenvalue;
  const where = root.speed === 0 ? `in-vacuo mode ${root.branch}` : `branch ${root.branch} at U = ${fmt(root.speed, 3)} bω_θ`;
  info.innerHTML =
    `<b>${where}</b>: λ = ${fmt(re, 4)} ${im < 0 ? '−' : '+'} ${fmt(Math.abs(im), 4)}i ω<sub>θ</sub>` +
    ` (${root.speed === 0 ? 'no air' : re < 0 ? 'decays' : re > 1e-9 ? 'grows' : 'neutral'}); ` +
    `tip: plunge |h| = ${fmt(amp(t.plunge), 3)} b, twist |θ| = ${fmt((amp(t.twist) * 180) / Math.PI, 1)}°, ` +
    (f && !f.locked ? `flap |β| = ${fmt((amp(f.rotation) * 180) / Math.PI, 1)}°, ` : '') +
    `<span id="mode-phase" data-value="${t.phase_deg}">twist leads plunge by ${fmt(t.phase_deg, 0)}°</span>`;
}

function stop() {
  cancelAnimationFrame(frame);
  frame = 0;
}

function loop() {
  stop();
  const step = (now) => {
    if (!playing || !root || $('mode-show').value !== 'mode') return;
    if (!busy) {
      phase = ((2 * Math.PI * (now - t0)) / PERIOD_MS) % (2 * Math.PI);
      draw();
    }
    frame = requestAnimationFrame(step);
  };
  frame = requestAnimationFrame(step);
}

/// Redraws the mesh view (mode or plain mesh) and the section; false when the page
/// should draw its plain mesh.
export function draw() {
  if (!root || !mesh || $('mode-show').value !== 'mode' || mesh.count * 12 !== root.displacement_re.length) return false;
  const scale = Number($('mode-scale').value);
  const colour = $('mode-colour').value;
  try {
    drawMode($('meshview'), mesh, root, { phase, scale, colour });
    // The section at a scale of its own: its largest motion, plunge in b or twist or
    // the flap's turn in rad, is 0.6 b on screen (the 3-D view's scale would make a tip
    // of 19° barely move).
    const amp = (v) => Math.hypot(v[0], v[1]);
    const big = Math.max(amp(root.tip.plunge), amp(root.tip.twist), root.tip_flap ? amp(root.tip_flap.rotation) : 0);
    drawSection($('sectionview'), root, {
      phase,
      scale: big > 0 ? 0.6 / big : 1,
      thickness: last.config.thickness_ratio,
      elastic_axis: 1 + last.config.a,
    });
    $('meshview').dataset.phase = String(phase);
  } catch (e) {
    $('mode-info').textContent = `No mode view: ${e.message}`;
  }
  return true;
}

function drawResponse() {
  const c = $('timeview');
  if (!response) {
    c.getContext('2d').clearRect(0, 0, c.width, c.height);
    return;
  }
  drawTimeResponse(c, response);
}

/// The root under a click on the graphs: the flutter point, a branch's curve (the
/// speed interpolated along the nearest segment) or a legend entry (its in-vacuo mode).
function pick(e) {
  if (!last) return;
  const fig = lastPlotsFigure();
  if (!fig) return;
  const r = $('plots').getBoundingClientRect();
  const [x, y] = [e.clientX - r.left, e.clientY - r.top];
  const a = last.analysis;
  // A legend entry "branch N (…)": its text and the line sample before it.
  for (const it of fig.items) {
    if (it.kind !== 'text') continue;
    const text = it.data.spans.map((s) => s.text).join('');
    const m = text.match(/^branch (\d+)/);
    if (!m) continue;
    const w = 0.58 * it.data.size * text.length;
    if (x >= it.data.x - 32 && x <= it.data.x + w && Math.abs(y - it.data.y) <= 0.7 * it.data.size) {
      select(0, Number(m[1]), 'the legend');
      return;
    }
  }
  const frame = fig.frames.find((f) => x >= f.rect[0] && x <= f.rect[0] + f.rect[2] && y >= f.rect[1] && y <= f.rect[1] + f.rect[3]);
  if (!frame) return;
  const sx = (u) => frame.rect[0] + ((u - frame.x[0]) / (frame.x[1] - frame.x[0])) * frame.rect[2];
  const sy = (v) => frame.rect[1] + ((frame.y[1] - v) / (frame.y[1] - frame.y[0])) * frame.rect[3];
  const f = a.flutter;
  if (f) {
    const fy = frame.graph === 'damping' ? 0 : f.frequency;
    if (Math.hypot(x - sx(f.speed), y - sy(fy)) < 10) {
      select(neutral(f), f.branch, 'the flutter point');
      return;
    }
  }
  let best = null;
  for (const b of a.branches) {
    const v = frame.graph === 'damping' ? b.damping : b.frequency;
    for (let i = 0; i + 1 < b.speed.length; i++) {
      const [x0, y0, x1, y1] = [sx(b.speed[i]), sy(v[i]), sx(b.speed[i + 1]), sy(v[i + 1])];
      const len2 = (x1 - x0) ** 2 + (y1 - y0) ** 2;
      const t = len2 > 0 ? Math.min(1, Math.max(0, ((x - x0) * (x1 - x0) + (y - y0) * (y1 - y0)) / len2)) : 0;
      const d = Math.hypot(x - (x0 + t * (x1 - x0)), y - (y0 + t * (y1 - y0)));
      if (!best || d < best.d) best = { d, speed: b.speed[i] + t * (b.speed[i + 1] - b.speed[i]), mode: b.mode };
    }
  }
  if (best && best.d < 14) select(best.speed, best.mode, 'the graph');
}
