// The study view: U_F, ω_F and U_D against any numeric field of the form, one curve for
// each value of an optional second field, the form's current value and each flutter
// branch switch marked. The study is checked and planned by the core (studyPlan: the
// field's range, the point count and the estimated time); its points run on the page's
// pool's study workers (pool.js: navigator.hardwareConcurrency of them, at most 4), each
// keeping one Model, so that a structural field's study builds the aerodynamic ROM once
// per worker; the
// points are handed out in contiguous runs of the plan's order (neighbours share the
// ROM) and an idle worker takes from the end of the longest run left. Cancel stops
// handing out points: the ones running finish, the pool goes idle, and the points done
// stay drawn; a point whose worker was stopped (the error estimate's, discarded) is
// handed out again. The result (studyResult), its CSV (studyCsv) and the figure
// (drawStudy) are the CLI's `bemrom study`'s.
//
// The link: the page's shared configuration (app.js's shareUrl) with study.param,
// study.values (MIN:MAX:N) and study.series (KEY=V1,V2) added; a page opened from it
// fills this view (press Run study).
import { studyPlan, studyResult, studyCsv, drawStudy } from '../pkg/bemrom.js';
import { $, copyLink, download } from './dom.js';
import { plain } from './markup.js';
import { MAX_STUDY, post, size as poolSize, studySlot } from './pool.js';
// The paper's conclusion (§V): the flutter speed against the aspect ratio, wing alone
// and with the D/c 0.4 body.
const PRESET = { param: 'aspect_ratio', min: 0.5, max: 7, count: 20, series: 'body_diameter_ratio', seriesValues: '0, 0.4' };

let opts = null; // { params: () => PARAMS, config: () => valid config | null, shareUrl: () => string }
let busy = []; // the points in flight on each of the study's workers
let job = null; // the study running or last run

const numeric = () => opts.params().filter((p) => p.kind !== 'choice');

function options(select, withNone) {
  select.replaceChildren();
  if (withNone) select.append(new Option('(none)', ''));
  for (const p of numeric()) select.append(new Option(`${plain(p.symbol)} — ${p.key}`, p.key));
}

// Sensible ends for a field: half to one and a half times its current value, within its
// range (its range's ends when the value is 0).
function suggest(key) {
  const p = numeric().find((q) => q.key === key);
  const cfg = opts.config();
  const v = cfg ? key.split('.').reduce((o, k) => o?.[k], cfg) : p?.default;
  const r = p?.range;
  if (!p || !r) return;
  let lo = v !== 0 ? 0.5 * v : r.lo;
  let hi = v !== 0 ? 1.5 * v : Math.min(r.hi, 1);
  if (lo > hi) [lo, hi] = [hi, lo];
  const clip = (x) => Math.min(Math.max(x, r.lo), r.hi);
  const round = (x) => (p.kind === 'integer' ? Math.round(x) : Number(x.toPrecision(3)));
  $('st-min').value = round(clip(lo));
  $('st-max').value = round(clip(hi));
}

// The spec of the view's inputs (checked by studyPlan).
function spec() {
  const s = {
    param: $('st-param').value,
    values: `${$('st-min').value.trim()}:${$('st-max').value.trim()}:${$('st-count').value.trim()}`,
  };
  if ($('st-series').value) s.series = { param: $('st-series').value, values: $('st-series-values').value.trim() };
  return s;
}

function showError(message) {
  const box = $('st-error');
  box.textContent = message ?? '';
  box.hidden = !message;
}

function setRunning(on) {
  $('st-run').disabled = on;
  $('st-preset').disabled = on;
  $('st-cancel').disabled = !on;
}

