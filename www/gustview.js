// The gust view: a discrete gust's time histories and peaks (Model.gust), the frequency
// responses to the gust and, with a free flap, to its command (Model.frequencyResponse),
// continuous turbulence's spectra, RMS and N₀ (Model.turbulence) and the tuned gust's
// peaks against H (Model.tunedGust), of the form's configuration, drawn by the core's
// figures (drawGust, drawBode, drawPsd, drawTuned: the CLI's `--svg` pictures).
//
// The work runs on the pool's gust worker (pool.js, worker.js), which keeps one Model:
// built with the SI form's reference for a wing in SI units (its answers then carry SI
// scales and its gusts may be given in m, m/s EAS or by a rule), updated when the form's
// configuration changes (a structural field keeps the aerodynamic ROM). A run asks only
// for the parts whose inputs changed since the last (a new H reruns the gust and the
// tuned sweep, a new σ_w the spectra); choosing the outputs shown only redraws. Each part
// is drawn as it arrives; its error is shown beside the others'. Opening the view runs
// it, and so does a change of its inputs once it has a result; Cancel stops the worker
// (its model goes with it).
//
// In SI mode the inputs are in SI units: H in m and W in m/s EAS (the core converts
// them, and a rule's velocity), U in m/s TAS, σ_w in m/s TAS and L in m (converted here
// with the reference: ÷ bω_θ, ÷ b).
//
// The link: the page's shared configuration (app.js's shareUrl) with the view's inputs
// as gust.*, turb.* and tuned.lengths; a page opened from it opens the view and runs it.
import { drawBode, drawGust, drawPsd, drawTuned } from '../pkg/bemrom.js';
import { $, copyLink } from './dom.js';
import { sig } from './format.js';
import { html } from './markup.js';
import { GUST, post, stop } from './pool.js';

let opts = null; // { config: () => valid config | null, reference: () => SI reference | null, shareUrl: () => string }
let job = null; // the run going on: { id, parts, done, t0, stage, ready }
let again = false; // an input changed during the run: run again at its end
let last = null; // { config, reference, keys: {part: key}, gust, bode, bodeFlap, psd, tuned, errors: {part: message} }
let timer = 0;
let lastParts = [];

// The parts, in the order they run and draw.
const PARTS = ['gust', 'bode', 'psd', 'tuned'];
// Defaults: the CLI's.
const DEFAULTS = { profile: '1-cos', length: '12.5', amplitude: '1', spectrum: 'von-karman', intensity: '1', scale: '500' };
const si = () => opts?.reference() != null;
const num = (id) => {
  const t = $(id).value.trim().replace('−', '-');
  return t === '' ? undefined : Number(t);
};

// The inputs of the view as the core's specs; in SI mode converted as the module's
// header says.
function specs() {
  const ref = opts.reference();
  const b = ref?.semichord ?? 1;
  const scale = ref ? ref.semichord * ref.omega_theta : 1; // bω_θ, m/s
  const gust = { profile: $('gu-profile').value, held: $('gu-held').checked };
  const design = $('gu-design').value;
  if (ref) {
    gust.length_m = num('gu-length');
    if (design) gust.design = { rule: design, condition: $('gu-condition').value };
    else gust.amplitude_eas = num('gu-amplitude');
  } else {
    gust.length = num('gu-length');
    gust.amplitude = num('gu-amplitude');
  }
  const speed = num('gu-speed');
  const turbulence = {
    spectrum: $('gu-spectrum').value,
    intensity: num('gu-intensity') / scale,
    scale: num('gu-scale') / b,
  };
  const [lo, hi, n] = ['gu-hmin', 'gu-hmax', 'gu-hcount'].map(num);
  const tuned = { gust: { ...gust, length_m: undefined }, count: n ?? 12 };
  if (lo !== undefined) tuned.length_min = lo / b;
  if (hi !== undefined) tuned.length_max = hi / b;
  return { gust, speed: speed === undefined ? undefined : speed / scale, turbulence, tuned, held: gust.held };
}

// Each part's inputs as a key: a part whose key is unchanged is not asked again.
function keys(config, reference, s) {
  const base = JSON.stringify([config, reference, s.speed, s.held]);
  return {
    gust: `${base}|${JSON.stringify(s.gust)}`,
    bode: base,
    psd: `${base}|${JSON.stringify(s.turbulence)}`,
    tuned: `${base}|${JSON.stringify(s.tuned)}`,
  };
}

