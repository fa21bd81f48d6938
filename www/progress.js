// The progress display: the status line in the header, the stage chips of a run (one
// for each stage the core announces, configSchema().stages), the pass the chips show
// and the clock. What is shown when is the runner's (runner.js).
import { $ } from './dom.js';

let STAGES = [];

/// The stages an analysis announces, in order.
export function init(stages) {
  STAGES = stages;
}

export function status(state, text) {
  $('status').dataset.state = state;
  $('status').textContent = text;
}

/// A chip for each stage, none lit.
export function reset() {
  $('stages').replaceChildren(...STAGES.map((s) => {
    const li = document.createElement('li');
    li.dataset.stage = s;
    li.textContent = s;
    return li;
  }));
}

/// The stages before `name` done, `name` active.
export function light(name) {
  const k = STAGES.indexOf(name);
  [...$('stages').children].forEach((li, i) => (li.dataset.state = i < k ? 'done' : i === k ? 'active' : ''));
}

/// Every chip done, with the milliseconds of the stages `timings` lists ([stage, ms]; a
/// stage the run kept shows its name only).
export function done(timings) {
  const ran = new Map(timings);
  for (const li of $('stages').children) {
    const ms = ran.get(li.dataset.stage);
    li.dataset.state = 'done';
    li.textContent = ms === undefined ? li.dataset.stage : `${li.dataset.stage} ${ms < 10 ? ms.toFixed(1) : ms.toFixed(0)} ms`;
  }
}

/// The text before the clock: the pass the chips show.
export function pass(text) {
  $('pass').textContent = text;
}

export function elapsed(text) {
  $('elapsed').textContent = text;
}

/// The clock from `t0` (performance.now()), every 100 ms; returns its interval.
export function clock(t0) {
  return setInterval(() => elapsed(`${((performance.now() - t0) / 1000).toFixed(1)} s`), 100);
}
