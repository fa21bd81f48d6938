// The bemrom page: the form (built at load from configSchema(), the one parameter
// table in the core), validation at the fields, the worker that runs the analysis,
// progress, the graphs and the mesh view (drawn by the wasm module through web-sys),
// results, the error estimate (a second worker), the coarse-mesh warning, downloads and
// the shareable URL.
import init, {
  defaultConfig, validateConfig, configSchema, branchesCsv, drawPlots, meshPanels, drawMesh,
  refinedConfigs, speedError, meshWarning, stateSpace, siSchema, siConfig, siForm, siResults,
  typicalSection,
} from '../pkg/bemrom.js';
import { cspProbe } from './csp-probe.js';
import * as modeView from './modeview.js';
import * as studyView from './studyview.js';

// Filled from configSchema() at load: the parameters in the order the form shows them,
// the fixed mesh presets' panel counts (shown in the count fields while a preset is
// selected; the auto mesh's come from meshPanels), the stages an analysis announces and
// the paper's cases.
let schema = null;
let PARAMS = [];
let PRESETS = {};
let STAGES = [];
const paramOf = (key) => PARAMS.find((p) => p.key === key);
// The custom mesh's counts (mesh.chordwise, mesh.spanwise): editing one makes the mesh
// custom; with auto or a preset they only show its counts.
const isCount = (key) => key.startsWith('mesh.');
// Fields whose change alters the mesh view: the geometry and the mesh's own fields
// (mesh, its counts, spanwise_spacing).
const altersMesh = (key) => paramOf(key)?.group === 'Geometry' || /^(mesh|spanwise)/.test(key) ||
  siFieldOf(key)?.rebuilds === 'aerodynamics';

// The SI form (siSchema(): the core's table of it, src/structure/si_form.rs): its fields
// by key; the units shown ('table1' or 'si'); what the last switch kept (see
// switchUnits); the last siConfig result of the form.
let SI = null;
let units = 'table1';
let siKept = null; // { texts, table, form, reference }
let siApplied = null;
// An SI field by its key or by its control's name (si.<key>).
const siFieldOf = (key) => SI?.fields.find((f) => f.key === key || `si.${f.key}` === key);

const $ = (id) => document.getElementById(id);
const getPath = (obj, path) => path.split('.').reduce((o, k) => (o == null ? undefined : o[k]), obj);
const setPath = (obj, path, v) => {
  const ks = path.split('.');
  const last = ks.pop();
  ks.reduce((o, k) => (o[k] ??= {}), obj)[last] = v;
};
const fmt = (v, d = 4) => (v == null || !Number.isFinite(v) ? '–' : v.toFixed(d));
// The schema's HTML (symbols with <sub>) as plain text, for messages.
const plain = (html) => {
  const t = document.createElement('template');
  t.innerHTML = html;
  return t.content.textContent;
};

// Anything the CSP refuses (an eval, an external script) is recorded for the e2e test.
const violations = [];
document.addEventListener('securitypolicyviolation', (e) => violations.push(`${e.violatedDirective} ${e.blockedURI}`));

let defaults;
let worker;
let runId = 0;
let running = null; // { id, t0, timer, stages, config }
let last = null; // { config, analysis, wing, section }
// The error estimate: the two refinedConfigs analyses of one configuration, run in a
// second worker beside the main one. `key` is the configuration's JSON: an estimate is
// shown only beside the results of that configuration, and a run of another one
// discards it.
let estWorker = null;
let estId = 0;
let estimate = null; // { id, key, meshes, speeds: [u_c, u_s], done, error, t0, ms }
let meshData = null;
let inputTimer = 0; // the debounced validation of the form as one types
let inputEvents = 0; // the form's input events so far (stopRun: has the form changed?)
let validations = 0; // validateConfig calls by validate(), for the e2e test

// ---- the form --------------------------------------------------------------------

// One fieldset a group, in the schema's order; a row a parameter: symbol, meaning with
// what is valid (or a choice's note), the control and the unit.
function buildForm() {
  const groups = $('groups');
  for (const group of schema.groups) {
    const fs = document.createElement('fieldset');
    fs.className = 'group';
    const legend = document.createElement('legend');
    legend.textContent = group;
    fs.append(legend);
    for (const p of PARAMS.filter((q) => q.group === group)) {
      const row = document.createElement('div');
      row.className = 'field';
      row.dataset.key = p.key;
      row.dataset.kind = p.kind;
      if (p.with_body) row.dataset.withBody = '';
      const id = `f-${p.key.replaceAll('.', '-')}`;
      const label = document.createElement('label');
      label.className = 'sym';
      label.htmlFor = id;
      label.innerHTML = p.symbol_html;
      const what = document.createElement('span');
      what.className = 'what';
      what.innerHTML = p.meaning_html;
      const range = document.createElement('span');
      range.className = 'range';
      if (p.kind === 'choice') range.textContent = p.note;
      else range.innerHTML = `valid ${p.valid_html}`;
      what.append(range);
      let control;
      if (p.kind === 'choice') {
        control = document.createElement('select');
        for (const c of p.choices) control.append(new Option(c.label, c.value));
      } else {
        control = document.createElement('input');
        control.type = 'text';
        control.inputMode = p.kind === 'integer' ? 'numeric' : 'decimal';
        control.spellcheck = false;
      }
      control.id = id;
      control.name = p.key;
      row.append(label, what, control);
      if (p.kind !== 'choice') {
        const unit = document.createElement('span');
        unit.className = 'unit';
        unit.innerHTML = p.unit_html;
        row.append(unit);
      }
      fs.append(row);
    }
    groups.append(fs);
  }
}

// The paper's cases as buttons: the name as the label, the title as the tooltip.
function buildCases() {
  const box = document.querySelector('.cases');
  for (const c of schema.cases) {
    const b = document.createElement('button');
    b.type = 'button';
    b.dataset.case = c.name;
    b.title = c.title;
    b.textContent = c.name;
    b.addEventListener('click', () => {
      // A case is Table 1's: the SI wing is kept for the way back.
      if (units === 'si') switchUnits('table1');
      const config = structuredClone(defaults);
      for (const [key, text] of c.settings) setField(config, key, text);
      fill(config);
      refresh();
      history.replaceState(null, '', shareUrl());
    });
    box.append(b);
  }
}

const control = (key) => document.querySelector(`.field[data-key="${key}"] :is(input, select)`);
const siControl = (key) => document.querySelector(`.field[data-si-key="${key}"] :is(input, select)`);

// The panel counts of a configuration's mesh: the custom ones, a preset's, or the auto
// mesh's, which the core chooses from the wing (meshPanels builds the mesh: a few
// milliseconds). A configuration too invalid for a mesh keeps the counts shown.
const counts = (config) => {
  const m = config.mesh;
  if (typeof m === 'object' && m) return [m.chordwise, m.spanwise];
  const p = PRESETS[m];
  if (p) return [p.chordwise, p.spanwise];
  try {
    const { chordwise, spanwise } = meshPanels(config);
    return [chordwise, spanwise];
  } catch {
    return ['mesh.chordwise', 'mesh.spanwise'].map((k) => control(k).value.trim() || String(paramOf(k).default));
  }
};