function showError(message) {
  $('gu-error').textContent = message ?? '';
  $('gu-error').hidden = !message;
}

// The progress bar only for a run still going after PROGRESS_MS (runner.js's: a bar that
// would flash for a frame tells nothing).
const PROGRESS_MS = 150;
let barTimer = 0;
function setRunning(on) {
  $('gu-run').disabled = on;
  $('gu-cancel').disabled = !on;
  clearTimeout(barTimer);
  if (on) barTimer = setTimeout(() => ($('gu-bar').hidden = false), PROGRESS_MS);
  else $('gu-bar').hidden = true;
}

/// Runs the parts whose inputs changed (`all`: every part).
export function run(all = false) {
  clearTimeout(timer);
  if (job) {
    again = true;
    return;
  }
  showError(null);
  const config = opts.config();
  if (!config) {
    showError('Fix the marked fields of the form first: the gust view is of its configuration.');
    return;
  }
  const reference = opts.reference();
  const s = specs();
  const k = keys(config, reference, s);
  const same = last && JSON.stringify(last.config) === JSON.stringify(config) &&
    JSON.stringify(last.reference) === JSON.stringify(reference);
  const parts = PARTS.filter((p) => all || !same || last.keys[p] !== k[p]);
  if (!parts.length) return;
  if (!same) last = { config, reference, keys: {}, errors: {} };
  for (const p of parts) {
    delete last.keys[p];
    delete last.errors[p];
  }
  job = { parts, done: 0, t0: performance.now(), stage: null, ready: false };
  lastParts = parts;
  setRunning(true);
  progress();
  const mine = job;
  job.id = post(GUST, { type: 'gust', config, reference, parts, ...s }, (data) => onReply(mine, k, data));
  history.replaceState(null, '', link());
}

function onReply(mine, k, data) {
  if (job !== mine) return;
  if (data.type === 'stage') {
    if (data.part) {
      // A part's answer (or its error): drawn at once.
      job.done++;
      last.keys[data.part] = k[data.part];
      if (data.error) last.errors[data.part] = data.error.message;
      else Object.assign(last, data.value);
      show(data.part);
    } else if (data.stage === 'ready') {
      job.ready = true;
    } else if (!job.ready) {
      job.stage = data.stage;
    }
    progress();
    return;
  }
  if (data.type === 'gust-error') {
    showError(data.error.message);
  } else if (data.type === 'failed') {
    showError(`the gust worker failed: ${data.error.message}`);
  } else if (data.type === 'lost') {
    showError('cancelled: the parts drawn are kept');
  }
  end();
}

function end() {
  const ms = performance.now() - job.t0;
  const text = `${job.done} of ${job.parts.length} parts in ${(ms / 1000).toFixed(2)} s`;
  job = null;
  setRunning(false);
  $('gu-progress').textContent = text;
  if (again) {
    again = false;
    run();
  }
}

const NAMES = { gust: "the gust's histories", bode: 'the frequency responses', psd: 'turbulence', tuned: 'the tuned gust' };
function progress() {
  if (!job) return;
  // The model's build or update, then each part.
  $('gu-bar').max = job.parts.length + 1;
  $('gu-bar').value = (job.ready ? 1 : 0) + job.done;
  const doing = job.ready ? NAMES[job.parts[job.done]] ?? '' : `the model: ${job.stage ?? 'starting'}`;
  $('gu-progress').textContent = `${job.done} of ${job.parts.length} parts; ${doing}…`;
}

function cancel() {
  if (!job) return;
  again = false;
  stop(GUST);
}

// ---- what is shown ----------------------------------------------------------------

