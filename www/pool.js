// The page's one pool of workers (worker.js, module workers): every job that runs the
// core off the main thread goes through it.
// * Slot ANALYSIS: the analysis (runner.js) and the mode view's questions (modeview.js),
//   answered from the Model this worker keeps between runs.
// * Slot ESTIMATE: the error estimate's two refined runs (estimate.js), beside the
//   analysis on another core.
// * Slots studySlot(0 … MAX_STUDY − 1): a parameter study's points (studyview.js), each
//   worker keeping a Model of its own. Never the analysis worker, so that a run during a
//   study does not queue behind its points and a cancel never takes one of them. The
//   first is the estimate's worker (a worker keeps the analysis's Model and the study's
//   apart).
// * Slot GUST: the gust view's responses (gustview.js), its worker keeping a Model of its
//   own (of the SI form's wing, with its reference, in SI mode), so that the analysis's
//   and the mode view's questions never wait for a gust's.
// * once(): a worker of its own for one message (the CSP probe), terminated after.
// A slot's worker starts with its first message. A message goes out with a request id of
// the pool's, and the replies that carry that id go to the handler given with it: a
// 'stage' reply is one of several, any other ends the request. A worker that fails (its
// script did not load) answers each request it holds with { type: 'failed', error }.
// Stopping a slot terminates its worker, the only way to interrupt a wasm call: each
// request it held is answered { type: 'lost' }, and the slot's next message starts a
// fresh worker.

const SCRIPT = new URL('./worker.js', import.meta.url);

export const ANALYSIS = 0;
export const ESTIMATE = 1;
export const MAX_STUDY = 4;
export const studySlot = (k) => 1 + k;
export const GUST = 1 + MAX_STUDY;

const slots = new Map(); // slot → { worker, pending: Map(request id → handler) }
let ids = 0;

const spawn = () => new Worker(SCRIPT, { type: 'module' });

function open(k) {
  const old = slots.get(k);
  if (old) return old;
  const s = { worker: spawn(), pending: new Map() };
  s.worker.onmessage = ({ data }) => {
    const handler = s.pending.get(data.id);
    if (!handler) return;
    if (data.type !== 'stage') s.pending.delete(data.id);
    handler(data);
  };
  s.worker.onerror = (e) => {
    const held = [...s.pending.values()];
    s.pending.clear();
    for (const handler of held) handler({ type: 'failed', error: { message: e.message } });
  };
  slots.set(k, s);
  return s;
}

/// Posts `message` to slot `k`'s worker (started if need be); `onReply` gets each reply
/// to it. Returns the request's id (the replies' `id`).
export function post(k, message, onReply) {
  const s = open(k);
  const id = ++ids;
  s.pending.set(id, onReply);
  s.worker.postMessage({ ...message, id });
  return id;
}

/// Terminates slot `k`'s worker; its requests are answered 'lost'.
export function stop(k) {
  const s = slots.get(k);
  if (!s) return;
  slots.delete(k);
  s.worker.terminate();
  for (const handler of s.pending.values()) handler({ type: 'lost' });
}

/// Terminates slot `k`'s worker and starts a fresh one at once (it loads the wasm
/// module while the user reads).
export function restart(k) {
  stop(k);
  open(k);
}

/// The workers running.
export const size = () => slots.size;

/// `message` to a worker of its own, started like the pool's; resolves to its first
/// reply, and the worker is terminated.
export async function once(message) {
  const w = spawn();
  try {
    return await new Promise((ok) => {
      w.onmessage = ({ data }) => ok(data);
      w.onerror = (e) => ok({ type: 'failed', error: { message: e.message } });
      w.postMessage(message);
    });
  } finally {
    w.terminate();
  }
}
