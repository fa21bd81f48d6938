// The worker of <bemrom-flutter> (element.js): one of a pool shared by every element
// of the page. It receives the wasm module the page compiled once (a WebAssembly.Module
// is cloned to a worker, not recompiled from its bytes), then runs analyses, one at a
// time, and returns each result (and the mesh's panels when asked) as plain data.
import { initSync, analyze, meshPanels } from './bemrom.js';
import { plainError as plain } from './plain-error.js';

let ready = null;

self.onmessage = ({ data }) => {
  if (data.module) {
    try {
      initSync({ module: data.module });
      ready = true;
    } catch (e) {
      ready = plain(e);
    }
    return;
  }
  const { id, config, mesh } = data;
  if (ready !== true) {
    self.postMessage({ id, error: ready ?? { message: 'the solver did not load', parameter: null, errors: null } });
    return;
  }
  try {
    const t0 = performance.now();
    const analysis = analyze(config);
    const wall = performance.now() - t0;
    const panels = mesh ? meshPanels(config) : null;
    const transfer = panels ? [panels.corners.buffer, panels.components.buffer] : [];
    self.postMessage({ id, analysis, panels, wall }, transfer);
  } catch (e) {
    // A trap (a Rust panic) may leave the instance broken: this worker ends, the pool
    // starts another.
    const fatal = e instanceof WebAssembly.RuntimeError;
    self.postMessage({ id, error: plain(e), fatal });
    if (fatal) self.close();
  }
};
