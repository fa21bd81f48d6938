// The bemrom page: the form, validation at the fields, the worker that runs the
// analysis, progress, the graphs and the mesh view (drawn by the wasm module through
// web-sys), results, downloads and the shareable URL.
import init, { defaultConfig, validateConfig, drawPlots, meshPanels, drawMesh } from '../pkg/bemrom.js';

// Every input of the page. `key` is the configuration field (a dotted path into
// speeds or fuselage); ranges are those Config::validate checks (src/config.rs). Symbols are HTML.
const FIELDS = [
  { group: 'Structure (Table 1)' },
  { key: 'sigma', sym: 'σ', what: 'bending/torsion frequency ratio ω<sub>h</sub>/ω<sub>θ</sub>', unit: '–', range: '(0, 5]' },
  { key: 'a', sym: 'a', what: 'elastic axis at (1 + a)b aft of the leading edge', unit: 'b', range: '(−1, 1)' },
  { key: 'x_alpha', sym: 'x<sub>α</sub>', what: 'static unbalance: c.g. aft of the elastic axis', unit: 'b', range: '(−1, 1)' },
  { key: 'mass_ratio', sym: 'μ̃', what: 'mass ratio m/(πρb²)', unit: '–', range: '(0, 100000]' },
  { key: 'r_alpha', sym: 'r<sub>α</sub>', what: 'radius of gyration about the elastic axis', unit: 'b', range: '(0, 2], > |x<sub>α</sub>|' },
  { key: 'structural_damping', sym: 'γ', what: 'modal critical-damping ratio of every mode', unit: '–', range: '[0, 1)' },
  { group: 'Geometry' },
  { key: 'aspect_ratio', sym: 'AR', what: 'aspect ratio: exposed semispan / chord', unit: '–', range: '[0.1, 200]' },
  { key: 'body_diameter_ratio', sym: 'D/c', what: 'body diameter / chord (0 = wing alone)', unit: '–', range: '0 or [1.25 t/c, min(2, 2 AR)]' },
  { key: 'thickness_ratio', sym: 't/c', what: 'thickness ratio of the NACA 00xx section', unit: '–', range: '[0.01, 0.4]' },
  { key: 'fuselage.length', sym: 'L', what: 'fuselage length (with D/c &gt; 0)', unit: 'c', range: '(0, 100]' },
  { key: 'fuselage.wing_position', sym: 'x<sub>LE</sub>', what: 'wing root leading edge behind the nose', unit: 'c', range: 'l<sub>n</sub> to L − l<sub>t</sub> − 1 (root chord on the cylinder)' },
  { key: 'fuselage.nose_length', sym: 'l<sub>n</sub>', what: 'ellipsoidal nose length', unit: 'c', range: '(0, L)' },
  { key: 'fuselage.tail_length', sym: 'l<sub>t</sub>', what: 'ellipsoidal tail length', unit: 'c', range: '(0, L − l<sub>n</sub>)' },
  { group: 'Numerics' },
  {
    key: 'mesh', sym: 'mesh', what: 'panels per surface, chordwise × spanwise', unit: '', range: 'preset',
    options: [['coarse', 'coarse 16×10'], ['medium', 'medium 16×24'], ['paper', 'paper 16×50'], ['custom', 'custom n_c × n_s']],
    note: 'coarse is fast; paper is the paper’s mesh',
  },
  { key: 'mesh.chordwise', sym: 'n<sub>c</sub>', what: 'chordwise panels a surface (custom mesh)', unit: '–', range: '2–200', int: true },
  { key: 'mesh.spanwise', sym: 'n<sub>s</sub>', what: 'spanwise strips (custom mesh)', unit: '–', range: '1–500', int: true },
  { key: 'aero_modes', sym: 'n<sub>a</sub>', what: 'aerodynamic modes kept in the ROM', unit: '–', range: '1–4000, ≤ wake panels − strips', int: true },
  { key: 'struct_modes', sym: 'n<sub>q</sub>', what: 'structural (beam) modes', unit: '–', range: '1 – min(50, 3 × beam elements)', int: true },
  { key: 'beam_elements', sym: 'n<sub>e</sub>', what: 'beam finite elements', unit: '–', range: '2–1000', int: true },
  { key: 'wake_length', sym: 'L<sub>w</sub>', what: 'wake length', unit: 'c', range: '(0, 5000]' },
  { key: 'wake_rows', sym: 'R', what: 'wake rows: δ = L<sub>w</sub>/R = UΔt', unit: '–', range: '1–2000', int: true },
  {
    key: 'wake_model', sym: 'wake', what: 'how Δφ is spread along the wake', unit: '', range: 'choice',
    options: [['linear', 'linear between nodes'], ['constant', 'constant rows']],
    note: 'linear converges as δ → 0 (README, Departures)',
  },
  {
    key: 'pressure_linearisation', sym: 'C<sub>p</sub>', what: 'unsteady pressure linearised about', unit: '', range: 'choice',
    options: [['steady', 'the steady flow'], ['freestream', 'the freestream (paper)']],
    note: 'the paper’s choice loses ~13 % of the thick section’s lift',
  },
  { group: 'Speeds' },
  { key: 'speeds.min', sym: 'U<sub>min</sub>', what: 'lowest speed of the sweep', unit: 'bω<sub>θ</sub>', range: '(0, 1000]' },
  { key: 'speeds.max', sym: 'U<sub>max</sub>', what: 'highest speed of the sweep', unit: 'bω<sub>θ</sub>', range: '(U<sub>min</sub>, 1000]' },
  { key: 'speeds.count', sym: 'N', what: 'speeds, evenly spaced', unit: '–', range: '2–5000', int: true },
];
const INPUTS = FIELDS.filter((f) => f.key);
// The presets' panel counts, shown in the custom fields while a preset is selected.
const PRESETS = { coarse: [16, 10], medium: [16, 24], paper: [16, 50] };
const CUSTOM = new Set(['mesh.chordwise', 'mesh.spanwise']);
const STAGES = ['mesh', 'influence', 'factorise', 'eigenanalysis', 'rom', 'structure', 'coupling', 'sweep'];
// Fields whose change alters the mesh view.
const MESH_KEYS = new Set([
  'aspect_ratio', 'body_diameter_ratio', 'thickness_ratio', 'mesh', 'mesh.chordwise', 'mesh.spanwise',
  'fuselage.length', 'fuselage.wing_position', 'fuselage.nose_length', 'fuselage.tail_length',
]);

