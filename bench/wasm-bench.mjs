// Node benchmark of the wasm build (pkg/): wall time of the whole flutter analysis
// (mesh → ROM → beam → sweep), median over repeated runs, for the default case and the
// paper's mesh, wing alone and wing-body. Run: node bench/wasm-bench.mjs [runs]
import { readFileSync } from 'node:fs';
import { initSync, analyze, defaultConfig } from '../pkg/bemrom.js';
import { median } from './common.mjs';

initSync({ module: readFileSync(new URL('../pkg/bemrom_bg.wasm', import.meta.url)) });

const runs = Number(process.argv[2] ?? 11);
const cases = [
  ['default (auto mesh, 32x10)', defaultConfig(), runs],
  ['wing-body D/c 0.4 (auto mesh)', { ...defaultConfig(), body_diameter_ratio: 0.4 }, runs],
  ['paper mesh (16x50)', { ...defaultConfig(), mesh: 'paper' }, 3],
  ['wing-body, paper mesh, AR 7 (case A)', { ...defaultConfig(), mesh: 'paper', aspect_ratio: 7, body_diameter_ratio: 0.4 }, 3],
];
for (const [name, cfg, n] of cases) {
  const times = [];
  let r;
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    r = analyze(cfg);
    times.push(performance.now() - t0);
  }
  const stages = Object.fromEntries(r.timings.map(([k, v]) => [k, Math.round(v)]));
  console.log(`${name}: median ${median(times).toFixed(0)} ms over ${n} runs (min ${Math.min(...times).toFixed(0)}); U_F = ${r.flutter.speed.toFixed(6)}; stages ms ${JSON.stringify(stages)}`);
}
