// The analysis runs here, in a module worker, so that the page never freezes: a
// default case takes about a second, the paper's mesh seconds. Every instance is one of
// the page's pool (pool.js): the analysis worker, the error estimate's (beside it), a
// study's and the gust view's. The page cancels a run by terminating this worker and starting a fresh one
// (the wasm call cannot be interrupted from inside). Every reply carries the `id` of the
// message it answers (the pool routes it by that).
//
// The worker keeps the model of its last analysis (the JS API's Model handle): the next
// analysis redoes only what the changed fields need (a Table 1 field keeps the
// aerodynamic ROM), and the page's questions about the results (the mode view's `root`
// and `time`, the download's `state-space`) are answered from it without a rebuild.
import init, { analyze, Model, defaultConfig } from '../pkg/bemrom.js';
// Errors cross postMessage as plain data (the fields the page marks kept).
import { plainError as plain } from '../pkg/plain-error.js';
import { cspProbe } from './csp-probe.js';

const ready = init();
let model = null;
let studyModel = null; // the model of a study's points (studyview.js)
let gustModel = null; // the gust view's: { model, cfg, ref } (gustview.js)

// The warm-up (the page's main worker only, once, when the page opens). V8 compiles
// WebAssembly first with its baseline compiler and optimises a function for its later
// calls only (there is no on-stack replacement for wasm): the first analysis of a worker
// runs several times slower than the next (docs/performance.md). A function is
// optimised once it has run enough, so the short ones of a structural change need
// several calls. So the worker runs the default analysis, eight structural changes and
// two roots, keeping nothing, while the user reads the form; a run asked meanwhile waits
// for it (messages are handled in turn). The default analysis goes back to the page,
// whose first drawing of the graphs is as slow (results.js, warmDraw; the page computes the
// 2-D reference itself, beside this worker's analysis).
function warmUp() {
  const t0 = performance.now();
  const base = defaultConfig();
  const m = Model.build(base);
  let analysis;
  try {
    analysis = m.analyze();
    for (let k = 1; k <= 8; k++) m.analyze({ ...base, x_alpha: base.x_alpha + 0.01 * (k % 2) });
    m.root(2.5, 2);
    m.root(2.5, 1);
  } finally {
    m.free();
  }
  return { ms: performance.now() - t0, analysis };
}

// The gust view's model: built with the SI form's reference (a wing in SI units), kept,
// updated to a new configuration (a structural field keeps the aerodynamic ROM), rebuilt
// for another reference.
function gustModelFor(config, reference, stage) {
  const [cfg, ref] = [JSON.stringify(config), JSON.stringify(reference ?? null)];
  if (gustModel && gustModel.ref === ref) {
    if (gustModel.cfg !== cfg) {
      gustModel.model.analyze(config, stage);
      gustModel.cfg = cfg;
    }
    return gustModel.model;
  }
  gustModel?.model.free();
  gustModel = null;
  const model = Model.build(config, stage, reference ?? undefined);
  gustModel = { model, cfg, ref };
  return model;
}

// One part of the gust view: its answers by name (see gustview.js).
function gustPart(m, part, data, stage) {
  const { speed, held } = data;
  if (part === 'gust') return { gust: m.gust(data.gust, speed) };
  if (part === 'psd') return { psd: m.turbulence(data.turbulence, speed, held) };
  if (part === 'tuned') return { tuned: m.tunedGust(data.tuned, speed, stage) };
  // The Bode plot's grid: finer than frequencyResponse's default, up to k = 3.
  const frf = (input) => m.frequencyResponse({ input, speed: speed ?? null, held, k_min: 0.005, k_max: 3, points: 240 });
  let bodeFlap = null;
  try {
    bodeFlap = frf('flap_command');
  } catch (e) {
    // No free flap: the gust's response alone.
    if (e.parameter !== 'input') throw e;
  }
  return { bode: frf('gust'), bodeFlap };
}