// The outputs' checkboxes, from the answers' output names (the wing's, and a free
// flap's), the ones checked kept; the figures' defaults checked at first.
const DEFAULT_SHOWN = ['lift_coefficient', 'root_bending_moment', 'root_torque', 'tip_deflection'];
let wanted = null; // names asked for by a link, until the names are known
function outputBoxes(names) {
  const box = $('gu-outputs');
  const have = [...box.querySelectorAll('input')].map((i) => i.value);
  if (have.join() === names.join()) return;
  const checked = new Set(have.length ? selected() : wanted ?? DEFAULT_SHOWN);
  wanted = null;
  box.replaceChildren(document.createTextNode('outputs shown: '));
  for (const n of names) {
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.value = n;
    input.checked = checked.has(n);
    input.addEventListener('change', () => {
      // At least one output stays shown (none asked is the figures' defaults).
      if (!selected().length) input.checked = true;
      redraw();
      history.replaceState(null, '', link());
    });
    label.append(input, ` ${n.replaceAll('_', ' ')}`);
    box.append(label);
  }
}

/// The outputs shown, by name.
export function selected() {
  const boxes = [...$('gu-outputs').querySelectorAll('input')];
  return boxes.length ? boxes.filter((i) => i.checked).map((i) => i.value) : wanted ?? DEFAULT_SHOWN;
}