const showCounts = ([nc, ns]) => {
  control('mesh.chordwise').value = String(nc);
  control('mesh.spanwise').value = String(ns);
};

// Sets one field of `config` from its text form, as the CLI's --set does: a number,
// a count or a choice; mesh = custom keeps the current counts, and a count makes the
// mesh custom.
function setField(config, key, text) {
  const p = paramOf(key);
  if (!p) return;
  if (key === 'mesh' && text === 'custom') {
    const [chordwise, spanwise] = counts(config);
    config.mesh = { chordwise, spanwise };
  } else if (isCount(key)) {
    const [chordwise, spanwise] = counts(config);
    config.mesh = { chordwise, spanwise, [key.split('.')[1]]: Number(text) };
  } else {
    setPath(config, key, p.kind === 'choice' ? text : Number(String(text).trim().replace('−', '-')));
  }
}

function fill(config) {
  const m = config.mesh;
  for (const p of PARAMS) {
    if (p.key === 'mesh') control(p.key).value = typeof m === 'object' ? 'custom' : m;
    else if (!isCount(p.key)) control(p.key).value = String(getPath(config, p.key));
  }
  showCounts(counts(config));
}

// The configuration the form describes, or the fields that are not numbers at all
// (those never reach validateConfig: JSON would turn NaN into null).
function readForm() {
  const config = structuredClone(defaults);
  const bad = [];
  const custom = control('mesh').value === 'custom';
  if (custom) config.mesh = {};
  for (const p of PARAMS) {
    const text = control(p.key).value.trim();
    if (p.kind === 'choice') {
      if (p.key !== 'mesh' || !custom) setPath(config, p.key, text);
      continue;
    }
    // With auto or a preset the counts only show its counts.
    if (isCount(p.key) && !custom) continue;
    const v = Number(text.replace('−', '-'));
    if (text === '' || !Number.isFinite(v)) bad.push([p.key, `enter a number (valid ${plain(p.valid_html)})`]);
    else if (p.kind === 'integer' && !Number.isInteger(v)) bad.push([p.key, 'enter a whole number']);
    else setPath(config, p.key, v);
  }
  return { config, bad };
}

// The row an error is put at: its parameter's (a mesh.* parameter without a row of its
// own goes to the mesh select), or null (the form-level box) for an error about no one
// field.
function fieldOf(parameter) {
  if (!parameter) return null;
  if (paramOf(parameter)) return parameter;
  if (units === 'si' && siFieldOf(parameter)) return `si.${parameter}`;
  if (parameter.startsWith('mesh')) return 'mesh';
  return null;
}

// Every error an Error (or the worker's plain copy of one) carries: its `errors` list,
// or the error itself.
const errorsOf = (e) =>
  Array.isArray(e?.errors) && e.errors.length
    ? e.errors
    : [{ parameter: e?.parameter ?? null, message: String(e?.message ?? e) }];

function clearMarks() {
  for (const row of document.querySelectorAll('.field.invalid')) {
    row.classList.remove('invalid');
    row.querySelector('.error')?.remove();
    const c = row.querySelector(':is(input, select)');
    c.removeAttribute('aria-invalid');
    c.removeAttribute('aria-describedby');
  }
  $('form-error').hidden = true;
  $('form-error').replaceChildren();
}

// Marks a field (or the form, with key null); a second message for the same place is
// added on a line of its own.
function mark(key, message) {
  const line = document.createElement('div');
  line.textContent = message;
  if (!key) {
    $('form-error').hidden = false;
    $('form-error').append(line);
    return;
  }
  const row = key.startsWith('si.')
    ? document.querySelector(`.field[data-si-key="${key.slice(3)}"]`)
    : document.querySelector(`.field[data-key="${key}"]`);
  const c = row.querySelector(':is(input, select)');
  // In SI mode a Table 1 field is the SI wing's: say so.
  if (units === 'si' && SI.replaces.includes(key)) line.textContent = `from the SI wing: ${message}`;
  let msg = row.querySelector('.error');
  if (!msg) {
    row.classList.add('invalid');
    c.setAttribute('aria-invalid', 'true');
    msg = document.createElement('div');
    msg.className = 'error';
    msg.id = `${c.id}-error`;
    msg.setAttribute('role', 'alert');
    c.setAttribute('aria-describedby', msg.id);
    row.append(msg);
  }
  msg.append(line);
}

const markAll = (e) => {
  for (const { parameter, message } of errorsOf(e)) mark(fieldOf(parameter), message);
};

// Validates the form and marks every invalid field: one validateConfig call lists them
// all. Returns the validated config or null.
function validate() {
  clearMarks();
  let { config, bad } = readForm();
  for (const [key, message] of bad) mark(key, message);
  // SI: the core converts the wing (siConfig); the Table 1 fields it sets show its values.
  let siOk = true;
  if (units === 'si') {
    siApplied = null;
    const si = readSi();
    for (const [key, message] of si.bad) mark(`si.${key}`, message);
    if (si.bad.length) siOk = false;
    else {
      try {
        siApplied = siConfig(si.form, config);
        config = siApplied.config;
        showDerived(config);
      } catch (e) {
        siOk = false;
        markAll(e);
      }
    }
    showScale();
  }
  let result = null;
  validations++;
  try {
    result = validateConfig(config);
  } catch (e) {
    markAll(e);
  }
  const ok = result !== null && bad.length === 0 && siOk;
  showWarning(ok ? meshWarning(result) : null);
  $('run').disabled = !ok || running !== null;
  return ok ? result : null;
}

// The coarse-mesh warning at the mesh field (meshWarning: a mesh coarser than the auto
// mesh for this wing), or none. A warning, not an error: the run stays allowed.
function showWarning(text) {
  const row = document.querySelector('.field[data-key="mesh"]');
  let box = row.querySelector('.warning');
  if (!text) {
    if (box) box.hidden = true;
    return;
  }
  if (!box) {
    box = document.createElement('div');
    box.className = 'warning';
    box.id = 'mesh-warning';
    box.setAttribute('role', 'status');
    row.append(box);
  }
  box.textContent = text;
  box.hidden = false;
}

// ---- the shareable URL: the inputs in the hash, e.g. #sigma=0.4&speeds.max=5 ----------
// (the keys are the schema's; the counts are read only for a custom mesh; estimate=1
// ticks the error-estimate box)

const hashParams = () => new URLSearchParams(location.hash.slice(1));

