// The analysis runs here, in a module worker, so that the page never freezes: a
// default case takes about a second, the paper's mesh seconds. The page cancels a run
// by terminating this worker and starting a fresh one (the wasm call cannot be
// interrupted from inside). The error estimate's two refined runs go to a second
// instance of this worker, beside the main run.
import init, { analyze, typicalSection } from '../pkg/bemrom.js';
import { cspProbe } from './csp-probe.js';

const ready = init();

// Errors cross postMessage as plain data: a structured clone of an Error drops the
// `parameter` and `errors` properties the page needs to mark the fields.
const plain = (e) => ({
  message: String(e?.message ?? e),
  parameter: e?.parameter ?? null,
  errors: Array.isArray(e?.errors)
    ? e.errors.map((x) => ({ parameter: x?.parameter ?? null, message: String(x?.message ?? x) }))
    : null,
});

self.onmessage = async ({ data }) => {
  // The e2e test's CSP probe (csp-probe.js), under this worker's own policy.
  if (data.probe) {
    self.postMessage({ type: 'probe', result: await cspProbe(self, data.probe) });
    return;
  }
  const { id, config, wingAlone } = data;
  try {
    await ready;
    const progress = (pass) => (stage) => self.postMessage({ id, type: 'stage', pass, stage, t: performance.now() });
    const t0 = performance.now();
    const analysis = analyze(config, progress('main'));
    const t1 = performance.now();
    let wing = null;
    if (wingAlone && config.body_diameter_ratio > 0) {
      wing = analyze({ ...config, body_diameter_ratio: 0 }, progress('wing alone'));
    }
    // The 2-D reference: microseconds a speed, so it is always computed; the page
    // decides whether to draw it. A failure here must not hide the 3-D result.
    let section = null;
    let sectionError = null;
    try {
      section = typicalSection(config, 'theodorsen');
    } catch (e) {
      sectionError = plain(e);
    }
    self.postMessage({ id, type: 'result', analysis, wing, section, sectionError, wall: t1 - t0, total: performance.now() - t0 });
  } catch (e) {
    self.postMessage({ id, type: 'error', error: plain(e) });
  }
};
