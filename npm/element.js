// <bemrom-flutter>: the flutter analysis as a custom element, for documentation pages.
//
//   <script type="module" src="…/bemrom/element.js"></script>
//   <bemrom-flutter x-alpha="0.2" aspect-ratio="3" show="results"></bemrom-flutter>
//
// Attributes are the configuration's keys as configSchema() gives them, in the CLI's
// spelling (`flag`: the key with `-` for `.` and `_`, so x_alpha → x-alpha and
// fuselage.length → fuselage-length), or a JSON object in `config` (attributes win over
// it). Nothing here lists the parameters: they come from the wasm module's table.
// `show` adds parts below the U-g graph ("frequency": the U-ω graph beside or under it,
// "mesh", "results"); `controls="x_alpha, mass_ratio"` adds a live input per key.
//
// The wasm module is compiled once for the page (streaming, while the element shows its
// loading state) and the analyses run in a pool of module workers shared by every
// element: min(hardwareConcurrency, 4) workers, created as runs need them. The element
// re-runs (debounced) when a configuration attribute changes, redraws when its box
// changes size, sets `.result` and fires a `result` event, and shows an error, with the
// attribute it comes from, inside its box. Styling: the CSS custom properties of
// STYLE below (documented in the package's README).
import init, { configSchema, defaultConfig, drawPlots, drawMesh } from './bemrom.js';

const WASM_URL = new URL('./bemrom_bg.wasm', import.meta.url);
const WORKER_URL = new URL('./element-worker.js', import.meta.url);
/** Quiet time after an attribute change before the run starts (ms): a slider's drag
 *  or several attributes set in a row give one run. */
const DEBOUNCE_MS = 150;
/** Pool size: enough to run a page's few elements side by side, not a core each. */
const POOL_SIZE = Math.max(1, Math.min(globalThis.navigator?.hardwareConcurrency || 2, 4));
/** Attributes of the element's own, not configuration. */
const OWN = new Set(['config', 'show', 'controls']);

// ---- the module: compiled once, shared with the workers -------------------------------

let solver = null;

/** The compiled module and the schema, once: streaming compilation where the server sends
 *  application/wasm, else from the bytes. */
function loadSolver() {
  solver ??= (async () => {
    let module;
    try {
      module = await WebAssembly.compileStreaming(fetch(WASM_URL));
    } catch {
      // A server without application/wasm: compile from the bytes instead.
      const r = await fetch(WASM_URL);
      if (!r.ok) throw new Error(`could not load ${WASM_URL.href}: HTTP ${r.status}`);
      module = await WebAssembly.compile(await r.arrayBuffer());
    }
    await init({ module_or_path: module });
    const schema = configSchema();
    return { module, schema, defaults: defaultConfig(), byFlag: new Map(schema.params.map((p) => [p.flag, p])) };
  })();
  return solver;
}

// ---- the worker pool ------------------------------------------------------------------

const pool = { workers: [], queue: [], next: 0 };

/** A worker of the pool. Same origin: directly; the package served from another origin
 *  (a CDN): through a one-line module of the page's origin that imports it. */
function newWorker(module) {
  let w;
  if (WORKER_URL.origin === globalThis.location?.origin) {
    w = new Worker(WORKER_URL, { type: 'module' });
  } else {
    const shim = new Blob([`import ${JSON.stringify(WORKER_URL.href)};`], { type: 'text/javascript' });
    w = new Worker(URL.createObjectURL(shim), { type: 'module' });
  }
  const slot = { w, job: null };
  w.onmessage = ({ data }) => {
    const job = slot.job;
    slot.job = null;
    if (data.fatal) {
      // The worker has closed itself (its instance trapped): out of the pool.
      pool.workers.splice(pool.workers.indexOf(slot), 1);
      w.terminate();
    }
    if (job && job.id === data.id) job.done(data);
    dispatch();
  };
  w.onerror = (e) => {
    e.preventDefault?.();
    const job = slot.job;
    slot.job = null;
    pool.workers.splice(pool.workers.indexOf(slot), 1);
    w.terminate();
    job?.done({ error: { message: `the worker failed: ${e.message || 'could not start'}`, parameter: null } });
    dispatch();
  };
  w.postMessage({ module });
  pool.workers.push(slot);
  return slot;
}