const $ = (id) => document.getElementById(id);
const getPath = (obj, path) => path.split('.').reduce((o, k) => (o == null ? undefined : o[k]), obj);
const setPath = (obj, path, v) => {
  const ks = path.split('.');
  const last = ks.pop();
  ks.reduce((o, k) => (o[k] ??= {}), obj)[last] = v;
};
const fmt = (v, d = 4) => (v == null || !Number.isFinite(v) ? '–' : v.toFixed(d));

// Anything the CSP refuses (an eval, an external script) is recorded for the e2e test.
const violations = [];
document.addEventListener('securitypolicyviolation', (e) => violations.push(`${e.violatedDirective} ${e.blockedURI}`));

let defaults;
let worker;
let runId = 0;
let running = null; // { id, t0, timer, stages }
let last = null; // { config, analysis, wing, section }
let meshData = null;
let inputTimer = 0; // the debounced validation of the form as one types

// ---- the form --------------------------------------------------------------------

function buildForm() {
  const groups = $('groups');
  let fs;
  for (const f of FIELDS) {
    if (f.group) {
      fs = document.createElement('fieldset');
      fs.className = 'group';
      fs.innerHTML = `<legend>${f.group}</legend>`;
      groups.append(fs);
      continue;
    }
    const row = document.createElement('div');
    row.className = 'field';
    row.dataset.key = f.key;
    const id = `f-${f.key.replace('.', '-')}`;
    const control = f.options
      ? `<select id="${id}" name="${f.key}">${f.options.map(([v, t]) => `<option value="${v}">${t}</option>`).join('')}</select>`
      : `<input id="${id}" name="${f.key}" type="text" inputmode="decimal" spellcheck="false">`;
    row.innerHTML = `<label class="sym" for="${id}">${f.sym}</label>
      <span class="what">${f.what}<span class="range">${f.options ? f.note : `valid ${f.range}`}</span></span>
      ${control}${f.options ? '' : `<span class="unit">${f.unit}</span>`}`;
    fs.append(row);
  }
}

const control = (key) => document.querySelector(`.field[data-key="${key}"] :is(input, select)`);

function fill(config) {
  const m = config.mesh;
  const counts = typeof m === 'object' ? [m.chordwise, m.spanwise] : PRESETS[m] ?? PRESETS.coarse;
  for (const f of INPUTS) {
    if (f.key === 'mesh') control(f.key).value = typeof m === 'object' ? 'custom' : m;
    else if (CUSTOM.has(f.key)) control(f.key).value = String(counts[f.key === 'mesh.chordwise' ? 0 : 1]);
    else control(f.key).value = String(getPath(config, f.key));
  }
}

