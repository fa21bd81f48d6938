// The error estimate: the two refined runs of a configuration (refinedConfigs: 1.5×
// chordwise panels, 1.5× strips), one after the other on the pool's estimate worker
// beside the analysis, and what the page shows of them: the ± beside U_F (speedError of
// the shown U_F and the two refined ones) and the estimate's row. An estimate belongs to
// one configuration (its JSON, `key`): it is shown only beside the results of that
// configuration, and a run of another one discards it.
import { refinedConfigs, speedError } from '../pkg/bemrom.js';
import { $ } from './dom.js';
import { fmt } from './format.js';
import { ESTIMATE, post, stop as stopWorker } from './pool.js';

let hooks = null;
let estimate = null; // { id, key, meshes, speeds: [u_c, u_s], done, error, t0, ms, at }
let ids = 0;

/// `target()`: the configuration whose results are (or are about to be) shown;
/// `speed()`: the U_F shown (undefined without results); `busy()`: whether an analysis is
/// running; `changed()`: the estimate started, advanced, ended or was discarded (the
/// Cancel button follows).
export function init(h) {
  hooks = h;
}

/// The estimate (for the e2e test), or null.
export const current = () => estimate;
/// Whether its runs are still going.
export const running = () => Boolean(estimate && !estimate.done);
/// Whether the box asks for one.
export const wanted = () => $('estimate').checked;

/// Starts the estimate of `config`; an estimate of the same configuration already running
/// or done is kept.
export function start(config) {
  const key = JSON.stringify(config);
  if (estimate?.key === key && !estimate.error) return;
  stop();
  let refined;
  try {
    refined = refinedConfigs(config);
  } catch (e) {
    estimate = { id: ++ids, key, speeds: [], done: true, error: e.message };
    return;
  }
  const mine = {
    id: ++ids, key, meshes: refined.map((c) => [c.mesh.chordwise, c.mesh.spanwise]),
    speeds: [undefined, undefined], done: false, error: null, t0: performance.now(), ms: null, at: 0,
  };
  estimate = mine;
  refined.forEach((c, k) => post(ESTIMATE, { config: c, wingAlone: false }, (data) => reply(mine, k, data)));
  hooks.changed();
}

/// Discards the estimate; its runs, if still going, are stopped with their worker.
export function stop() {
  const was = estimate;
  estimate = null;
  if (was && !was.done) stopWorker(ESTIMATE);
  hooks.changed();
}

function reply(mine, k, data) {
  if (estimate !== mine || mine.done || data.type === 'lost') return; // a discarded estimate's
  if (data.type === 'stage') {
    mine.at = k;
  } else if (data.type === 'result') {
    mine.speeds[k] = data.analysis.flutter?.speed ?? null;
    if (mine.speeds.every((u) => u !== undefined)) {
      mine.done = true;
      mine.ms = performance.now() - mine.t0;
    }
  } else if (data.type === 'error') {
    mine.done = true;
    mine.error = data.error.message;
  } else if (data.type === 'failed') {
    mine.done = true;
    mine.error = `the estimate's worker failed: ${data.error.message}`;
  }
  hooks.changed();
  show();
}

/// The ± beside U_F and the estimate's row, for the results shown: a note "estimating…"
/// while the refined runs go, then ± speedError(U_F, [u_c, u_s]).
export function show() {
  const pm = $('uf-error');
  const note = $('estimate-note');
  const detail = $('estimate-detail');
  const on = wanted();
  pm.dataset.value = '';
  pm.textContent = '';
  note.textContent = '';
  $('row-estimate').hidden = !on;
  detail.textContent = 'Run for two more analyses, with 1.5× the chordwise panels and 1.5× the strips';
  const target = hooks.target();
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
  if (!estimate.done || hooks.busy()) {
    note.textContent = estimate.done ? 'estimating…' : `estimating… ${estimate.at + 1}/2`;
    detail.textContent = `${estimate.done ? 'ran' : 'running'} ${meshes}…`;
    return;
  }
  detail.textContent = `${meshes}; ${(estimate.ms / 1000).toFixed(2)} s in a second worker`;
  const u = hooks.speed();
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