// Starts the study of the form's configuration.
function run() {
  showError(null);
  const config = opts.config();
  if (!config) {
    showError('Fix the marked fields of the form first: the study varies its configuration.');
    return;
  }
  const s = spec();
  let plan;
  try {
    plan = studyPlan(config, s);
  } catch (e) {
    showError(e.message);
    return;
  }
  const n = plan.points.length;
  const workers = Math.max(1, Math.min(navigator.hardwareConcurrency || 2, MAX_STUDY, n));
  while (busy.length < workers) busy.push(0);
  // Contiguous runs of the plan's order, one a worker.
  const queues = Array.from({ length: workers }, (_, k) => plan.points.slice((k * n) / workers | 0, ((k + 1) * n) / workers | 0)
    .map((point, i) => ({ point, index: ((k * n) / workers | 0) + i })));
  job = { config, spec: s, plan, queues, results: new Array(n).fill(null), done: 0, inFlight: 0,
    cancelled: false, error: null, t0: performance.now(), ms: null, result: null, workers };
  setRunning(true);
  progress();
  for (let k = 0; k < workers; k++) dispatch(k);
  history.replaceState(null, '', link());
}

// The next point for study worker `k` (its own run first, else the end of the longest).
function dispatch(k) {
  if (!job || job.cancelled || job.error) return;
  let q = job.queues[k] ?? [];
  let item = q.shift();
  if (!item) {
    q = job.queues.reduce((a, b) => (b.length > a.length ? b : a), []);
    item = q.pop();
  }
  if (!item) return;
  busy[k]++;
  job.inFlight++;
  const mine = job;
  post(studySlot(k), { type: 'study-point', index: item.index, point: item.point }, (data) => onPoint(mine, k, item, data));
}

function onPoint(mine, k, item, data) {
  busy[k]--;
  if (job !== mine) return; // a point of an earlier study
  job.inFlight--;
  if (data.type === 'failed') {
    fail(`a study worker failed: ${data.error.message}`);
    return;
  }
  if (data.type === 'lost') {
    // Its worker was stopped: the point goes back to the worker's run.
    job.queues[k].unshift(item);
  } else if (data.type === 'study-point-error') {
    job.error = data.error.message;
    showError(data.error.message);
    draw();
  } else {
    job.results[data.index] = data.point;
    job.done++;
    drawSoon();
  }
  if (job.error) progress();
  if (!job.cancelled && !job.error) dispatch(k);
  if (job.inFlight === 0) finish();
}

function fail(message) {
  if (job) job.error = message;
  showError(message);
  finish();
}

function finish() {
  if (!job || job.ms !== null) return;
  if (job.inFlight > 0 && !job.error) return;
  clearTimeout(drawTimer);
  drawTimer = 0;
  if (!job.error) draw(); // (an error's points so far were drawn when it came)
  job.ms = performance.now() - job.t0;
  setRunning(false);
  $('st-csv').disabled = $('st-json').disabled = !job.result;
  progress();
}

function cancel() {
  if (!job || job.ms !== null) return;
  job.cancelled = true;
  progress();
  if (job.inFlight === 0) finish();
}

function progress() {
  if (!job) return;
  const n = job.plan.points.length;
  const t = ((job.ms ?? performance.now() - job.t0) / 1000).toFixed(2);
  let text = `${job.done} of ${n} points, ${t} s, ${job.workers} worker${job.workers > 1 ? 's' : ''}`;
  if (job.ms !== null && job.cancelled) text = `cancelled: ${text}`;
  else if (job.ms !== null && !job.error) text = `done: ${text}`;
  else if (job.cancelled) text = `cancelling (the points running finish): ${text}`;
  $('st-progress').textContent = text;
}

// While points arrive the figure and the progress line are redrawn at most every
// DRAW_MS (and at the end): each draw assembles the result in wasm and draws the
// canvas, a few milliseconds of the main thread, and each changed line costs a frame;
// on a two-core machine that time is the workers' (docs/performance.md).
const DRAW_MS = 150;
let drawTimer = 0;
function drawSoon() {
  if (!drawTimer) drawTimer = setTimeout(() => ((drawTimer = 0), draw(), progress()), DRAW_MS);
}