function fromHash(config) {
  const params = hashParams();
  // The units: with units=si the SI form's texts (si.<key>) too.
  if (SI) {
    const si = params.get('units') === 'si';
    if (si) {
      for (const f of SI.fields) if (params.has(`si.${f.key}`)) siControl(f.key).value = params.get(`si.${f.key}`);
    }
    setUnitsView(si ? 'si' : 'table1');
  }
  const custom = params.get('mesh') === 'custom';
  for (const p of PARAMS) {
    if (!params.has(p.key) || (isCount(p.key) && !custom)) continue;
    setField(config, p.key, params.get(p.key));
  }
  return config;
}

function shareUrl() {
  const params = new URLSearchParams();
  for (const p of PARAMS) params.set(p.key, control(p.key).value.trim());
  if (units === 'si') {
    params.set('units', 'si');
    for (const f of SI.fields) params.set(`si.${f.key}`, siControl(f.key).value.trim());
  }
  if ($('estimate').checked) params.set('estimate', '1');
  return `${location.origin}${location.pathname}#${params.toString()}`;
}

// ---- the mesh view -------------------------------------------------------------------

// The mesh depends only on the fields whose change rebuilds the aerodynamics (configSchema's
// `rebuilds`): a structural change, live or not, keeps the mesh and its drawing.
let meshKey = null;
const meshKeyOf = (config) => JSON.stringify(PARAMS.filter((p) => p.rebuilds === 'aerodynamics').map((p) => getPath(config, p.key)));

function updateMesh(config) {
  const key = meshKeyOf(config);
  if (meshData && key === meshKey) return;
  meshKey = key;
  try {
    meshData = meshPanels(config);
    if (!modeView.draw()) drawMesh($('meshview'), meshData);
    const ar = config.aspect_ratio;
    const d = config.body_diameter_ratio;
    const names = meshData.component_names;
    const counts = names
      .map((n, k) => [n, meshData.components.reduce((s, c) => s + (c === k), 0)])
      .filter(([, c]) => c > 0)
      .map(([n, c]) => `${n} ${c}`)
      .join(', ');
    // Auto or a preset: the count fields show the mesh's counts.
    if (typeof config.mesh !== 'object') showCounts([meshData.chordwise, meshData.spanwise]);
    $('mesh-caption').textContent =
      `Panel mesh: ${meshData.count} surface panels (${counts}), ${meshData.chordwise} chordwise × ${meshData.spanwise} spanwise ` +
      `a wing surface; ${d > 0 ? `wing on a fuselage of diameter ${d} c` : 'wing alone on the reflection plane y = 0'}, ` +
      `exposed semispan ${fmt(ar * 2, 2)} b (AR ${ar})${planformText(config)}; the half model, mirrored in y = 0.`;
  } catch (e) {
    meshData = null;
    const c = $('meshview');
    c.getContext('2d').clearRect(0, 0, c.width, c.height);
    $('mesh-caption').textContent = `No mesh view: ${e.message}`;
  }
}

// Validates the whole form and redraws the mesh view for it.
function refresh() {
  const ok = validate();
  if (ok) updateMesh(ok);
  else {
    meshData = null;
    const c = $('meshview');
    c.getContext('2d').clearRect(0, 0, c.width, c.height);
    $('mesh-caption').textContent = 'The mesh view appears when the inputs are valid.';
  }
  return ok;
}

// ---- running -------------------------------------------------------------------------

let warmUpMs; // the main worker's warm-up, in ms, once it has ended (worker.js)

function newWorker() {
  worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  worker.onmessage = ({ data }) => {
    if (data.type === 'warm-up') {
      warmUpMs = data.ms;
      warmDraw(data);
      return;
    }
    if (modeView.onMessage(data)) return; // the mode view's root and time response
    if (!running || data.id !== running.id) return; // a cancelled run's late message
    if (data.type === 'stage') stage(data);
    else if (data.type === 'result') finish(data);
    else if (data.type === 'error') fail(data.error);
  };
  worker.onerror = (e) => fail({ message: `the worker failed: ${e.message}`, parameter: null, errors: null });
}

// The page's share of the warm-up: the first drawPlots and the first 2-D reference are
// many times slower than the later ones (the drawing code compiled, the canvas's text
// set up; docs/performance.md). The worker's warm-up result is drawn
// once on a detached canvas of the graphs' size with the default 2-D reference, so that
// the first run's graphs and reference take the later runs' time.
function warmDraw({ analysis }) {
  if (!analysis) return;
  const plots = $('plots');
  const c = document.createElement('canvas');
  c.width = plots.clientWidth || 800;
  c.height = plots.clientHeight || 400;
  try {
    drawPlots(c, analysis, { section: sectionOf(defaultConfig()).section });
  } catch {
    // Speed only: the first run draws (and reports) for itself.
  }
}

// The 2-D reference of a configuration (the typical section by Theodorsen, p-k):
// microseconds a speed, so it is always computed, here on the page while the worker runs
// the 3-D analysis on the other core, off the result's path. A failure must not hide
// the 3-D result: it is kept beside it.
function sectionOf(config) {
  try {
    return { section: typicalSection(config, 'theodorsen'), sectionError: null };
  } catch (e) {
    return { section: null, sectionError: { message: String(e?.message ?? e) } };
  }
}

function resetStages() {
  $('stages').replaceChildren(...STAGES.map((s) => {
    const li = document.createElement('li');
    li.dataset.stage = s;
    li.textContent = s;
    return li;
  }));
}

function setStatus(state, text) {
  $('status').dataset.state = state;
  $('status').textContent = text;
}

// A live step's link follows once the input has been still for URL_MS: Chromium commits
// every history.replaceState through the browser process, on the cores the worker and the
// page share, which slows the step (docs/performance.md), and it throttles a page that
// calls it more than about 100 times in 10 s, as a long drag would.
const URL_MS = 250;
let urlTimer = 0;
function shareLater() {
  clearTimeout(urlTimer);
  urlTimer = setTimeout(() => history.replaceState(null, '', shareUrl()), URL_MS);
}

// `live`: a run started by a structural input as it changes (see liveInputs): no error
// estimate (its two refined runs would rebuild the aerodynamics at every step).
function run(live = false) {
  // A validation still pending from the last keystroke would clear the marks of this
  // run's errors when it fires: run() validates now instead, and brings the mesh view
  // up to date (meshPanels takes milliseconds).
  clearTimeout(inputTimer);
  const config = refresh();
  if (!config || running) return;
  if (live) shareLater();
  else {
    clearTimeout(urlTimer);
    history.replaceState(null, '', shareUrl());
  }
  modeView.hold();
  const id = ++runId;
  const t0 = performance.now();
  running = {
    id, t0, live, pass: 'main', marks: {}, config, inputs: inputEvents,
    reference: units === 'si' ? siApplied?.reference ?? null : null,
  };
  // Run is disabled while any run is in flight (a click then would be dropped: run()
  // returns while `running`). Otherwise a live step takes tens of milliseconds and the
  // page changes nothing until its result (each change would cost a frame of style,
  // layout and software raster, on the core the worker needs): no stages, status or clock.
  $('run').disabled = true;
  if (!live) {
    $('cancel').disabled = false;
    setStatus('running', 'running…');
    // The stage chips and the clock only for a run still going after PROGRESS_MS.
    running.progress = setTimeout(showProgress, PROGRESS_MS);
  }
  worker.postMessage({ id, config, wingAlone: $('ov-wing').checked });
  // The estimate's two runs start at once, beside the main one (another core); a run of
  // another configuration discards the last estimate.
  if ($('estimate').checked && !live) startEstimate(config);
  else stopEstimate();
  showEstimate();
  // A live step's 2-D reference waits until its result is drawn (finish): computed here,
  // beside the worker, it takes the core the worker needs when another program holds
  // the second (docs/performance.md). A run's is computed here, while the worker builds
  // the aerodynamics.
  running.section = live && last ? null : sectionOf(config);
}

