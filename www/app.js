// The bemrom page: loads the form and the solver and wires the modules, each with one
// job. The Table 1 form (form.js) and the SI one (units.js) are validated as one types,
// the messages at their fields (marks.js), the mesh view following (meshview.js); a run
// goes to the analysis worker (runner.js, on the page's one worker pool, pool.js) and its
// result to the graphs and the results table (results.js), the error estimate
// (estimate.js) and the mode view (modeview.js); structural fields and the tables of rows
// (tables.js) re-run as they change (live.js); the inputs go into a shareable link (share.js); the parameter study is
// studyview.js's, the gusts and turbulence gustview.js's; sw.js keeps the page for
// offline use. window.bemromPage is the end-to-end test's view of it.
import init, { defaultConfig, validateConfig, configSchema, meshWarning, siSchema } from '../pkg/bemrom.js';
import { cspProbe } from './csp-probe.js';
import { $, copyLink } from './dom.js';
import * as estimate from './estimate.js';
import * as form from './form.js';
import * as gustView from './gustview.js';
import * as marks from './marks.js';
import * as meshView from './meshview.js';
import * as modeView from './modeview.js';
import { once } from './pool.js';
import * as progress from './progress.js';
import * as results from './results.js';
import * as runner from './runner.js';
import * as share from './share.js';
import * as studyView from './studyview.js';
import * as tables from './tables.js';
import * as units from './units.js';

// Anything the CSP refuses (an eval, an external script) is recorded for the e2e test.
const violations = [];
document.addEventListener('securitypolicyviolation', (e) => violations.push(`${e.violatedDirective} ${e.blockedURI}`));

// The form as one types: the debounced validation (`timer`), the input events so far
// (`events`: has the form changed since a live step started?) and the validateConfig
// calls of validate() (`validations`, for the e2e test).
const typing = { timer: 0, events: 0, validations: 0 };

// Fields whose change alters the mesh view: the geometry and the mesh's own fields
// (mesh, its counts, spanwise_spacing), and the SI fields that rebuild the aerodynamics.
const altersMesh = (key) => form.paramOf(key)?.group === 'Geometry' || /^(mesh|spanwise)/.test(key) ||
  units.fieldOf(key)?.rebuilds === 'aerodynamics';

// Validates the form and marks every invalid field: one validateConfig call lists them
// all (in SI mode after the core's conversion of the SI form, siConfig). Returns the
// validated config or null.
function validate() {
  marks.clear();
  let { config, bad } = form.readForm();
  for (const [key, message] of bad) marks.mark(key, message);
  let siOk = true;
  if (units.current() === 'si') {
    const si = units.convert(config);
    for (const [key, message] of si.bad) marks.mark(tables.owns(key) ? key : `si.${key}`, message);
    if (si.error) marks.markAll(si.error);
    if (si.config) config = si.config;
    else siOk = false;
  }
  let result = null;
  typing.validations++;
  try {
    result = validateConfig(config);
  } catch (e) {
    marks.markAll(e);
  }
  const ok = result !== null && bad.length === 0 && siOk;
  marks.warn(ok ? meshWarning(result) : null);
  $('run').disabled = !ok || runner.current() !== null;
  return ok ? result : null;
}

// Validates the whole form and redraws the mesh view for it.
function refresh() {
  const ok = validate();
  if (ok) meshView.update(ok);
  else meshView.clear('The mesh view appears when the inputs are valid.');
  return ok;
}

// Cancel is offered while a run (not a live step) or the estimate's runs go on.
function updateCancel() {
  const run = runner.current();
  $('cancel').disabled = !((run && !run.live) || estimate.running());
}

