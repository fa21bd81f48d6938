// End-to-end test of the page's flutter margin and state-space download, in headless
// Chromium driven by playwright-core, beside page.test.mjs (plain node script: exits
// non-zero on the first failure).
//
//   node tests/e2e/export.test.mjs [path/to/bemrom]
//
// A small case with a design dive speed, given in the URL as a shared link gives it:
// the results show U_F/V_D and the verdict (against the same binary's `bemrom flutter
// --format json`), the graphs mark V_D and 1.2 V_D (read back from lastPlotsFigure at
// the frames' x of the two speeds), and the state-space download at U_F is the
// binary's `bemrom state-space --format json` at that speed, up to the scale of each
// aerodynamic state.
//
// Tolerances: the page's wasm and the native binary run the same code on the same
// configuration. The matrices at one speed agree to round-off: 1e-9 relative to the
// largest entry. U_F is a bisection to 1e-10 on branches followed through slightly
// different round-off: 2e-9 apart here, 1e-6 as in tests/wasm.rs.
import { execFileSync } from 'node:child_process';
import { serve } from './serve.mjs';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { launch } from './browser.mjs';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const bin = resolve(process.argv[2] ?? join(process.env.CARGO_TARGET_DIR ?? join(repo, 'target'), 'release/bemrom'));
assert.ok(existsSync(bin), `no bemrom binary at ${bin}`);
const log = (...a) => console.log('e2e export:', ...a);

// The case: 4 × 2 panels, 10 wake rows, 6 aerodynamic modes; V_D = 2 bω_θ.
const FIELDS = { mesh: 'custom', 'mesh.chordwise': '4', 'mesh.spanwise': '2', wake_rows: '10', aero_modes: '6', design_dive_speed: '2' };
const FLAGS = ['--mesh', 'custom', '--mesh-chordwise', '4', '--mesh-spanwise', '2', '--wake-rows', '10', '--aero-modes', '6', '--design-dive-speed', '2'];
const native = (args) => JSON.parse(execFileSync(bin, [...args, ...FLAGS, '--format', 'json'], { stdio: ['ignore', 'pipe', 'ignore'] }).toString());
const close = (a, b, what, tol = 1e-9) => assert.ok(Math.abs(a - b) <= tol * Math.max(1, Math.abs(b)), `${what}: ${a} vs ${b}`);

const { server, base } = await serve(bin, repo);

const browser = await launch();
let failed = false;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.goto(`${base}www/#${new URLSearchParams(FIELDS)}`);
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  assert.equal(await page.inputValue('#f-design_dive_speed'), '2', 'the V_D field from the link');
  assert.ok(await page.isDisabled('#ss-download'), 'no export before a result');
  await page.click('#run');
  await page.waitForSelector('#status[data-state="done"]', { timeout: 60000 });

  const want = native(['flutter']);
  const analysis = await page.evaluate(() => window.bemromPage.last.analysis);
  close(analysis.flutter.speed, want.flutter.speed, 'U_F', 1e-6);
  assert.ok(await page.isVisible('#row-margin'), 'the margin row is shown');
  assert.equal(await page.textContent('#margin'), want.margin.ratio.toFixed(3), 'U_F/V_D');
  assert.equal(await page.getAttribute('#margin', 'data-clears'), String(want.margin.clears));
  assert.ok((await page.textContent('#margin-verdict')).includes(analysis.margin.verdict), 'the verdict');
  assert.equal(analysis.margin.clears, want.margin.clears);
  log('margin', want.margin.ratio.toFixed(3), want.margin.verdict);

  // V_D and 1.2 V_D across both graphs, at their speeds (snapped to the pixel's centre).
  const fig = await page.evaluate(async () => (await import('../pkg/bemrom.js')).lastPlotsFigure());
  const marks = fig.items.filter((it) => it.kind === 'polyline' && it.data.stroke.colour === '#a04a00');
  assert.equal(marks.length, 4, 'two markers in each graph');
  fig.frames.forEach((f, g) => [2, 2.4].forEach((u, k) => {
    const x = f.rect[0] + ((u - f.x[0]) / (f.x[1] - f.x[0])) * f.rect[2];
    assert.equal(marks[2 * g + k].data.points[0][0], Math.round(x) + 0.5, `${f.graph}: the marker of U = ${u}`);
  }));

  // The download at the offered speed, the ROM's crossing (where the exported system is
  // neutral): the binary's export at the same speed.
  const speed = Number(await page.inputValue('#ss-speed'));
  close(speed, Number((analysis.flutter.rom_speed ?? analysis.flutter.speed).toPrecision(6)), 'the offered speed');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#ss-download')]);
  const s = JSON.parse(await readFile(await dl.path(), 'utf8'));
  const ref = native(['state-space', '--speed', String(speed)]);
  assert.deepEqual(s.states, ref.states);
  assert.deepEqual(s.outputs, ref.outputs);
  // The aerodynamic states are the wake's eigenmodes, each defined up to its scale and
  // sign, which the wasm and native eigensolvers may choose differently: the two
  // realisations are alike up to x' = T x, T = diag(I, I, S). What T leaves alone is
  // compared: A's and B's structural rows and columns, C, and the Markov parameters
  // C Aᵏ B (the input-output behaviour), to 1e-6 of their largest entry (the wasm and
  // native aerodynamic models agree to ~1e-9).
  const n2 = 2 * ref.inputs.length;
  const mul = (x, y) => x.map((row) => y[0].map((_, j) => row.reduce((acc, v, k) => acc + v * y[k][j], 0)));
  const same = (x, y, what) => {
    const scale = Math.max(...y.flat().map(Math.abs), 1e-300);
    y.forEach((row, i) => row.forEach((v, j) => close(x[i][j] / scale, v / scale, `${what}[${i}][${j}]`, 1e-6)));
  };
  const block = (m, rows, cols) => m.slice(0, rows).map((r) => r.slice(0, cols));
  same(block(s.A, n2, n2), block(ref.A, n2, n2), 'A (structural block)');
  same(block(s.B, n2, ref.inputs.length), block(ref.B, n2, ref.inputs.length), 'B (structural rows)');
  same(s.C, ref.C, 'C');
  let [ms, mr] = [s.B, ref.B];
  for (let k = 0; k < 4; k++) {
    same(mul(s.C, ms), mul(ref.C, mr), `C A^${k} B`);
    [ms, mr] = [mul(s.A, ms), mul(ref.A, mr)];
  }
  assert.match(await page.textContent('#ss-note'), new RegExp(`^${ref.states.length} states`));
  // A bad speed is the core's error, shown beside the button.
  await page.fill('#ss-speed', '0');
  await page.click('#ss-download');
  await page.waitForFunction(() => document.getElementById('ss-note').textContent.includes('speed'));
  assert.deepEqual(errors, [], 'no page errors');
  log(`state space of ${s.states.length} states at U = ${speed} matches the CLI's`);
} catch (e) {
  failed = true;
  console.error(e);
} finally {
  await browser.close();
  server.kill();
}
process.exit(failed ? 1 : 0);