// ---- live structural inputs ------------------------------------------------------------
// A field whose change keeps the aerodynamic ROM (configSchema's `rebuilds`: the Table 1
// structure, γ, n_q, n_e) re-runs as it changes once there is a result: the worker's kept
// model redoes only the structure, the coupling and the sweep. Arrow keys step the value
// (Shift: ten steps), and dragging across the field changes it, a step every 4 px. A
// change during a run is taken up when the run ends (the latest value only).
let livePending = false;
let lastRun = null;

function liveChange() {
  if (!last) return;
  if (running) {
    livePending = true;
    return;
  }
  run(true);
}

// The step of a value: a tenth of its leading decade (0.01 for 0.4, 1 for 20).
const stepOf = (v) => (v === 0 || !Number.isFinite(v) ? 0.01 : 10 ** (Math.floor(Math.log10(Math.abs(v))) - 1));

function liveInputs() {
  for (const p of PARAMS.filter((q) => q.rebuilds === 'structure' && q.kind !== 'choice')) {
    makeLive(control(p.key), p.kind === 'integer');
  }
}

// Arrow keys and dragging step a live field (`integer`: by 1).
function makeLive(input, integer) {
  const p = { kind: integer ? 'integer' : 'number' };
  {
    input.classList.add('live');
    input.title = 'changes re-run at once (arrow keys step it, or drag across it)';
    const set = (v) => {
      input.value = p.kind === 'integer' ? String(Math.round(v)) : String(Number(v.toPrecision(10)));
      input.dispatchEvent(new Event('input', { bubbles: true }));
    };
    input.addEventListener('keydown', (e) => {
      // An empty optional field (an SI tip value) stays empty.
      if ((e.key !== 'ArrowUp' && e.key !== 'ArrowDown') || input.value.trim() === '') return;
      const v = Number(input.value);
      if (!Number.isFinite(v)) return;
      e.preventDefault();
      const step = (p.kind === 'integer' ? 1 : stepOf(v)) * (e.shiftKey ? 10 : 1);
      set(v + (e.key === 'ArrowUp' ? step : -step));
    });
    let drag = null;
    input.addEventListener('pointerdown', (e) => {
      const v = Number(input.value);
      if (Number.isFinite(v) && input.value.trim() !== '') drag = { x: e.clientX, v, step: p.kind === 'integer' ? 1 : stepOf(v), moved: false };
    });
    input.addEventListener('pointermove', (e) => {
      if (!drag || !(e.buttons & 1)) return;
      const dx = e.clientX - drag.x;
      if (!drag.moved && Math.abs(dx) < 4) return;
      if (!drag.moved) input.setPointerCapture(e.pointerId);
      drag.moved = true;
      e.preventDefault();
      const v = drag.v + Math.round(dx / 4) * drag.step;
      if (String(v) !== input.value) set(v);
    });
    const end = () => (drag = null);
    input.addEventListener('pointerup', end);
    input.addEventListener('pointercancel', end);
  }
}

// A run's stage chips and clock appear only once it has taken PROGRESS_MS: a shorter run
// (the default case is one) goes from the click to its result with no frame
// between (each stage's chips and status, and each tick of the clock, cost a frame of
// style, layout and software raster, on the two cores the worker shares with the page),
// and a progress display that would flash for a tenth of a second tells nothing.
const PROGRESS_MS = 150;
function showProgress() {
  if (!running || running.live) return;
  running.shown = true;
  resetStages();
  $('pass').textContent = '';
  const t0 = running.t0;
  running.timer = setInterval(() => ($('elapsed').textContent = `${((performance.now() - t0) / 1000).toFixed(1)} s`), 100);
  if (running.stage) stage(running.stage);
}

function stage(data) {
  const { pass, stage: name } = data;
  if (running.live) return;
  running.stage = data;
  if (!running.shown) return;
  if (pass !== running.pass) {
    running.pass = pass;
    resetStages();
    $('pass').textContent = `pass 2: ${pass}`;
  }
  const items = [...$('stages').children];
  const k = STAGES.indexOf(name);
  items.forEach((li, i) => (li.dataset.state = i < k ? 'done' : i === k ? 'active' : ''));
  setStatus('running', `${pass === 'main' ? '' : `${pass}: `}${name}…`);
}

function stopRun() {
  clearTimeout(running.progress);
  clearInterval(running.timer);
  // A live step's form was valid when it started (run validates it); untouched since, it
  // still is, and only Run comes back (a validation would add to every step).
  const untouched = running.live && running.inputs === inputEvents;
  running = null;
  // The estimate's runs may go on: Cancel stops them.
  $('cancel').disabled = !(estimate && !estimate.done);
  if (untouched) $('run').disabled = false;
  else validate();
}

function finish(data) {
  const { t0, config, reference, live, section } = running;
  const arrived = performance.now() - t0;
  const secs = (arrived / 1000).toFixed(2);
  // Until a live step's own 2-D reference is computed (below), the last one stays.
  const shown = section ?? { section: last.section, sectionError: last.sectionError };
  last = { config, reference, analysis: data.analysis, wing: data.wing, ...shown };
  // The graphs first: the canvas reads its size from a layout that no text of this
  // result has changed yet (drawn after them, it would force a layout).
  redraw();
  // Per-stage milliseconds of the main pass in the chips (a stage the run kept: its name).
  const ran = new Map(data.analysis.timings);
  for (const li of $('stages').children) {
    const ms = ran.get(li.dataset.stage);
    li.dataset.state = 'done';
    li.textContent = ms === undefined ? li.dataset.stage : `${li.dataset.stage} ${ms < 10 ? ms.toFixed(1) : ms.toFixed(0)} ms`;
  }
  $('elapsed').textContent = `${secs} s`;
  $('pass').textContent = data.wing ? 'wing-body and wing alone:' : '';
  stopRun();
  setStatus('done', `done in ${secs} s`);
  showResults(false);
  // Where the run's time went (ms from the click or key): the worker's analysis and its
  // whole reply, the reply's arrival, the graphs and results drawn.
  lastRun = { analysis: data.wall, worker: data.total, arrived, drawn: performance.now() - t0 };
  showEstimate();
  modeView.onResult(last, live);
  if (!section) {
    setTimeout(() => {
      if (last.config !== config) return; // a newer result has its own
      Object.assign(last, sectionOf(config));
      redraw();
      showResults(false);
    });
  }
  if (livePending) {
    livePending = false;
    liveChange();
  }
}