// An output's value in the unit shown: its SI unit where it has one.
const scaled = (c, v) => (c.si ? v * c.si.factor : v);
const unitOf = (c) => html((c.si ? c.si.unit : c.unit).replace('rho', 'ρ').replaceAll('omega_theta', 'ω_θ').replaceAll('*', '·'))
  .replace(/\^(\d)/g, (_, d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[d]).replace(/^-$/, '–');

function cell(row, v, text = sig(v)) {
  const td = document.createElement('td');
  td.textContent = text;
  td.dataset.value = String(v);
  row.append(td);
}

function table(id, head, rows) {
  const t = $(id);
  t.replaceChildren();
  const h = document.createElement('tr');
  for (const c of head) {
    const th = document.createElement('th');
    th.innerHTML = c;
    h.append(th);
  }
  t.append(h);
  for (const r of rows) t.append(r);
  t.hidden = rows.length === 0;
}

function peaksTable(g) {
  const [seconds] = g.si ?? [1];
  const rows = g.peaks.map((p, i) => {
    const c = g.outputs[i];
    const tr = document.createElement('tr');
    tr.dataset.output = p.name;
    const th = document.createElement('th');
    th.textContent = p.name.replaceAll('_', ' ');
    tr.append(th);
    cell(tr, scaled(c, p.max));
    cell(tr, p.max_time * seconds);
    cell(tr, scaled(c, p.min));
    cell(tr, p.min_time * seconds);
    const u = document.createElement('td');
    u.className = 'unit';
    u.innerHTML = unitOf(c);
    tr.append(u);
    return tr;
  });
  const t = g.si ? 's' : '1/ω<sub>θ</sub>';
  table('gu-peaks', ['output', 'max', `at t (${t})`, 'min', `at t (${t})`, 'unit'], rows);
}

function rmsTable(r) {
  const [seconds, speed] = r.si ?? [1, 1];
  const rows = r.outputs.map((c) => {
    const tr = document.createElement('tr');
    tr.dataset.output = c.name;
    const th = document.createElement('th');
    th.textContent = c.name.replaceAll('_', ' ');
    tr.append(th);
    cell(tr, scaled(c, c.rms));
    // Ā per unit σ_w (bω_θ, or m/s); N₀ per unit time (1/ω_θ, or s).
    cell(tr, scaled(c, c.a_bar) / speed);
    cell(tr, c.crossings / seconds);
    const u = document.createElement('td');
    u.className = 'unit';
    u.innerHTML = unitOf(c);
    tr.append(u);
    return tr;
  });
  const [per, time] = r.si ? ['m/s', 's'] : ['bω<sub>θ</sub>', '1/ω<sub>θ</sub>'];
  table('gu-rms', ['output', 'RMS σ<sub>y</sub>', `Ā = σ<sub>y</sub>/σ<sub>w</sub> (per ${per})`, `N<sub>0</sub> (per ${time})`, 'unit'], rows);
}

function tunedTable(r) {
  const [seconds, speed] = r.si ?? [1, 1];
  const b = speed * seconds;
  const rows = r.outputs.map((c) => {
    const i = r.lengths.reduce((best, h, j) => (Math.abs(h - c.critical_length) < Math.abs(r.lengths[best] - c.critical_length) ? j : best), 0);
    const worst = Math.abs(c.max[i]) >= Math.abs(c.min[i]) ? c.max[i] : c.min[i];
    const tr = document.createElement('tr');
    tr.dataset.output = c.name;
    const th = document.createElement('th');
    th.textContent = c.name.replaceAll('_', ' ');
    tr.append(th);
    cell(tr, c.critical_length * b);
    cell(tr, r.amplitudes[i] * speed);
    cell(tr, scaled(c, worst));
    const u = document.createElement('td');
    u.className = 'unit';
    u.innerHTML = unitOf(c);
    tr.append(u);
    return tr;
  });
  const [h, w] = r.si ? ['m', 'm/s'] : ['b', 'bω<sub>θ</sub>'];
  table('gu-tuned-table', ['output', `tuned H (${h})`, `W there (${w})`, 'peak there', 'unit'], rows);
}

// The canvases' heights follow the number of outputs shown (a graph each).
function size(canvas, base, each) {
  const h = `${base + each * Math.max(1, selected().length)}px`;
  if (canvas.style.height !== h) canvas.style.height = h;
}

function draw(part) {
  const names = selected();
  const note = (id, text) => {
    $(id).textContent = text ?? '';
  };
  const info = (markup) => ($('gu-info').innerHTML = html(markup));
  if (part === 'gust') {
    const g = last.gust;
    $('gu-time').hidden = !g || Boolean(last.errors.gust);
    note('gu-time-note', last.errors.gust);
    if (g && !last.errors.gust) {
      size($('gu-time'), 120, 130);
      drawGust($('gu-time'), g, names);
      const u = g.si ? `${sig(g.speed * g.si[1])} m/s TAS (${sig(g.speed)} bω_θ)` : `${sig(g.speed)} bω_θ`;
      info(`at U = ${u}; ${g.time.length} samples`);
    }
  } else if (part === 'bode') {
    const flap = last.bodeFlap && !last.errors.bode;
    $('gu-input').hidden = !flap;
    const r = $('gu-input').value === 'flap_command' && flap ? last.bodeFlap : last.bode;
    $('gu-bode').hidden = !r || Boolean(last.errors.bode);
    note('gu-bode-note', last.errors.bode);
    if (r && !last.errors.bode) drawBode($('gu-bode'), r, names);
  } else if (part === 'psd') {
    const r = last.psd;
    $('gu-psd').hidden = !r || Boolean(last.errors.psd);
    note('gu-psd-note', last.errors.psd);
    if (r && !last.errors.psd) drawPsd($('gu-psd'), r, names);
  } else if (part === 'tuned') {
    const r = last.tuned;
    $('gu-tuned').hidden = !r || Boolean(last.errors.tuned);
    note('gu-tuned-note', last.errors.tuned);
    if (r && !last.errors.tuned) {
      size($('gu-tuned'), 120, 150);
      drawTuned($('gu-tuned'), r, names);
    }
  }
}

// A part's answer: its table, its output boxes and its figure.
function show(part) {
  const r = { gust: last.gust, bode: last.bode, psd: last.psd, tuned: last.tuned }[part];
  if (r && !last.errors[part]) outputBoxes(r.outputs.map((o) => o.name));
  if (part === 'gust' && last.gust && !last.errors.gust) peaksTable(last.gust);
  if (part === 'psd' && last.psd && !last.errors.psd) rmsTable(last.psd);
  if (part === 'tuned' && last.tuned && !last.errors.tuned) tunedTable(last.tuned);
  for (const [p, t] of [['gust', 'gu-peaks'], ['psd', 'gu-rms'], ['tuned', 'gu-tuned-table']]) {
    if (p === part && last.errors[p]) $(t).hidden = true;
  }
  try {
    draw(part);
  } catch (e) {
    showError(e.message);
  }
}

function redraw() {
  if (!last) return;
  for (const p of PARTS) if (p in last.keys) {
    try {
      draw(p);
    } catch (e) {
      showError(e.message);
    }
  }
}

// ---- the units, the link ----------------------------------------------------------

/// The units' labels of the inputs (SI mode: m, m/s; else b, bω_θ) and the rule's
/// fields (SI only).
export function showUnits() {
  const on = si();
  const set = (id, text) => ($(id).innerHTML = text);
  set('gu-length-unit', on ? 'm' : 'b');
  set('gu-amplitude-unit', on ? 'm/s EAS' : 'bω<sub>θ</sub>');
  set('gu-speed-unit', on ? 'm/s TAS' : 'bω<sub>θ</sub>');
  set('gu-intensity-unit', on ? 'm/s TAS' : 'bω<sub>θ</sub>');
  set('gu-scale-unit', on ? 'm' : 'b');
  set('gu-h-unit', on ? 'm' : 'b');
  $('gu-rule').hidden = !on;
  if (!on) $('gu-design').value = '';
  $('gu-condition-label').hidden = !on || !$('gu-design').value;
  $('gu-amplitude').disabled = on && Boolean($('gu-design').value);
}

const FIELDS = [
  ['gust.profile', 'gu-profile'], ['gust.length', 'gu-length'], ['gust.amplitude', 'gu-amplitude'],
  ['gust.design', 'gu-design'], ['gust.condition', 'gu-condition'], ['gust.speed', 'gu-speed'],
  ['turb.spectrum', 'gu-spectrum'], ['turb.intensity', 'gu-intensity'], ['turb.scale', 'gu-scale'],
  ['tuned.min', 'gu-hmin'], ['tuned.max', 'gu-hmax'], ['tuned.count', 'gu-hcount'], ['gust.input', 'gu-input'],
];

// The page's link with the view's inputs in its hash.
function link() {
  const url = new URL(opts.shareUrl());
  const params = new URLSearchParams(url.hash.slice(1));
  for (const [key, id] of FIELDS) if ($(id).value.trim() !== '') params.set(key, $(id).value.trim());
  if ($('gu-held').checked) params.set('gust.held', '1');
  params.set('gust.outputs', selected().join(','));
  url.hash = params.toString();
  return url.toString();
}

// Fills the view from a link's hash; true when it held the view's inputs.
function fromHash() {
  const params = new URLSearchParams(location.hash.slice(1));
  if (![...params.keys()].some((k) => /^(gust|turb|tuned)\./.test(k))) return false;
  for (const [key, id] of FIELDS) if (params.has(key)) $(id).value = params.get(key);
  $('gu-held').checked = params.get('gust.held') === '1';
  if (params.has('gust.outputs')) {
    wanted = params.get('gust.outputs').split(',').filter(Boolean);
    for (const i of $('gu-outputs').querySelectorAll('input')) i.checked = wanted.includes(i.value);
  }
  showUnits();
  return true;
}

/// Builds the view: `o.config()` the form's configuration when valid (else null; the
/// form marks its errors), `o.reference()` the SI form's reference in SI mode (else
/// null), `o.shareUrl()` the page's link to its configuration.
export function init(o) {
  opts = o;
  for (const [k, v] of Object.entries(DEFAULTS)) $(`gu-${k}`).value = v;
  showUnits();
  const linked = fromHash();
  // A change of an input reruns what it changes, once there is a result to change.
  const later = () => {
    clearTimeout(timer);
    if (last && $('gust').open) timer = setTimeout(() => run(), 400);
  };
  for (const [, id] of FIELDS.filter(([k]) => k !== 'gust.input')) $(id).addEventListener('input', later);
  $('gu-held').addEventListener('change', later);
  $('gu-design').addEventListener('change', showUnits);
  $('gu-input').addEventListener('change', () => last && draw('bode'));
  $('gu-run').addEventListener('click', () => run(true));
  $('gu-cancel').addEventListener('click', cancel);
  $('gu-share').addEventListener('click', () => copyLink($('gu-share'), link()));
  // Opening the view runs it the first time.
  $('gust').addEventListener('toggle', () => {
    if ($('gust').open && !last && !job) run();
  });
  window.addEventListener('hashchange', () => fromHash() && ($('gust').open = true));
  const resize = new ResizeObserver(() => redraw());
  for (const id of ['gu-time', 'gu-bode', 'gu-psd', 'gu-tuned']) resize.observe($(id));
  $('gu-run').disabled = false;
  if (linked) $('gust').open = true;
}

// For the end-to-end test and the console: the view's state.
window.bemromGust = {
  get running() { return job !== null; },
  get last() { return last; },
  // The parts the last run asked for.
  get parts() { return lastParts; },
  get selected() { return selected(); },
  link: () => link(),
};
