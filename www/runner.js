// One analysis at a time on the pool's analysis worker (pool.js, worker.js): the run's
// message and its replies (the stages, the result, an error), its progress as the user
// sees it (progress.js), Cancel (the worker terminated and a fresh one started), the
// worker's warm-up as the page opens, and a live change that arrives during a run (taken
// up when it ends). What a result or an error does to the page is the hooks' (app.js).
import { ANALYSIS, post, restart } from './pool.js';
import * as progress from './progress.js';

// A run's stage chips and clock appear only once it has taken PROGRESS_MS, the page's
// target for the default analysis from click to drawn graphs (docs/performance.md,
// Targets): a run within it goes from the click to its result with no frame between
// (each stage's chips and status, and each tick of the clock, cost a frame of style,
// layout and software raster, on the two cores the worker shares with the page), and a
// progress display that would flash for a few frames tells nothing.
const PROGRESS_MS = 150;

let hooks = null;
let running = null; // { id, t0, live, config, pass, progress, timer, stage, shown, … the caller's }
let deferred = false; // a live change arrived during the run
let lastRun = null;
let warmUpMs; // the warm-up's ms once it has ended (null if it failed)

/// The page's hooks, each given the worker's reply and the run:
/// `draw(data, run)`: a result's graphs (first: the canvas reads its size from a layout no
/// text of this result has changed yet); `show(data, run)`: the rest of the page, after
/// the chips, the clock and the status; `ended(run)`: a run ended (result, error or
/// cancel), the buttons follow; `failed(error, run)`: the run's errors, after `ended`;
/// `again()`: the live change deferred during the run; `warm(data)`: the warm-up's
/// default analysis.
export function init(h) {
  hooks = h;
}

/// The run going on, or null.
export const current = () => running;
/// Where the last run's time went (ms from the click or key): the worker's analysis and
/// its whole reply, the reply's arrival, the page drawn.
export const timings = () => lastRun;
export const warmUp = () => warmUpMs;

/// Once, as the page opens: the worker's warm-up (worker.js), so that the first run is as
/// fast as the next. A worker started after a cancel does without.
export function startWarmUp() {
  post(ANALYSIS, { type: 'warm-up' }, (data) => {
    if (data.type !== 'warm-up') return; // lost to a cancel, or the worker failed
    warmUpMs = data.ms;
    hooks.warm(data);
  });
}

/// Starts the analysis of `config` (validated), unless a run is going on (null then).
/// `live`: a run started by a structural input as it changes: no progress display.
/// `wingAlone`: the wing alone too. `extra`: kept with the run for the hooks.
export function start(config, { live = false, wingAlone = false } = {}, extra = {}) {
  if (running) return null;
  const run = { ...extra, config, live, t0: performance.now(), pass: 'main' };
  running = run;
  if (!live) {
    progress.status('running', 'running…');
    // The stage chips and the clock only for a run still going after PROGRESS_MS.
    run.progress = setTimeout(() => showProgress(run), PROGRESS_MS);
  }
  run.id = post(ANALYSIS, { config, wingAlone }, (data) => {
    if (running !== run) return; // a cancelled run's late message
    if (data.type === 'stage') stage(run, data);
    else if (data.type === 'result') finish(run, data);
    else if (data.type === 'error') fail(run, data.error);
    else if (data.type === 'failed') fail(run, { message: `the worker failed: ${data.error.message}`, parameter: null, errors: null });
    // 'lost': cancelled, and cancel() has ended the run.
  });
  return run;
}

/// A live change: run it now with `start`, or at the end of the run going on.
export function live(start) {
  if (running) deferred = true;
  else start();
}

/// Cancels the run going on: its worker is terminated and a fresh one started (the kept
/// model goes with it). False when nothing was running.
export function cancel() {
  const run = running;
  if (!run) return false;
  restart(ANALYSIS);
  end(run);
  progress.reset();
  progress.elapsed('–');
  progress.status('cancelled', 'cancelled');
  return true;
}

function showProgress(run) {
  if (running !== run || run.live) return;
  run.shown = true;
  progress.reset();
  progress.pass('');
  run.timer = progress.clock(run.t0);
  if (run.stage) stage(run, run.stage);
}

function stage(run, data) {
  const { pass, stage: name } = data;
  if (run.live) return;
  run.stage = data;
  if (!run.shown) return;
  if (pass !== run.pass) {
    run.pass = pass;
    progress.reset();
    progress.pass(`pass 2: ${pass}`);
  }
  progress.light(name);
  progress.status('running', `${pass === 'main' ? '' : `${pass}: `}${name}…`);
}

function end(run) {
  clearTimeout(run.progress);
  clearInterval(run.timer);
  running = null;
  hooks.ended(run);
}

function finish(run, data) {
  const arrived = performance.now() - run.t0;
  const secs = (arrived / 1000).toFixed(2);
  hooks.draw(data, run);
  // Per-stage milliseconds of the main pass in the chips (a stage the run kept: its name).
  progress.done(data.analysis.timings);
  progress.elapsed(`${secs} s`);
  progress.pass(data.wing ? 'wing-body and wing alone:' : '');
  end(run);
  progress.status('done', `done in ${secs} s`);
  hooks.show(data, run);
  lastRun = { analysis: data.wall, worker: data.total, arrived, drawn: performance.now() - run.t0 };
  if (deferred) {
    deferred = false;
    hooks.again();
  }
}

function fail(run, error) {
  deferred = false;
  end(run);
  progress.status('error', 'error');
  progress.elapsed('–');
  hooks.failed(error, run);
}