function dispatch() {
  while (pool.queue.length) {
    let slot = pool.workers.find((s) => !s.job);
    if (!slot && pool.workers.length < POOL_SIZE) slot = newWorker(pool.module);
    if (!slot) return;
    const job = pool.queue.shift();
    slot.job = job;
    slot.w.postMessage({ id: job.id, config: job.config, mesh: job.mesh });
  }
}

/** Runs `config` in the pool for `owner`; a job of the same owner still waiting is
 *  dropped (its result would be stale). Resolves to the worker's reply. */
function submit(owner, config, mesh, module) {
  pool.module = module;
  for (const j of pool.queue.filter((j) => j.owner === owner)) j.done(null);
  pool.queue = pool.queue.filter((j) => j.owner !== owner);
  return new Promise((done) => {
    pool.queue.push({ id: ++pool.next, owner, config, mesh, done });
    dispatch();
  });
}

/** Drops the waiting jobs of `owner` (an element taken out of the page). */
function withdraw(owner) {
  for (const j of pool.queue.filter((j) => j.owner === owner)) j.done(null);
  pool.queue = pool.queue.filter((j) => j.owner !== owner);
}

// ---- configuration from attributes ----------------------------------------------------

/** Sets a dotted key. A nested object is taken whole by the core (`speeds` needs its
 *  min, max and count): one made here starts as the default's copy, so `speeds-max`
 *  alone keeps the default min and count. `mesh` is a preset's name or {chordwise,
 *  spanwise}: a count makes it an object. */
const setPath = (obj, path, v, defaults) => {
  const ks = path.split('.');
  const last = ks.pop();
  let d = defaults;
  const parent = ks.reduce((o, k) => {
    d = d?.[k];
    if (o[k] == null || typeof o[k] !== 'object') o[k] = d && typeof d === 'object' ? structuredClone(d) : {};
    return o[k];
  }, obj);
  parent[last] = v;
};

// The parameter table's markup as HTML (`ω_θ`, `x_{ea}`: subscripts; the page's
// www/markup.js), and as plain text.
const ESCAPES = { '<': '&lt;', '>': '&gt;', '&': '&amp;' };
const html = (markup) => markup
  .replace(/[<>&]/g, (c) => ESCAPES[c])
  .replace(/_\{([^}]*)\}?|_([\p{Alphabetic}\p{N}]+)/gu, (_, long, short) => `<sub>${long ?? short}</sub>`);
const text = (markup) => {
  const t = document.createElement('template');
  t.innerHTML = html(markup);
  return t.content.textContent;
};

/** The configuration the element's attributes describe, or the errors of those that
 *  cannot be one (each `{parameter, attribute, message}`). */
export function configFromAttributes(el, byFlag, defaults = {}) {
  const errors = [];
  let config = {};
  const json = el.getAttribute('config');
  if (json != null && json.trim() !== '') {
    try {
      config = JSON.parse(json);
    } catch (e) {
      errors.push({ parameter: 'config', attribute: 'config', message: `not JSON: ${e.message}` });
    }
    if (config === null || typeof config !== 'object' || Array.isArray(config)) {
      errors.push({ parameter: 'config', attribute: 'config', message: 'a JSON object of configuration keys' });
      config = {};
    }
  }
  for (const { name, value } of el.attributes) {
    const p = byFlag.get(name);
    if (!p) continue;
    const v = value.trim();
    if (p.kind === 'choice') {
      setPath(config, p.key, v, defaults);
      continue;
    }
    const n = Number(v.replace('−', '-'));
    if (v === '' || !Number.isFinite(n)) {
      errors.push({ parameter: p.key, attribute: name, message: `"${v}" is not a number (valid ${text(p.valid)})` });
    } else if (p.kind === 'integer' && !Number.isInteger(n)) {
      errors.push({ parameter: p.key, attribute: name, message: `"${v}" is not a whole number (valid ${text(p.valid)})` });
    } else {
      setPath(config, p.key, n, defaults);
    }
  }
  return { config, errors };
}