// `live`: a run started by a structural input as it changes (see liveChange): no error
// estimate (its two refined runs would rebuild the aerodynamics at every step).
function run(live = false) {
  // A validation still pending from the last keystroke would clear the marks of this
  // run's errors when it fires: run() validates now instead, and brings the mesh view
  // up to date (meshPanels takes milliseconds).
  clearTimeout(typing.timer);
  const config = refresh();
  if (!config || runner.current()) return;
  if (live) share.later();
  else share.now();
  modeView.hold();
  // Run is disabled while any run is in flight (a click then would be dropped). A live
  // step takes tens of milliseconds and the page changes nothing until its result (each
  // change would cost a frame of style, layout and software raster, on the core the
  // worker needs): no stages, status or clock (runner.js).
  $('run').disabled = true;
  const started = runner.start(config, { live, wingAlone: $('ov-wing').checked }, {
    inputs: typing.events,
    reference: units.current() === 'si' ? units.siApplied()?.reference ?? null : null,
  });
  updateCancel();
  // The estimate's two runs start at once, beside the main one (another core); a run of
  // another configuration discards the last estimate.
  if (estimate.wanted() && !live) estimate.start(config);
  else estimate.stop();
  estimate.show();
  // A live step's 2-D reference waits until its result is drawn (the `show` hook):
  // computed here, beside the worker, it would take the core the worker needs on a loaded
  // machine. A run's is computed here, while the worker builds the aerodynamics.
  started.section = live && results.current() ? null : results.sectionOf(config);
}

// A field whose change keeps the aerodynamic ROM (configSchema's `rebuilds`: the Table 1
// structure, γ, n_q, n_e; the SI wing's structure; the tables of rows) re-runs as it changes once there is a
// result: the worker's kept model redoes only the structure, the coupling and the sweep.
// A change during a run is taken up when the run ends (the latest value only).
function liveChange() {
  if (!results.current()) return;
  runner.live(() => run(true));
}

// What a run's end does to the page (runner.js calls these in turn).
const onRun = {
  warm: (data) => results.warmDraw(data.analysis),
  draw(data, r) {
    // Until a live step's own 2-D reference is computed (show), the last one stays.
    const before = results.current();
    const shown = r.section ?? { section: before.section, sectionError: before.sectionError };
    results.set({ config: r.config, reference: r.reference, analysis: data.analysis, wing: data.wing, ...shown });
    results.redraw();
  },
  ended(r) {
    // A live step's form was valid when it started (run validates it); untouched since, it
    // still is, and only Run comes back: a validation would add its own time to every step.
    const untouched = r.live && r.inputs === typing.events;
    updateCancel();
    if (untouched) $('run').disabled = false;
    else validate();
  },
  show(data, r) {
    results.show(false);
    estimate.show();
    const last = results.current();
    modeView.onResult(last, r.live);
    if (!r.section) {
      setTimeout(() => {
        if (results.current() !== last) return; // a newer result has its own
        Object.assign(last, results.sectionOf(r.config));
        results.redraw();
        results.show(false);
      });
    }
  },
  failed(error) {
    modeView.resume();
    estimate.stop();
    estimate.show();
    marks.markAll(error);
  },
  again: liveChange,
};