function draw() {
  if (!job) return;
  try {
    job.result = studyResult(job.plan, job.results);
  } catch (e) {
    showError(e.message);
    return;
  }
  $('studyview').hidden = false;
  drawStudy($('studyview'), job.result);
  const r = job.result;
  const sw = r.switches.map((s) => `branch ${s.from} → ${s.to} between ${r.param.key} = ${s.between[0]} and ${s.between[1]}${s.series !== undefined ? ` (${r.series.key} = ${s.series})` : ''}`);
  const kept = r.points.filter((p) => p.stages[0] !== 'mesh').length;
  $('st-info').textContent =
    `${r.points.length} points; ${kept} kept the aerodynamic ROM (structure, coupling and sweep only)` +
    (sw.length ? `; flutter branch switches: ${sw.join('; ')}` : '; the flutter branch does not switch') + '.';
}

// The page's link with the study in its hash.
function link() {
  const url = new URL(opts.shareUrl());
  const params = new URLSearchParams(url.hash.slice(1));
  const s = spec();
  params.set('study.param', s.param);
  params.set('study.values', s.values);
  if (s.series) params.set('study.series', `${s.series.param}=${s.series.values}`);
  url.hash = params.toString();
  return url.toString();
}

// Fills the view from a link's hash; true when it held a study.
function fromHash() {
  const params = new URLSearchParams(location.hash.slice(1));
  const key = params.get('study.param');
  if (!key || !numeric().some((p) => p.key === key)) return false;
  $('st-param').value = key;
  const [min, max, count] = (params.get('study.values') ?? '').split(':');
  if (min !== undefined) $('st-min').value = min;
  if (max !== undefined) $('st-max').value = max;
  if (count !== undefined) $('st-count').value = count;
  const series = params.get('study.series');
  if (series && series.includes('=')) {
    const [s, values] = [series.slice(0, series.indexOf('=')), series.slice(series.indexOf('=') + 1)];
    if (numeric().some((p) => p.key === s)) {
      $('st-series').value = s;
      $('st-series-values').value = values;
    }
  } else {
    $('st-series').value = '';
  }
  return true;
}

function preset() {
  $('st-param').value = PRESET.param;
  $('st-min').value = PRESET.min;
  $('st-max').value = PRESET.max;
  $('st-count').value = PRESET.count;
  $('st-series').value = PRESET.series;
  $('st-series-values').value = PRESET.seriesValues;
  run();
}

/// Builds the view: `o.params()` the schema's parameters, `o.config()` the form's
/// configuration when valid (else null; the form marks its errors), `o.shareUrl()` the
/// page's link to its configuration.
export function init(o) {
  opts = o;
  options($('st-param'), false);
  options($('st-series'), true);
  if (!fromHash()) {
    $('st-param').value = 'x_alpha';
    suggest('x_alpha');
  }
  $('st-param').addEventListener('change', () => suggest($('st-param').value));
  $('st-run').addEventListener('click', run);
  $('st-cancel').addEventListener('click', cancel);
  $('st-preset').addEventListener('click', preset);
  $('st-csv').addEventListener('click', () => job?.result && download('bemrom-study.csv', 'text/csv', studyCsv(job.result)));
  $('st-json').addEventListener('click', () =>
    job?.result && download('bemrom-study.json', 'application/json', JSON.stringify(job.result, null, 2)));
  $('st-share').addEventListener('click', () => copyLink($('st-share'), link()));
  window.addEventListener('hashchange', fromHash);
  new ResizeObserver(() => job?.result && drawStudy($('studyview'), job.result)).observe($('studyview'));
  $('st-run').disabled = false;
  $('st-preset').disabled = false;
}

// For the end-to-end test and the console: the study's state, and the pool's (its
// workers busy with the study's points; the page's workers).
window.bemromStudy = {
  get job() { return job && { done: job.done, total: job.plan.points.length, cancelled: job.cancelled, error: job.error, ms: job.ms, workers: job.workers }; },
  get result() { return job?.result ?? null; },
  get plan() { return job?.plan ?? null; },
  get busyWorkers() { return busy.filter((n) => n > 0).length; },
  get poolSize() { return poolSize(); },
  link: () => link(),
};
