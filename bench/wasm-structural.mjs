// Node benchmark of a structural change over the wasm build (pkg/): the model handle
// keeps the aerodynamic ROM, and each step changes x_α (0.10 and 0.11 in turn), so that
// the model redoes the structure, the coupling and the sweep. Medians over the steps
// after the first two (V8 tiers up code that has run). Run: node bench/wasm-structural.mjs [steps]
import { readFileSync } from 'node:fs';
import { initSync, Model, defaultConfig } from '../pkg/bemrom.js';
import { median } from './common.mjs';

initSync({ module: readFileSync(new URL('../pkg/bemrom_bg.wasm', import.meta.url)) });
const steps = Number(process.argv[2] ?? 21);
const base = defaultConfig();
const model = Model.build(base);
model.analyze();
const wall = [];
const stages = {};
for (let k = 0; k < steps + 2; k++) {
  const cfg = { ...base, x_alpha: k % 2 ? 0.1 : 0.11 };
  const t0 = performance.now();
  const r = model.analyze(cfg);
  if (k < 2) continue;
  wall.push(performance.now() - t0);
  for (const [s, ms] of r.timings) (stages[s] ??= []).push(ms);
}
const t1 = performance.now();
for (let k = 0; k < steps; k++) model.root(2.5, 2);
const root = (performance.now() - t1) / steps;
console.log(`structural change (x_α), ${steps} steps: median ${median(wall).toFixed(1)} ms; stages ${Object.entries(stages).map(([s, v]) => `${s} ${median(v).toFixed(1)}`).join(', ')}; a root at U = 2.5: ${root.toFixed(1)} ms`);