// Cancel stops the main run and the estimate's runs; with only the estimate running it
// stops that, and the results stay.
function cancel() {
  const estimating = estimate.running();
  estimate.stop();
  estimate.show();
  if (runner.cancel()) modeView.resume();
  else if (estimating) progress.status('cancelled', 'estimate cancelled');
  updateCancel();
}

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
    form.build(early.schema, early.defaults);
    // A case is Table 1's: the SI wing is kept for the way back.
    form.buildCases(() => units.current() === 'si' && units.switchTo('table1'), (config) => {
      form.fill(config);
      refresh();
      share.now();
    });
    progress.init(early.schema.stages);
    progress.reset();
    form.fill(share.fromHash(form.defaultConfig()));
    progress.status('loading', 'loading the solver…');
    await solver;
  } catch (e) {
    progress.status('error', 'could not load the WebAssembly module');
    marks.mark(null, `The WebAssembly module did not load: ${e.message}`);
    return;
  }
  // The SI form, from the core's table of it (siSchema).
  units.init(early.si ?? siSchema(), () => {
    refresh();
    share.now();
    gustView.showUnits();
  });
  // Again with the solver: the auto mesh's counts come from meshPanels.
  form.fill(share.fromHash(form.defaultConfig()));
  $('estimate').checked = share.hashParams().get('estimate') === '1';
  estimate.init({
    target: () => runner.current()?.config ?? results.current()?.config,
    speed: () => results.current()?.analysis.flutter?.speed,
    busy: () => runner.current() !== null,
    changed: updateCancel,
  });
  estimate.show();
  runner.init(onRun);
  runner.startWarmUp();
  modeView.init({ changed: results.redraw, plain: meshView.redraw });
  results.init();
  studyView.init({ params: form.params, config: () => validate(), shareUrl: share.shareUrl });
  gustView.init({
    config: () => validate(),
    reference: () => (units.current() === 'si' ? units.siApplied()?.reference ?? null : null),
    shareUrl: share.shareUrl,
  });
  $('inputs').addEventListener('input', (e) => {
    typing.events++;
    // A table's change of rows (added, removed, pasted) is an event of its box (tables.js).
    const name = e.target.name ?? e.target.dataset.table;
    if (name === 'units') return; // units.switchTo
    if (units.fieldOf(name)?.kind === 'choice') units.showChosen();
    if (units.fieldOf(name)?.rebuilds === 'structure') liveChange();
    // Editing a count makes the mesh custom; choosing auto or a preset shows its counts.
    if (form.isCount(name)) form.control('mesh').value = 'custom';
    if (name === 'mesh' && e.target.value !== 'custom') form.showCounts(form.counts(form.readForm().config));
    if (form.paramOf(name)?.rebuilds === 'structure' || tables.owns(name)) liveChange();
    clearTimeout(typing.timer);
    typing.timer = setTimeout(() => {
      const ok = altersMesh(name) || !meshView.current() ? refresh() : validate();
      if (ok) share.now();
    }, 120);
  });
  $('inputs').addEventListener('submit', (e) => {
    e.preventDefault();
    run();
  });
  $('cancel').addEventListener('click', cancel);
  $('reset').addEventListener('click', () => {
    units.fill(null);
    form.fill(form.defaultConfig());
    refresh();
    share.now(location.pathname);
  });
  // Ticked after a run: the estimate of the results shown (or of the run going on).
  $('estimate').addEventListener('change', () => {
    const target = runner.current()?.config ?? results.current()?.config;
    if (estimate.wanted() && target) estimate.start(target);
    else if (!estimate.wanted()) estimate.stop();
    estimate.show();
    share.now();
  });
  $('share').addEventListener('click', () => copyLink($('share'), share.shareUrl()));
  // Redraw at the new size (and devicePixelRatio) when the window or layout changes.
  let pending = 0;
  const later = () => {
    cancelAnimationFrame(pending);
    pending = requestAnimationFrame(results.redraw);
  };
  window.addEventListener('resize', later);
  new ResizeObserver(later).observe($('plots'));
  new ResizeObserver(later).observe($('meshview'));
  new ResizeObserver(later).observe($('timeview'));
  // A shared link pasted into this tab changes only the hash: refill the form from it.
  window.addEventListener('hashchange', () => {
    form.fill(share.fromHash(form.defaultConfig()));
    $('estimate').checked = share.hashParams().get('estimate') === '1';
    estimate.show();
    refresh();
  });
  refresh();
  progress.status('ready', 'ready');
  // Offline: the service worker keeps a copy of the page and pkg/ (network first).
  if ('serviceWorker' in navigator) navigator.serviceWorker.register('./sw.js').catch(() => {});
}

// The CSP probe (csp-probe.js) here and in a worker of its own, started as the pool's
// are: what each did with an eval and a fetch of `url` (another origin).
async function probeCsp(url) {
  const page = await cspProbe(document, url);
  const reply = await once({ probe: url });
  const inWorker = reply.type === 'probe' ? reply.result : { error: `the worker failed: ${reply.error.message}` };
  return { page, worker: inWorker };
}

// For the end-to-end test and for debugging from the console.
// `fields`: the schema's parameters the form was built from; `validations`: how many
// times validate() has called validateConfig; `cspProbe(url)`: the CSP probe.
window.bemromPage = {
  violations,
  cspProbe: probeCsp,
  get fields() { return form.params(); },
  get last() { return results.current(); },
  get estimate() { return estimate.current(); },
  get validations() { return typing.validations; },
  // The last run's times (runner.js).
  get lastRun() { return runner.timings(); },
  // How long the main worker's warm-up took (ms; undefined until it ends, null if it failed).
  get warmUpMs() { return runner.warmUp(); },
  // The units shown, and the last siConfig result of the SI form (its structure is the
  // CLI's --structure file, its air the CLI's --altitude or --density).
  get units() { return units.current(); },
  get si() { return units.siApplied(); },
};
main();