// ---- the element ----------------------------------------------------------------------

const STYLE = `
:host {
  display: block; position: relative; box-sizing: border-box;
  font: var(--bemrom-font, 13px/1.35 system-ui, "Segoe UI", "DejaVu Sans", Arial, sans-serif);
  color: var(--bemrom-color, #1d2330);
  background: var(--bemrom-background, #fff);
  border: var(--bemrom-border, 1px solid #d5d9e0);
  border-radius: var(--bemrom-radius, 6px);
  padding: var(--bemrom-padding, 8px);
}
:host([hidden]) { display: none; }
* { box-sizing: border-box; }
.controls { display: flex; flex-wrap: wrap; gap: 4px 14px; margin: 0 0 6px; }
.controls:empty { display: none; }
.controls label { display: inline-flex; align-items: center; gap: 6px; }
.controls .sym { font-family: "DejaVu Serif", "Times New Roman", serif; font-style: italic; font-size: 1.1em; }
.controls input {
  font: inherit; width: 6.5em; padding: 2px 4px; text-align: right; color: inherit;
  background: var(--bemrom-input-background, #fff);
  border: 1px solid var(--bemrom-input-border, #aab2bf); border-radius: 3px;
}
.controls input:focus { outline: 2px solid var(--bemrom-accent, #1f5fa8); outline-offset: -1px; }
.controls input[aria-invalid="true"] { border-color: var(--bemrom-error-color, #b3261e); }
.plot { position: relative; }
canvas { display: block; width: 100%; }
.plots { height: var(--bemrom-height, 300px); }
.mesh { height: var(--bemrom-mesh-height, 220px); margin-top: 6px; }
.state {
  position: absolute; inset: 0; display: flex; align-items: center; justify-content: center;
  color: var(--bemrom-muted, #5d6675); pointer-events: none; text-align: center; padding: 12px;
}
.state[hidden], .error[hidden], .results[hidden], .mesh[hidden] { display: none; }
:host([data-state="running"]) .busy {
  position: absolute; top: 0; left: 0; height: 3px; width: 100%;
  background: linear-gradient(90deg, transparent, var(--bemrom-accent, #1f5fa8), transparent);
  background-size: 40% 100%; background-repeat: no-repeat;
  animation: bemrom-busy 1.1s linear infinite;
}
@keyframes bemrom-busy { from { background-position: -40% 0; } to { background-position: 140% 0; } }
.results { margin-top: 6px; font-variant-numeric: tabular-nums; }
/* The last good result, kept under an error: dimmed, as it is not the attributes' any more. */
:host([data-state="error"]) .plot, :host([data-state="error"]) .results, :host([data-state="error"]) .mesh { opacity: 0.35; }
.results b { font-weight: 600; }
.results .unit, .results .note { color: var(--bemrom-muted, #5d6675); }
.error {
  margin-top: 6px; padding: 6px 8px; border-left: 3px solid var(--bemrom-error-color, #b3261e);
  color: var(--bemrom-error-color, #b3261e); background: var(--bemrom-error-background, #fff3f2);
  white-space: pre-line;
}
.error code { font: 0.95em ui-monospace, "DejaVu Sans Mono", monospace; }
`;

/** One stylesheet object for every element (a constructed sheet is not inline style,
 *  so a page's `style-src 'self'` allows it). */
let sheet = null;
function adoptStyle(root) {
  if (root.adoptedStyleSheets !== undefined && typeof CSSStyleSheet === 'function') {
    try {
      sheet ??= new CSSStyleSheet();
      if (!sheet.cssRules.length) sheet.replaceSync(STYLE);
      root.adoptedStyleSheets = [sheet];
      return;
    } catch {
      // An engine without constructable stylesheets: a <style> element below.
    }
  }
  const s = document.createElement('style');
  s.textContent = STYLE;
  root.append(s);
}