function fail(error) {
  if (!running) return;
  livePending = false;
  modeView.resume();
  stopRun();
  stopEstimate();
  showEstimate();
  setStatus('error', 'error');
  $('elapsed').textContent = '–';
  markAll(error);
}

// Cancel stops the main run and the estimate's runs; with only the estimate running it
// stops that, and the results stay.
function cancel() {
  const estimating = estimate && !estimate.done;
  stopEstimate();
  showEstimate();
  if (!running) {
    if (estimating) setStatus('cancelled', 'estimate cancelled');
    $('cancel').disabled = true;
    return;
  }
  worker.terminate();
  newWorker();
  modeView.resume();
  stopRun();
  resetStages();
  $('elapsed').textContent = '–';
  setStatus('cancelled', 'cancelled');
}

// ---- the error estimate ----------------------------------------------------------------

// The configuration's two refined runs (refinedConfigs: 1.5× chordwise panels, 1.5×
// strips) in the second worker, one after the other; an estimate of the same
// configuration already running or done is kept.
function startEstimate(config) {
  const key = JSON.stringify(config);
  if (estimate?.key === key && !estimate.error) return;
  stopEstimate();
  let refined;
  try {
    refined = refinedConfigs(config);
  } catch (e) {
    estimate = { id: ++estId, key, speeds: [], done: true, error: e.message };
    return;
  }
  const id = ++estId;
  estimate = {
    id, key, meshes: refined.map((c) => [c.mesh.chordwise, c.mesh.spanwise]),
    speeds: [undefined, undefined], done: false, error: null, t0: performance.now(), ms: null, at: 0,
  };
  if (!estWorker) newEstWorker();
  refined.forEach((c, k) => estWorker.postMessage({ id: `${id}.${k}`, config: c, wingAlone: false }));
  $('cancel').disabled = false;
}

// Discards the estimate; its runs, if still going, are stopped with their worker.
function stopEstimate() {
  if (estimate && !estimate.done && estWorker) {
    estWorker.terminate();
    estWorker = null;
  }
  estimate = null;
  if (!running) $('cancel').disabled = true;
}

function newEstWorker() {
  estWorker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  estWorker.onmessage = ({ data }) => {
    const [id, k] = String(data.id).split('.').map(Number);
    if (!estimate || id !== estimate.id || estimate.done) return; // a discarded estimate's
    if (data.type === 'stage') {
      estimate.at = k;
    } else if (data.type === 'result') {
      estimate.speeds[k] = data.analysis.flutter?.speed ?? null;
      if (estimate.speeds.every((u) => u !== undefined)) {
        estimate.done = true;
        estimate.ms = performance.now() - estimate.t0;
        if (!running) $('cancel').disabled = true;
      }
    } else if (data.type === 'error') {
      estimate.done = true;
      estimate.error = data.error.message;
      if (!running) $('cancel').disabled = true;
    }
    showEstimate();
  };
  estWorker.onerror = (e) => {
    if (!estimate) return;
    estimate.done = true;
    estimate.error = `the estimate's worker failed: ${e.message}`;
    showEstimate();
  };
}

// The ± beside U_F and the estimate's row, for the results shown: a note "estimating…"
// while the refined runs go, then ± speedError(U_F, [u_c, u_s]).
function showEstimate() {
  const pm = $('uf-error');
  const note = $('estimate-note');
  const detail = $('estimate-detail');
  const on = $('estimate').checked;
  pm.dataset.value = '';
  pm.textContent = '';
  note.textContent = '';
  $('row-estimate').hidden = !on;
  detail.textContent = 'Run for two more analyses, with 1.5× the chordwise panels and 1.5× the strips';
  // The configuration whose results are (or are about to be) shown.
  const target = running?.config ?? last?.config;
  if (!on || !estimate || !target || estimate.key !== JSON.stringify(target)) return;
  if (estimate.error) {
    note.textContent = 'no estimate';
    detail.textContent = `no estimate: ${estimate.error}`;
    return;
  }
  const meshes = estimate.meshes.map(([c, s], k) => {
    const u = estimate.speeds[k];
    return `${c} × ${s} (${k ? '1.5× strips' : '1.5× chordwise'})${u === undefined ? '' : `: ${u === null ? 'no flutter' : fmt(u)}`}`;
  }).join('; ');
  if (!estimate.done || running) {
    note.textContent = estimate.done ? 'estimating…' : `estimating… ${estimate.at + 1}/2`;
    detail.textContent = `${estimate.done ? 'ran' : 'running'} ${meshes}…`;
    return;
  }
  detail.textContent = `${meshes}; ${(estimate.ms / 1000).toFixed(2)} s in a second worker`;
  const u = last.analysis.flutter?.speed;
  const [uc, us] = estimate.speeds;
  if (u == null) return;
  if (uc == null || us == null) {
    note.textContent = 'no estimate';
    detail.textContent += '; no flutter on a refined mesh';
    return;
  }
  const err = speedError(u, [uc, us]);
  pm.dataset.value = String(err);
  pm.textContent = `± ${fmt(err)}`;
}

// ---- results -------------------------------------------------------------------------

function overlays() {
  return {
    section: $('ov-section').checked ? last.section : null,
    wingAlone: $('ov-wing').checked ? last.wing : null,
    selected: modeView.selected(),
    // A wing in SI units: the speed axis in m/s TAS.
    reference: last.reference ?? null,
  };
}

// The graphs. The mesh view and the free response are the mode view's: it draws them
// when its root and response for a new result arrive (modeview.js), and the plain mesh
// is drawn when the mesh changes (updateMesh), so a result redraws neither.
function redraw() {
  if (last) drawPlots($('plots'), last.analysis, overlays());
}

