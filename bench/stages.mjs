// The whole analysis in the wasm build (pkg/) under Node, stage by stage: the median of
// each stage's milliseconds (the analysis's own `timings`) and of the wall time over
// repeated runs, one JSON line a case, for bench/figures.sh to make its tables of.
//   node bench/stages.mjs [runs] [case…]
// Cases: default, wb (D/c 0.4), paper (16 × 50), a (case A: the paper's mesh, AR 7,
// D/c 0.4), and NCxNS (the default wing on a custom mesh, e.g. 32x50); default the first
// four. The paper's mesh, case A and meshes of 700 panels a surface or more run
// max(3, runs / 4) times.
import { readFileSync } from 'node:fs';
import { initSync, analyze, defaultConfig } from '../pkg/bemrom.js';
import { median } from './common.mjs';

initSync({ module: readFileSync(new URL('../pkg/bemrom_bg.wasm', import.meta.url)) });

const runs = Number(process.argv[2] ?? 11);
const asked = process.argv.slice(3);
const big = Math.max(3, runs >> 2);
const named = {
  default: [{}, runs],
  wb: [{ body_diameter_ratio: 0.4 }, runs],
  paper: [{ mesh: 'paper' }, big],
  a: [{ mesh: 'paper', aspect_ratio: 7, body_diameter_ratio: 0.4 }, big],
};
const caseOf = (name) => {
  if (named[name]) return [name, ...named[name]];
  const m = name.match(/^(\d+)x(\d+)$/);
  if (!m) throw new Error(`unknown case ${name}: default, wb, paper, a or NCxNS`);
  const [chordwise, spanwise] = [Number(m[1]), Number(m[2])];
  return [name, { mesh: { chordwise, spanwise } }, chordwise * spanwise >= 700 ? big : runs];
};
const cases = (asked.length ? asked : Object.keys(named)).map(caseOf);
for (const [name, extra, n] of cases) {
  const per = {};
  const wall = [];
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    const r = analyze({ ...defaultConfig(), ...extra });
    wall.push(performance.now() - t0);
    for (const [k, v] of r.timings) (per[k] ??= []).push(v);
  }
  const stages = Object.fromEntries(Object.entries(per).map(([k, v]) => [k, median(v)]));
  console.log(JSON.stringify({ case: name, runs: n, wall: median(wall), stages }));
}
