// A/B benchmark of two builds of the wasm module (e.g. before and after wasm-opt): the
// same glue (pkg/bemrom.js) loaded twice, one instance per module, and the whole
// analysis of each case run alternately A, B, A, B…, so that the load of a shared
// machine falls on both alike. Prints the medians and B/A.
//   node bench/wasm-compare.mjs a.wasm b.wasm [rounds]
import { median, loadBuild } from './common.mjs';

const [a, b] = process.argv.slice(2, 4);
const rounds = Number(process.argv[4] ?? 9);
const [A, B] = [await loadBuild(a), await loadBuild(b)];
const cases = [
  ['default (auto mesh)', {}, rounds],
  ['wing-body D/c 0.4', { body_diameter_ratio: 0.4 }, rounds],
  ['paper mesh (16x50)', { mesh: 'paper' }, Math.max(3, rounds >> 1)],
];
for (const [name, cfg, n] of cases) {
  const t = { A: [], B: [] };
  for (let i = 0; i < n; i++) {
    for (const [k, m] of [['A', A], ['B', B]]) {
      const t0 = performance.now();
      const r = m.analyze(cfg);
      t[k].push(performance.now() - t0);
      if (!r.flutter) throw new Error(`${name}: no flutter point`);
    }
  }
  const [ma, mb] = [median(t.A), median(t.B)];
  console.log(`${name}: A ${ma.toFixed(0)} ms, B ${mb.toFixed(0)} ms (medians of ${n}), B/A ${(mb / ma).toFixed(3)}`);
}