// The results of `last` in the panel, and the graphs unless `graphs` is false (drawn
// already).
function showResults(graphs = true) {
  const { analysis: r, section, wing } = last;
  const f = r.flutter;
  $('uf').textContent = f ? fmt(f.speed) : `none up to ${last.config.speeds.max}`;
  $('uf').dataset.value = f ? String(f.speed) : '';
  $('wf').textContent = f ? fmt(f.frequency) : '–';
  $('kf').textContent = f ? fmt(f.reduced_frequency) : '–';
  // Branches are numbered by the in-vacuo mode they start from (1 = the lowest).
  $('branch').innerHTML = f
    ? `from in-vacuo mode ${f.branch} (ω<sub>${f.branch}</sub> = ${fmt(r.frequencies[f.branch - 1], 3)} ω<sub>θ</sub>)`
    : '–';
  $('ud').textContent = r.divergence == null ? 'none' : fmt(r.divergence);
  $('uf2d').textContent = section?.flutter ? fmt(section.flutter.speed) : section ? 'none' : last.sectionError?.message ?? '–';
  $('row-wing').hidden = !wing;
  $('ufwing').textContent = wing?.flutter ? fmt(wing.flutter.speed) : 'none';
  $('freqs').textContent = r.frequencies.map((w) => fmt(w)).join(', ');
  const m = r.mesh;
  $('mesh').textContent = `${m.body} surface + ${m.wake} wake panels (${m.chordwise} × ${m.spanwise} a surface), ${r.aero_states} aerodynamic states`;
  const total = r.timings.reduce((s, [, ms]) => s + ms, 0);
  $('timings').textContent = `${r.timings.map(([k, ms]) => `${k} ${ms.toFixed(0)}`).join(' · ')}; total ${total.toFixed(0)}`;
  showMargin(r);
  showSi(r);
  showStateSpace(r);
  $('plots-empty').hidden = true;
  $('csv').disabled = false;
  $('json').disabled = false;
  if (graphs) redraw();
}

// ---- the flutter margin and the state-space export -----------------------------------

// U_F/V_D and whether it clears 1.2 V_D (14 CFR 23.629(c)), with a design dive speed.
function showMargin(r) {
  const m = r.margin;
  $('row-margin').hidden = !m;
  if (!m) return;
  const word = m.clears === true ? 'clears 1.2 V_D' : m.clears === false ? 'does not clear 1.2 V_D' : 'cannot tell';
  $('margin').textContent = m.ratio == null ? '–' : fmt(m.ratio, 3);
  $('margin').dataset.clears = String(m.clears);
  $('margin-verdict').textContent = `${word}: ${m.verdict}`;
}

// The speed the export is offered at: U_F, else the sweep's last speed.
function showStateSpace(r) {
  const u = r.flutter?.speed ?? last.config.speeds.max;
  $('ss-speed').value = String(Number(u.toPrecision(6)));
  $('ss-speed').disabled = false;
  $('ss-download').disabled = false;
  $('ss-note').textContent = '';
}

// The system of the results' configuration at the chosen speed (stateSpace builds the
// model again, as long as an analysis: the note shows while it runs).
function downloadStateSpace() {
  const speed = Number($('ss-speed').value.replace('−', '-'));
  $('ss-note').textContent = 'building…';
  setTimeout(() => {
    try {
      const s = stateSpace(last.config, speed);
      download(`bemrom-state-space-U${speed}.json`, 'application/json', JSON.stringify(s, null, 2));
      $('ss-note').textContent = `${s.states.length} states, ${s.inputs.length} inputs, ${s.outputs.length} outputs`;
    } catch (e) {
      $('ss-note').textContent = e.message;
    }
  }, 20);
}

function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// ---- start ---------------------------------------------------------------------------

async function main() {
  // The form first, from pkg/schema.json (configSchema() and defaultConfig() as
  // build-pkg.sh wrote them), while the wasm downloads and compiles (streaming); without
  // that file, from the module once it is there.
  const solver = init();
  let early = null;
  try {
    early = await (await fetch(new URL('../pkg/schema.json', import.meta.url))).json();
  } catch {
    early = null;
  }
  try {
    if (!early?.schema) {
      await solver;
      early = { schema: configSchema(), defaults: defaultConfig() };
    }
    schema = early.schema;
    PARAMS = schema.params;
    PRESETS = Object.fromEntries(schema.presets.map((p) => [p.name, p]));
    STAGES = schema.stages;
    defaults = early.defaults;
    buildForm();
    liveInputs();
    buildCases();
    resetStages();
    fill(fromHash(structuredClone(defaults)));
    setStatus('loading', 'loading the solver…');
    await solver;
  } catch (e) {
    setStatus('error', 'could not load the WebAssembly module');
    mark(null, `The WebAssembly module did not load: ${e.message}`);
    return;
  }
  // The SI form, from the core's table of it (siSchema).
  SI = early.si ?? siSchema();
  buildSiForm();
  // Again with the solver: the auto mesh's counts come from meshPanels.
  fill(fromHash(structuredClone(defaults)));
  $('estimate').checked = hashParams().get('estimate') === '1';
  showEstimate();
  newWorker();
  // Once, as the page opens: the worker's warm-up (worker.js) so that the first run is
  // as fast as the next. A worker started after a cancel does without.
  worker.postMessage({ type: 'warm-up' });
  modeView.init({ send: (message) => worker.postMessage(message), changed: () => last && drawPlots($('plots'), last.analysis, overlays()) });
  for (const r of document.querySelectorAll('input[name="units"]')) r.addEventListener('change', () => switchUnits(r.value));
  studyView.init({ params: () => PARAMS, config: () => validate(), shareUrl });
  $('inputs').addEventListener('input', (e) => {
    inputEvents++;
    if (e.target.name === 'units') return; // switchUnits
    if (e.target.name === 'si.air') showAir();
    if (siFieldOf(e.target.name)?.rebuilds === 'structure') liveChange();
    // Editing a count makes the mesh custom; choosing auto or a preset shows its counts.
    if (isCount(e.target.name)) control('mesh').value = 'custom';
    if (e.target.name === 'mesh' && e.target.value !== 'custom') showCounts(counts(readForm().config));
    if (paramOf(e.target.name)?.rebuilds === 'structure') liveChange();
    clearTimeout(inputTimer);
    inputTimer = setTimeout(() => {
      const ok = altersMesh(e.target.name) || !meshData ? refresh() : validate();
      if (ok) history.replaceState(null, '', shareUrl());
    }, 120);
  });
  $('inputs').addEventListener('submit', (e) => {
    e.preventDefault();
    run();
  });
  $('cancel').addEventListener('click', cancel);
  $('reset').addEventListener('click', () => {
    fillSi(null);
    fill(defaults);
    refresh();
    history.replaceState(null, '', location.pathname);
  });
  $('ov-section').addEventListener('change', redraw);
  $('ov-wing').addEventListener('change', redraw);
  $('csv').addEventListener('click', () => download('bemrom-flutter.csv', 'text/csv', branchesCsv(last.analysis)));
  $('ss-download').addEventListener('click', downloadStateSpace);
  $('json').addEventListener('click', () => {
    // With the estimate shown, flutter.speed_error as the CLI's --error-estimate gives it.
    const analysis = structuredClone(last.analysis);
    const err = Number($('uf-error').dataset.value || NaN);
    if (analysis.flutter && Number.isFinite(err)) analysis.flutter.speed_error = err;
    download('bemrom-flutter.json', 'application/json',
      JSON.stringify({
        config: last.config, analysis, typical_section: last.section, wing_alone: last.wing,
        ...(last.reference ? { si: siResults(last.analysis, last.reference) } : {}),
      }, null, 2));
  });
  // Ticked after a run: the estimate of the results shown (or of the run going on).
  $('estimate').addEventListener('change', () => {
    const target = running?.config ?? last?.config;
    if ($('estimate').checked && target) startEstimate(target);
    else if (!$('estimate').checked) stopEstimate();
    showEstimate();
    history.replaceState(null, '', shareUrl());
  });
  $('share').addEventListener('click', async () => {
    const url = shareUrl();
    history.replaceState(null, '', url);
    try {
      await navigator.clipboard.writeText(url);
      $('share').textContent = 'Link copied';
    } catch {
      $('share').textContent = 'Link in address bar';
    }
    setTimeout(() => ($('share').textContent = 'Copy link'), 1500);
  });
  // Redraw at the new size (and devicePixelRatio) when the window or layout changes.
  let pending = 0;
  const later = () => {
    cancelAnimationFrame(pending);
    pending = requestAnimationFrame(redraw);
  };
  window.addEventListener('resize', later);
  new ResizeObserver(later).observe($('plots'));
  new ResizeObserver(later).observe($('meshview'));
  new ResizeObserver(later).observe($('timeview'));
  // A shared link pasted into this tab changes only the hash: refill the form from it.
  window.addEventListener('hashchange', () => {
    fill(fromHash(structuredClone(defaults)));
    $('estimate').checked = hashParams().get('estimate') === '1';
    showEstimate();
    refresh();
  });
  refresh();
  setStatus('ready', 'ready');
  // Offline: the service worker keeps a copy of the page and pkg/ (network first).
  if ('serviceWorker' in navigator) navigator.serviceWorker.register('./sw.js').catch(() => {});
}