self.onmessage = async ({ data }) => {
  if (data.type === 'warm-up') {
    await ready;
    let warm = { ms: null };
    try {
      warm = warmUp();
    } catch {
      // A failed warm-up costs only speed; the user's run reports its own errors.
    }
    self.postMessage({ id: data.id, type: 'warm-up', ...warm });
    return;
  }
  // The e2e test's CSP probe (csp-probe.js), under this worker's own policy.
  if (data.probe) {
    self.postMessage({ id: data.id, type: 'probe', result: await cspProbe(self, data.probe) });
    return;
  }
  // A point of a parameter study (studyview.js): this worker is one of the study's
  // and keeps a model for them, built on its first point and then updated point by point
  // (a structural field keeps the aerodynamic ROM).
  if (data.type === 'study-point') {
    await ready;
    try {
      if (!studyModel) studyModel = Model.build(data.point.config);
      const point = studyModel.studyPoint(data.point);
      self.postMessage({ id: data.id, type: 'study-point', index: data.index, point });
    } catch (e) {
      self.postMessage({ id: data.id, type: 'study-point-error', index: data.index, error: plain(e) });
    }
    return;
  }
  // The gust view's parts (gustview.js): this worker is the pool's gust worker.
  if (data.type === 'gust') {
    await ready;
    const stage = (name) => self.postMessage({ id: data.id, type: 'stage', stage: name });
    let m;
    try {
      m = gustModelFor(data.config, data.reference, stage);
    } catch (e) {
      self.postMessage({ id: data.id, type: 'gust-error', error: plain(e) });
      return;
    }
    stage('ready');
    for (const part of data.parts) {
      let value = null;
      let error = null;
      try {
        value = gustPart(m, part, data, stage);
      } catch (e) {
        error = plain(e);
      }
      self.postMessage({ id: data.id, type: 'stage', part, value, error });
    }
    self.postMessage({ id: data.id, type: 'gust-done' });
    return;
  }
  // The state space of the results' configuration: the kept model's, unless an analysis
  // since (a failed one, or one whose result the page has not shown yet) changed it.
  if (data.type === 'state-space') {
    await ready;
    try {
      const same = model && JSON.stringify(model.config) === JSON.stringify(data.config);
      const m = same ? model : Model.build(data.config);
      try {
        self.postMessage({ id: data.id, type: 'state-space', stateSpace: m.stateSpace(data.speed) });
      } finally {
        if (!same) m.free();
      }
    } catch (e) {
      self.postMessage({ id: data.id, type: 'state-space-error', error: plain(e) });
    }
    return;
  }
  if (data.type === 'root' || data.type === 'time') {
    await ready;
    try {
      if (!model) throw new Error('no model yet: run an analysis first');
      if (data.type === 'root') {
        const root = model.root(data.speed, data.branch, { station: data.station });
        const buffers = ['displacement_re', 'displacement_im', 'cp_re', 'cp_im'].map((k) => root[k].buffer);
        self.postMessage({ id: data.id, type: 'root', root }, buffers);
      } else {
        self.postMessage({ id: data.id, type: 'time', response: model.timeResponse(data.spec) });
      }
    } catch (e) {
      self.postMessage({ id: data.id, type: `${data.type}-error`, error: plain(e) });
    }
    return;
  }
  const { id, config, wingAlone } = data;
  try {
    await ready;
    const progress = (pass) => (stage) => self.postMessage({ id, type: 'stage', pass, stage, t: performance.now() });
    const t0 = performance.now();
    // The kept model, updated; or a new one (an invalid configuration leaves it as it was).
    let analysis;
    if (model) {
      analysis = model.analyze(config, progress('main'));
    } else {
      const built = Model.build(config, progress('main'));
      try {
        analysis = built.analyze(undefined, progress('main'));
      } catch (e) {
        built.free();
        throw e;
      }
      model = built;
    }
    const t1 = performance.now();
    let wing = null;
    if (wingAlone && config.body_diameter_ratio > 0) {
      wing = analyze({ ...config, body_diameter_ratio: 0 }, progress('wing alone'));
    }
    // (The 2-D reference is the page's: results.js, sectionOf.)
    self.postMessage({ id, type: 'result', analysis, wing, wall: t1 - t0, total: performance.now() - t0 });
  } catch (e) {
    self.postMessage({ id, type: 'error', error: plain(e) });
  }
};