// The configuration the form describes, or the fields that are not numbers at all
// (those never reach validateConfig: JSON would turn NaN into null).
function readForm() {
  const config = structuredClone(defaults);
  const bad = [];
  const custom = control('mesh').value === 'custom';
  if (custom) config.mesh = {};
  for (const f of INPUTS) {
    const text = control(f.key).value.trim();
    if (f.options) {
      if (f.key !== 'mesh' || !custom) setPath(config, f.key, text);
      continue;
    }
    // With a preset the custom counts only show the preset's.
    if (CUSTOM.has(f.key) && !custom) continue;
    const v = Number(text.replace('−', '-'));
    if (text === '' || !Number.isFinite(v)) bad.push([f.key, `enter a number (${f.range.replace(/<[^>]+>/g, '')})`]);
    else if (f.int && !Number.isInteger(v)) bad.push([f.key, 'enter a whole number']);
    else setPath(config, f.key, v);
  }
  return { config, bad };
}

// The field an error is about: its `parameter` (mesh.chordwise → the mesh preset); an
// error without one (e.g. "not supported: body_diameter_ratio = …") is put at the
// first field its message names.
function fieldOf(error) {
  const p = error.parameter;
  if (p) {
    if (INPUTS.some((f) => f.key === p)) return p;
    if (p.startsWith('mesh')) return 'mesh';
  }
  const named = INPUTS.find((f) => new RegExp(`\\b${f.key.replace('.', '\\.')}\\b`).test(error.message));
  return named ? named.key : null;
}

function clearMarks() {
  for (const row of document.querySelectorAll('.field.invalid')) {
    row.classList.remove('invalid');
    row.querySelector('.error')?.remove();
    row.querySelector(':is(input, select)').removeAttribute('aria-invalid');
  }
  $('form-error').hidden = true;
}

function mark(key, message) {
  if (!key) {
    $('form-error').hidden = false;
    $('form-error').textContent = message;
    return;
  }
  const row = document.querySelector(`.field[data-key="${key}"]`);
  if (row.classList.contains('invalid')) return;
  row.classList.add('invalid');
  const c = row.querySelector(':is(input, select)');
  c.setAttribute('aria-invalid', 'true');
  const msg = document.createElement('div');
  msg.className = 'error';
  msg.id = `${c.id}-error`;
  msg.setAttribute('role', 'alert');
  msg.textContent = message;
  c.setAttribute('aria-describedby', msg.id);
  row.append(msg);
}

// Validates the form and marks every invalid field: validateConfig reports the first
// invalid field only, so that field is reset to its default and the rest validated
// again, until the configuration passes. Returns the validated config or null.
function validate() {
  clearMarks();
  const { config, bad } = readForm();
  for (const [key, message] of bad) mark(key, message);
  let probe = structuredClone(config);
  let result = null;
  for (let i = 0; i <= INPUTS.length; i++) {
    try {
      result = validateConfig(probe);
      break;
    } catch (e) {
      const key = fieldOf(e);
      mark(key, e.message);
      if (!key) break;
      setPath(probe, key, getPath(defaults, key));
    }
  }
  const ok = bad.length === 0 && document.querySelectorAll('.field.invalid').length === 0 && $('form-error').hidden;
  $('run').disabled = !ok || running !== null;
  return ok ? result : null;
}

// ---- the shareable URL: the inputs in the hash, e.g. #sigma=0.4&speeds.max=5 ----------

function fromHash(config) {
  const params = new URLSearchParams(location.hash.slice(1));
  for (const f of INPUTS) {
    if (!params.has(f.key) || CUSTOM.has(f.key)) continue;
    const text = params.get(f.key);
    setPath(config, f.key, f.options ? text : Number(text));
  }
  if (config.mesh === 'custom') {
    config.mesh = { chordwise: Number(params.get('mesh.chordwise')), spanwise: Number(params.get('mesh.spanwise')) };
  }
  return config;
}

function shareUrl() {
  const params = new URLSearchParams();
  for (const f of INPUTS) params.set(f.key, control(f.key).value.trim());
  return `${location.origin}${location.pathname}#${params.toString()}`;
}

// ---- the mesh view -------------------------------------------------------------------