// The CSP probe (csp-probe.js) here and in a worker of its own, started like the
// analysis's: what each did with an eval and a fetch of `url` (another origin).
async function probeCsp(url) {
  const page = await cspProbe(document, url);
  const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  const inWorker = await new Promise((ok) => {
    w.onmessage = ({ data }) => data.type === 'probe' && ok(data.result);
    w.onerror = (e) => ok({ error: `the worker failed: ${e.message}` });
    w.postMessage({ probe: url });
  });
  w.terminate();
  return { page, worker: inWorker };
}

// For the end-to-end test and for debugging from the console.
// `fields`: the schema's parameters the form was built from; `validations`: how many
// times validate() has called validateConfig; `cspProbe(url)`: the CSP probe.
window.bemromPage = {
  violations,
  cspProbe: probeCsp,
  get fields() { return PARAMS; },
  get last() { return last; },
  get estimate() { return estimate; },
  get validations() { return validations; },
  // The last run's times (finish()).
  get lastRun() { return lastRun; },
  // How long the main worker's warm-up took (ms; undefined until it ends, null if it failed).
  get warmUpMs() { return warmUpMs; },
  // The units shown, and the last siConfig result of the SI form (its structure is the
  // CLI's --structure file, its air the CLI's --altitude or --density).
  get units() { return units; },
  get si() { return siApplied; },
};
main();

// ", taper λ 0.5, quarter-chord sweep Λ 30°" for a non-rectangular planform, else "".
function planformText(config) {
  const taper = config.taper_ratio ?? 1;
  const sweep = config.sweep_deg ?? 0;
  const parts = [];
  if (taper !== 1) parts.push(`taper λ ${taper}`);
  if (sweep !== 0) parts.push(`quarter-chord sweep Λ ${sweep}°`);
  return parts.length ? `, ${parts.join(', ')}` : '';
}

// ---- the units switch: Table 1 (dimensionless) or a wing in SI units ------------------
// The SI form's fields come from siSchema() (the core's table, src/structure/si_form.rs);
// the core converts them (siConfig: the --structure file's conversion and the air's) and,
// for a kept reference, back (siForm). In SI mode the Table 1 fields the wing sets
// (siSchema().replaces: σ, a, x_α, μ̃, r_α, the beam's taper, AR, V_D) show its values,
// read-only; the results gain m/s, knots and Hz (siResults) and the graphs a speed axis
// in m/s TAS.

// One fieldset a group, a row a field, as buildForm's.
function buildSiForm() {
  const box = $('si-groups');
  for (const group of SI.groups) {
    const fs = document.createElement('fieldset');
    fs.className = 'group';
    const legend = document.createElement('legend');
    legend.textContent = group;
    fs.append(legend);
    for (const f of SI.fields.filter((q) => q.group === group)) {
      const row = document.createElement('div');
      row.className = 'field';
      row.dataset.siKey = f.key;
      row.dataset.kind = f.kind;
      if (f.when) row.dataset.when = f.when.join('=');
      const id = `si-${f.key}`;
      const label = document.createElement('label');
      label.className = 'sym';
      label.htmlFor = id;
      label.innerHTML = f.symbol_html;
      const what = document.createElement('span');
      what.className = 'what';
      what.innerHTML = f.meaning_html;
      const range = document.createElement('span');
      range.className = 'range';
      if (f.kind === 'choice') range.textContent = f.note;
      else range.innerHTML = `valid ${f.valid_html}${f.note ? `; ${f.note}` : ''}`;
      what.append(range);
      let c;
      if (f.kind === 'choice') {
        c = document.createElement('select');
        for (const o of f.choices) c.append(new Option(o.label, o.value));
      } else {
        c = document.createElement('input');
        c.type = 'text';
        c.inputMode = 'decimal';
        c.spellcheck = false;
        if (f.kind === 'optional' && !f.when) c.placeholder = f.key.endsWith('_tip') ? 'root' : 'none';
      }
      c.id = id;
      c.name = `si.${f.key}`;
      row.append(label, what, c);
      if (f.kind !== 'choice') {
        const unit = document.createElement('span');
        unit.className = 'unit';
        unit.innerHTML = f.unit_html;
        row.append(unit);
        if (f.rebuilds === 'structure') makeLive(c, false);
      }
      fs.append(row);
    }
    box.append(fs);
  }
  const scale = document.createElement('div');
  scale.className = 'si-scale';
  scale.id = 'si-scale';
  box.lastElementChild.append(scale);
  fillSi(null);
}

// The SI form's texts from a form object (siForm's), or the table's defaults (null).
function fillSi(form) {
  for (const f of SI.fields) {
    const c = siControl(f.key);
    if (f.kind === 'choice') c.value = form?.[f.key] ?? f.choices[0].value;
    else {
      const v = form ? form[f.key] : f.default;
      // 12 digits: a value computed back from Table 1 reads as it was typed.
      c.value = v == null || !Number.isFinite(v) ? '' : String(Number(v.toPrecision(12)));
    }
  }
  showAir();
}

// Only the chosen air's field.
function showAir() {
  const air = siControl('air').value;
  for (const row of document.querySelectorAll('#si-groups .field[data-when]')) row.hidden = row.dataset.when !== `air=${air}`;
}