const fmt = (v, d = 3) => (v == null || !Number.isFinite(v) ? '–' : v.toFixed(d));
const words = (s) => new Set((s ?? '').split(/[\s,]+/).filter(Boolean));

export class BemromFlutter extends HTMLElement {
  #root;
  #parts;
  #timer = 0;
  #frame = 0;
  #seq = 0;
  #solver = null;
  #result = null;
  #panels = null;
  #observer = null;
  #resize = null;
  #state = 'loading';

  constructor() {
    super();
    this.#root = this.attachShadow({ mode: 'open' });
    adoptStyle(this.#root);
    const box = document.createElement('div');
    box.innerHTML = `
      <div class="controls" part="controls"></div>
      <div class="plot" part="plot">
        <canvas class="plots" role="img" aria-label="U-g graph"></canvas>
        <div class="state" part="state">loading the solver…</div>
        <div class="busy"></div>
      </div>
      <canvas class="mesh" role="img" aria-label="panel mesh" hidden></canvas>
      <div class="results" part="results" aria-live="polite" hidden></div>
      <div class="error" part="error" role="alert" hidden></div>`;
    this.#root.append(...box.childNodes);
    const q = (s) => this.#root.querySelector(s);
    this.#parts = {
      controls: q('.controls'), plots: q('.plots'), state: q('.state'), mesh: q('.mesh'),
      results: q('.results'), error: q('.error'),
    };
  }

  /** The last analysis shown (what `analyze` returns), or null. */
  get result() {
    return this.#result;
  }

  /** "loading", "running", "done" or "error" (also the host's `data-state`). */
  get state() {
    return this.#state;
  }

