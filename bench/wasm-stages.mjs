// A/B benchmark of two builds of the wasm module, stage by stage: like wasm-compare.mjs
// (one instance per module, cases run alternately A, B, A, B… so that a shared machine's
// load falls on both alike), printing the median of each stage's time (the analysis's own
// `timings`) and of the whole run, for A, for B, and B/A.
//   node bench/wasm-stages.mjs a.wasm b.wasm [rounds] [case…]   (cases: default, wb, paper, a)
import { median, loadBuild } from './common.mjs';

const [a, b] = process.argv.slice(2, 4);
const rounds = Number(process.argv[4] ?? 9);
const only = process.argv.slice(5);
const [A, B] = [await loadBuild(a), await loadBuild(b)];
const cases = [
  ['default', {}, rounds],
  ['wb', { body_diameter_ratio: 0.4 }, rounds],
  ['paper', { mesh: 'paper' }, Math.max(3, rounds >> 1)],
  ['a', { mesh: 'paper', aspect_ratio: 7, body_diameter_ratio: 0.4 }, Math.max(3, rounds >> 1)],
].filter(([k]) => only.length === 0 || only.includes(k));
for (const [name, extra, n] of cases) {
  const per = [{}, {}];
  const cfg = (m) => ({ ...m.defaultConfig(), ...extra });
  for (let i = 0; i < n; i++) {
    [A, B].forEach((m, j) => {
      const t0 = performance.now();
      const r = m.analyze(cfg(m));
      const wall = performance.now() - t0;
      for (const [k, v] of [...r.timings, ['wall', wall]]) (per[j][k] ??= []).push(v);
    });
  }
  const row = (k) => {
    const [x, y] = [median(per[0][k]), median(per[1][k])];
    return `${k} ${x.toFixed(1)} → ${y.toFixed(1)} (${(y / x).toFixed(2)})`;
  };
  console.log(`${name} (medians of ${n}): ${Object.keys(per[0]).map(row).join('; ')}`);
}