// The SI form as siConfig takes it, or the fields that are not numbers. An empty optional
// field is left out (the tip's values: the root's; V_D: none); the air's other field is
// sent only when it is a number.
function readSi() {
  const form = {};
  const bad = [];
  for (const f of SI.fields) {
    const c = siControl(f.key);
    if (f.kind === 'choice') {
      form[f.key] = c.value;
      continue;
    }
    const text = c.value.trim();
    const v = Number(text.replace('−', '-'));
    const shown = !c.closest('.field').hidden;
    if (text === '' && f.kind === 'optional' && !(f.when && shown)) continue;
    if (text === '' || !Number.isFinite(v)) {
      if (shown) bad.push([f.key, `enter a number (valid ${plain(f.valid_html)} ${plain(f.unit_html)})`]);
    } else form[f.key] = v;
  }
  return { form, bad };
}

// The Table 1 fields the SI wing sets, with its values (full precision: Table 1 then
// runs the same configuration, bit for bit).
function showDerived(config) {
  for (const key of SI.replaces) control(key).value = String(getPath(config, key));
}

// The speed scale bω_θ under the SI form: the sweep's speeds are in it.
function showScale() {
  const box = $('si-scale');
  if (!box) return;
  const a = siApplied;
  const sp = a?.config.speeds;
  box.textContent = a
    ? `speed scale bω_θ = ${fmt(a.speed_scale, 3)} m/s: the sweep's U = ${sp.min} … ${sp.max} bω_θ (Speeds) ` +
      `is ${fmt(a.speeds_tas[0], 1)} … ${fmt(a.speeds_tas[1], 1)} m/s TAS`
    : '';
}

// The form in `to` units: the SI groups shown or not, the Table 1 fields the wing sets
// read-only in SI mode.
function setUnitsView(to) {
  units = to;
  for (const r of document.querySelectorAll('input[name="units"]')) r.checked = r.value === to;
  $('si-groups').hidden = to !== 'si';
  $('inputs').dataset.units = to;
  for (const key of SI.replaces) {
    const c = control(key);
    c.disabled = to === 'si';
    c.closest('.field').classList.toggle('derived', to === 'si');
    c.closest('.field').title = to === 'si' ? 'set by the SI wing (switch to Table 1 to edit it)' : '';
  }
  if (to !== 'si') siApplied = null;
}

// The texts of the fields a round trip compares: the Table 1 fields the SI wing sets and
// those its conversion reads (the planform's taper and sweep set the beam's length).
const tableTexts = () => [...SI.replaces, ...SI.reads].map((k) => control(k).value.trim());
const siTexts = () => SI.fields.map((f) => siControl(f.key).value);

// The switch. SI → Table 1: the Table 1 fields keep the values the wing maps to, and the
// SI texts are kept with those values and the wing's reference (its chord, ω_θ and air).
// Table 1 → SI: if those Table 1 fields are as they were left, the kept SI texts come
// back as they were (the round trip is exact: the same texts, the same configuration);
// else the core's inverse (siForm) gives the wing of the Table 1 values with the kept
// reference (or the default wing's, when nothing was kept), shown to 12 digits.
function switchUnits(to) {
  if (to === units || !SI) return;
  if (to === 'table1') {
    const si = readSi();
    let applied = null;
    try {
      applied = si.bad.length ? null : siConfig(si.form, readForm().config);
    } catch {
      applied = null;
    }
    if (applied) showDerived(applied.config);
    siKept = { texts: siTexts(), table: applied ? tableTexts() : null, form: applied ? si.form : null, reference: applied?.reference ?? null };
    setUnitsView('table1');
  } else {
    const kept = siKept;
    setUnitsView('si');
    if (kept?.table && kept.table.every((t, i) => t === tableTexts()[i])) {
      SI.fields.forEach((f, i) => (siControl(f.key).value = kept.texts[i]));
      showAir();
    } else {
      const { config, bad } = readForm();
      let base = kept?.form ? kept : null;
      try {
        if (!base) {
          fillSi(null);
          const form = readSi().form;
          base = { form, reference: siConfig(form, config).reference };
        }
        if (bad.length === 0) fillSi(siForm(config, base.form, base.reference));
      } catch {
        // An invalid Table 1 form: the SI form keeps its texts and shows its own errors.
      }
    }
  }
  refresh();
  history.replaceState(null, '', shareUrl());
}

// The results in SI units beside the dimensionless ones (siResults: the core's
// conversion of the analysis with the run's reference); data-* hold the full values.
function showSi(r) {
  const rows = document.querySelectorAll('#results tr.si');
  const ref = last.reference;
  for (const row of rows) row.hidden = !ref;
  if (!ref) return;
  const si = siResults(r, ref);
  last.si = si;
  const speed = (el, s) => {
    el.dataset.tas = s ? String(s.tas) : '';
    el.dataset.eas = s ? String(s.eas) : '';
    el.dataset.tasKnots = s ? String(s.tas_knots) : '';
    el.dataset.easKnots = s ? String(s.eas_knots) : '';
    el.textContent = s
      ? `${fmt(s.tas, 2)} m/s TAS, ${fmt(s.eas, 2)} m/s EAS; ${fmt(s.tas_knots, 1)} kn TAS, ${fmt(s.eas_knots, 1)} kn EAS` +
        (s.mach == null ? '' : `; Mach ${fmt(s.mach, 3)}`)
      : 'none';
  };
  speed($('uf-si'), si.flutter?.speed ?? null);
  $('wf-si').textContent = si.flutter ? fmt(si.flutter.frequency_hz, 3) : '–';
  $('wf-si').dataset.value = si.flutter ? String(si.flutter.frequency_hz) : '';
  speed($('ud-si'), si.divergence);
  $('row-vd-si').hidden = !si.design_dive_speed;
  if (si.design_dive_speed) {
    const [vd, req] = [si.design_dive_speed, si.required];
    $('vd-si').dataset.eas = String(vd.eas);
    $('vd-si').textContent = `V_D ${fmt(vd.eas, 2)} m/s EAS (${fmt(vd.tas, 2)} m/s TAS), 1.2 V_D ${fmt(req.eas, 2)} m/s EAS (${fmt(req.tas, 2)} m/s TAS)`;
  }
  $('freqs-si').textContent = si.frequencies_hz.map((f) => fmt(f, 3)).join(', ');
  const a = si.reference.atmosphere;
  $('air-si').textContent = `b = ${si.reference.semichord} m, ω_θ = ${fmt(si.reference.omega_theta, 3)} rad/s, ` +
    `bω_θ = ${fmt(si.speed_scale, 3)} m/s; ρ = ${fmt(si.reference.density, 5)} kg/m³` +
    (a ? ` (ISA at ${a.altitude} m: T = ${fmt(a.temperature, 2)} K, a = ${fmt(a.speed_of_sound, 2)} m/s)` : '');
}