  connectedCallback() {
    this.#setState(this.#result ? 'done' : 'loading');
    // Every attribute is watched, not a fixed list: the configuration's keys are known
    // only once the wasm module's schema is.
    this.#observer ??= new MutationObserver((records) => {
      if (records.some((r) => this.#configAttribute(r.attributeName))) this.#schedule();
      if (records.some((r) => r.attributeName === 'controls')) this.#buildControls();
      if (records.some((r) => r.attributeName === 'show')) this.#schedule();
    });
    this.#observer.observe(this, { attributes: true });
    this.#resize ??= new ResizeObserver(() => {
      cancelAnimationFrame(this.#frame);
      this.#frame = requestAnimationFrame(() => this.#draw());
    });
    this.#resize.observe(this);
    loadSolver().then(
      (s) => {
        this.#solver = s;
        this.#buildControls();
        this.#run();
      },
      (e) => this.#showErrors([{ parameter: null, message: `the solver did not load: ${e.message ?? e}` }]),
    );
  }

  disconnectedCallback() {
    this.#observer?.disconnect();
    this.#resize?.disconnect();
    clearTimeout(this.#timer);
    withdraw(this);
  }

  #configAttribute(name) {
    return name === 'config' || (this.#solver?.byFlag.has(name) ?? false);
  }

  #setState(state) {
    this.#state = state;
    if (this.dataset.state !== state) this.dataset.state = state;
  }

  #schedule() {
    if (!this.#solver) return;
    clearTimeout(this.#timer);
    this.#timer = setTimeout(() => this.#run(), DEBOUNCE_MS);
  }

  async #run() {
    const seq = ++this.#seq;
    const { config, errors } = configFromAttributes(this, this.#solver.byFlag, this.#solver.defaults);
    if (errors.length) {
      this.#showErrors(errors);
      return;
    }
    const show = words(this.getAttribute('show'));
    this.#setState('running');
    if (!this.#result) this.#parts.state.textContent = 'computing…';
    const reply = await submit(this, config, show.has('mesh'), this.#solver.module);
    if (reply === null || seq !== this.#seq) return; // superseded by a later run
    if (reply.error) {
      this.#showErrors(reply.error.errors?.length ? reply.error.errors : [reply.error]);
      return;
    }
    this.#result = reply.analysis;
    this.#panels = reply.panels;
    this.#parts.error.hidden = true;
    this.#parts.state.hidden = true;
    for (const i of this.#parts.controls.querySelectorAll('input')) i.removeAttribute('aria-invalid');
    this.#setState('done');
    this.#draw();
    this.dispatchEvent(new CustomEvent('result', { detail: reply.analysis, bubbles: true }));
  }

  /** The errors in the box, each with the attribute it comes from. The graph of the
   *  last good run stays, dimmed (the CSS above), so that a typo does not blank the page. */
  #showErrors(errors) {
    const flagOf = (key) => this.#solver?.schema.params.find((p) => p.key === key)?.flag;
    const lines = errors.map((e) => {
      const attr = e.attribute ?? (e.parameter && (this.hasAttribute(flagOf(e.parameter)) ? flagOf(e.parameter) : null));
      const where = attr ? `attribute ${attr}` : e.parameter ? `configuration ${e.parameter}` : null;
      return { where, message: e.message };
    });
    const box = this.#parts.error;
    box.replaceChildren();
    for (const [i, { where, message }] of lines.entries()) {
      if (i) box.append('\n');
      if (where) {
        const c = document.createElement('code');
        c.textContent = where;
        box.append(c, ': ');
      }
      box.append(message);
    }
    box.hidden = false;
    const bad = new Set(errors.map((e) => e.parameter));
    for (const i of this.#parts.controls.querySelectorAll('input')) {
      i.setAttribute('aria-invalid', String(bad.has(i.name)));
    }
    if (!this.#result) {
      this.#parts.state.textContent = 'no result';
      this.#parts.state.hidden = false;
    }
    this.#setState('error');
  }

  #buildControls() {
    const box = this.#parts.controls;
    if (!this.#solver) return;
    box.replaceChildren();
    const byKey = new Map(this.#solver.schema.params.map((p) => [p.key, p]));
    for (const name of words(this.getAttribute('controls'))) {
      const p = byKey.get(name) ?? this.#solver.byFlag.get(name);
      if (!p || p.kind === 'choice') continue;
      const label = document.createElement('label');
      label.title = `${text(p.meaning)} (valid ${text(p.valid)})`;
      const sym = document.createElement('span');
      sym.className = 'sym';
      sym.innerHTML = html(p.symbol);
      const input = document.createElement('input');
      input.type = 'number';
      input.name = p.key;
      input.step = 'any';
      input.value = this.getAttribute(p.flag) ?? String(p.default);
      // The input writes its attribute: the attributes stay the one state.
      input.addEventListener('input', () => this.setAttribute(p.flag, input.value));
      label.append(sym, ' =', input);
      box.append(label);
    }
  }

  #draw() {
    const r = this.#result;
    if (!r) return;
    const show = words(this.getAttribute('show'));
    const { plots, mesh, results } = this.#parts;
    drawPlots(plots, r, { graphs: show.has('frequency') ? 'both' : 'damping' });
    plots.setAttribute('aria-label', show.has('frequency') ? 'U-g and U-ω graphs' : 'U-g graph');
    mesh.hidden = !(show.has('mesh') && this.#panels);
    if (!mesh.hidden) drawMesh(mesh, this.#panels);
    results.hidden = !show.has('results');
    if (!results.hidden) {
      const f = r.flutter;
      results.innerHTML = f
        ? `U<sub>F</sub> = <b>${fmt(f.speed)}</b> <span class="unit">bω<sub>θ</sub></span> · ω<sub>F</sub> = ${fmt(f.frequency)} <span class="unit">ω<sub>θ</sub></span> · k<sub>F</sub> = ${fmt(f.reduced_frequency)} · branch ${f.branch}`
        : `no flutter up to U = ${fmt(r.config.speeds.max, 2)} <span class="unit">bω<sub>θ</sub></span>`;
      if (r.divergence != null) results.innerHTML += ` · U<sub>D</sub> = ${fmt(r.divergence)}`;
    }
  }
}

if (!customElements.get('bemrom-flutter')) customElements.define('bemrom-flutter', BemromFlutter);