function updateMesh(config) {
  try {
    meshData = meshPanels(config);
    drawMesh($('meshview'), meshData);
    const ar = config.aspect_ratio;
    const d = config.body_diameter_ratio;
    const names = meshData.component_names;
    const counts = names
      .map((n, k) => [n, meshData.components.reduce((s, c) => s + (c === k), 0)])
      .filter(([, c]) => c > 0)
      .map(([n, c]) => `${n} ${c}`)
      .join(', ');
    $('mesh-caption').textContent =
      `Panel mesh: ${meshData.count} surface panels (${counts}), ${meshData.chordwise} chordwise × ${meshData.spanwise} spanwise ` +
      `a wing surface; ${d > 0 ? `wing on a fuselage of diameter ${d} c` : 'wing alone on the reflection plane y = 0'}, ` +
      `exposed semispan ${fmt(ar * 2, 2)} b (AR ${ar}); the half model, mirrored in y = 0.`;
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

function newWorker() {
  worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  worker.onmessage = ({ data }) => {
    if (!running || data.id !== running.id) return; // a cancelled run's late message
    if (data.type === 'stage') stage(data);
    else if (data.type === 'result') finish(data);
    else if (data.type === 'error') fail(data.error);
  };
  worker.onerror = (e) => fail({ message: `the worker failed: ${e.message}`, parameter: null });
}

function resetStages() {
  $('stages').innerHTML = STAGES.map((s) => `<li data-stage="${s}">${s}</li>`).join('');
}

function setStatus(state, text) {
  $('status').dataset.state = state;
  $('status').textContent = text;
}

function run() {
  // A validation still pending from the last keystroke would clear the marks of this
  // run's errors when it fires: run() validates now instead, and brings the mesh view
  // up to date (meshPanels takes milliseconds).
  clearTimeout(inputTimer);
  const config = refresh();
  if (!config || running) return;
  history.replaceState(null, '', shareUrl());
  resetStages();
  const id = ++runId;
  const t0 = performance.now();
  running = { id, t0, pass: 'main', marks: {} };
  running.timer = setInterval(() => ($('elapsed').textContent = `${((performance.now() - t0) / 1000).toFixed(1)} s`), 100);
  $('run').disabled = true;
  $('cancel').disabled = false;
  $('pass').textContent = '';
  setStatus('running', 'running…');
  worker.postMessage({ id, config, wingAlone: $('ov-wing').checked });
}

function stage({ pass, stage: name }) {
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
  clearInterval(running.timer);
  running = null;
  $('cancel').disabled = true;
  validate();
}

function finish(data) {
  const secs = ((performance.now() - running.t0) / 1000).toFixed(2);
  for (const li of $('stages').children) li.dataset.state = 'done';
  // Per-stage milliseconds of the main pass in the chips.
  for (const [name, ms] of data.analysis.timings) {
    const li = $('stages').querySelector(`[data-stage="${name}"]`);
    if (li) li.textContent = `${name} ${ms < 10 ? ms.toFixed(1) : ms.toFixed(0)} ms`;
  }
  $('elapsed').textContent = `${secs} s`;
  $('pass').textContent = data.wing ? 'wing-body and wing alone:' : '';
  stopRun();
  last = { config: readForm().config, analysis: data.analysis, wing: data.wing, section: data.section, sectionError: data.sectionError };
  setStatus('done', `done in ${secs} s`);
  showResults();
}

function fail(error) {
  if (!running) return;
  stopRun();
  setStatus('error', 'error');
  $('elapsed').textContent = '–';
  mark(fieldOf(error), error.message);
}

function cancel() {
  if (!running) return;
  worker.terminate();
  newWorker();
  stopRun();
  resetStages();
  $('elapsed').textContent = '–';
  setStatus('cancelled', 'cancelled');
}

// ---- results -------------------------------------------------------------------------

function overlays() {
  return {
    section: $('ov-section').checked ? last.section : null,
    wingAlone: $('ov-wing').checked ? last.wing : null,
  };
}

function redraw() {
  if (last) drawPlots($('plots'), last.analysis, overlays());
  if (meshData) drawMesh($('meshview'), meshData);
}

function showResults() {
  const { analysis: r, section, wing } = last;
  const f = r.flutter;
  $('uf').textContent = f ? fmt(f.speed) : `none up to ${last.config.speeds.max}`;
  $('uf').dataset.value = f ? String(f.speed) : '';
  $('wf').textContent = f ? fmt(f.frequency) : '–';
  $('kf').textContent = f ? fmt(f.reduced_frequency) : '–';
  $('branch').textContent = f ? `${f.branch} (from in-vacuo mode ${f.branch})` : '–';
  $('ud').textContent = r.divergence == null ? 'none' : fmt(r.divergence);
  $('uf2d').textContent = section?.flutter ? fmt(section.flutter.speed) : section ? 'none' : last.sectionError?.message ?? '–';
  $('row-wing').hidden = !wing;
  $('ufwing').textContent = wing?.flutter ? fmt(wing.flutter.speed) : 'none';
  $('freqs').textContent = r.frequencies.map((w) => fmt(w)).join(', ');
  const m = r.mesh;
  $('mesh').textContent = `${m.body} surface + ${m.wake} wake panels (${m.chordwise} × ${m.spanwise} a surface), ${r.aero_states} aerodynamic states`;
  const total = r.timings.reduce((s, [, ms]) => s + ms, 0);
  $('timings').textContent = `${r.timings.map(([k, ms]) => `${k} ${ms.toFixed(0)}`).join(' · ')}; total ${total.toFixed(0)}`;
  $('plots-empty').hidden = true;
  $('csv').disabled = false;
  $('json').disabled = false;
  redraw();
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

// Speed, then damping g = Re λ/ω_θ and frequency Im λ/ω_θ of each branch (the branches
// share the sweep's speeds).
function csv() {
  const b = last.analysis.branches;
  const head = ['U/(b*omega_theta)', ...b.flatMap((x) => [`g_${x.mode}`, `omega_${x.mode}/omega_theta`])];
  const rows = b[0].speed.map((u, i) => [u, ...b.flatMap((x) => [x.damping[i], x.frequency[i]])].join(','));
  return `${head.join(',')}\n${rows.join('\n')}\n`;
}

// ---- start ---------------------------------------------------------------------------

async function main() {
  buildForm();
  resetStages();
  try {
    await init();
  } catch (e) {
    setStatus('error', 'could not load the WebAssembly module');
    mark(null, `The WebAssembly module did not load: ${e.message}`);
    return;
  }
  defaults = defaultConfig();
  fill(fromHash(structuredClone(defaults)));
  newWorker();
  $('inputs').addEventListener('input', (e) => {
    // Editing a count makes the mesh custom; choosing a preset shows its counts.
    if (CUSTOM.has(e.target.name)) control('mesh').value = 'custom';
    if (e.target.name === 'mesh' && PRESETS[e.target.value]) {
      const [nc, ns] = PRESETS[e.target.value];
      control('mesh.chordwise').value = String(nc);
      control('mesh.spanwise').value = String(ns);
    }
    clearTimeout(inputTimer);
    inputTimer = setTimeout(() => {
      const ok = MESH_KEYS.has(e.target.name) || !meshData ? refresh() : validate();
      if (ok) history.replaceState(null, '', shareUrl());
    }, 120);
  });
  $('inputs').addEventListener('submit', (e) => {
    e.preventDefault();
    run();
  });
  $('cancel').addEventListener('click', cancel);
  // The paper's cases (§V, docs/method.md §6) on top of the defaults (Table 1, coarse mesh;
  // case A on the paper's 16 × 50 mesh as the paper ran it).
  const CASES = {
    A: { aspect_ratio: 7, body_diameter_ratio: 0.4, mesh: 'paper' },
    B: { aspect_ratio: 2, body_diameter_ratio: 0 },
    C: { aspect_ratio: 1, body_diameter_ratio: 0 },
    'C′': { aspect_ratio: 1, body_diameter_ratio: 0.4 },
  };
  for (const b of document.querySelectorAll('.cases button')) {
    b.addEventListener('click', () => {
      fill({ ...structuredClone(defaults), ...CASES[b.dataset.case] });
      refresh();
      history.replaceState(null, '', shareUrl());
    });
  }
  $('reset').addEventListener('click', () => {
    fill(defaults);
    refresh();
    history.replaceState(null, '', location.pathname);
  });
  $('ov-section').addEventListener('change', redraw);
  $('ov-wing').addEventListener('change', redraw);
  $('csv').addEventListener('click', () => download('bemrom-flutter.csv', 'text/csv', csv()));
  $('json').addEventListener('click', () =>
    download('bemrom-flutter.json', 'application/json',
      JSON.stringify({ config: last.config, analysis: last.analysis, typical_section: last.section, wing_alone: last.wing }, null, 2)));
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
  // A shared link pasted into this tab changes only the hash: refill the form from it.
  window.addEventListener('hashchange', () => {
    fill(fromHash(structuredClone(defaults)));
    refresh();
  });
  refresh();
  setStatus('ready', 'ready');
  // Offline: the service worker keeps a copy of the page and pkg/ (network first).
  if ('serviceWorker' in navigator) navigator.serviceWorker.register('./sw.js').catch(() => {});
}

// For the end-to-end test and for debugging from the console.
window.bemromPage = { violations, fields: INPUTS, get last() { return last; } };
main();
