// End-to-end test of the page with a trailing-edge flap, in headless Debian Chromium
// driven by playwright-core. Plain node script: exits non-zero on the first failure.
//
//   node tests/e2e/flap.test.mjs [path/to/bemrom]
//
// It starts `bemrom serve --port 0` and opens the page with a free flap and a feedback
// law in its link (share.js's hash): the form takes them, the mesh view draws the flap
// in its colour (none on the plain wing's), and the analysis's rows match the same
// binary's `bemrom flutter --format json` for the same inputs to the digits shown: the
// closed loop's U_F, the open loop's U_F, branch and U_D (row-open), the flap's dC_L/dβ,
// dC_h/dβ, branch, reach speed and reach (row-flap). The mode view's tip section then
// shows the flap turning. Screenshots: target/e2e/flap-mesh.png (the mesh view before
// the run) and target/e2e/flap-section.png (the tip section of the flutter root).
import { execFileSync } from 'node:child_process';
import { mkdirSync, existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { shown } from './checks.mjs';
import { serve } from './serve.mjs';
import { launch } from './browser.mjs';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const bin = resolve(process.argv[2] ?? join(process.env.CARGO_TARGET_DIR ?? join(repo, 'target'), 'release/bemrom'));
const shotDir = join(repo, 'target/e2e');
assert.ok(existsSync(bin), `no bemrom binary at ${bin} (cargo build --release first, or pass its path)`);

const log = (...a) => console.log('e2e flap:', ...a);

// The inputs, as the CLI's --set and as the link's hash.
const SETTINGS = [
  ['flap.chord_fraction', '0.2'], ['flap.span_start', '0.5'], ['flap.span_end', '1'], ['flap.frequency_ratio', '1.5'],
  ['flap.unbalance', '0.0125'], ['flap.gyration', '0.0346'], ['feedback.tip_twist', '0.5'],
];
const native = JSON.parse(execFileSync(bin, ['flutter', ...SETTINGS.flatMap(([k, v]) => ['--set', `${k}=${v}`]),
  '--format', 'json'], { encoding: 'utf8' }));
assert.ok(native.flap && native.open_loop, 'the CLI reports the flap and the open loop');
const hash = new URLSearchParams(SETTINGS).toString();

// Pixels of the flap's colour (src/render/plot.rs, FLAP: a green, lit or shaded) on a
// canvas: green well above red and blue, which no component's colour is.
const flapPixels = (page, id) => page.evaluate((id) => {
  const c = document.getElementById(id);
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i + 1] > d[i] + 30 && d[i + 1] > d[i + 2] + 30) n++;
  return n;
}, id);

const { server, base } = await serve(bin, repo);
const browser = await launch();
let failed = false;
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));

  // The plain wing first: no flap in its mesh view.
  await page.goto(`${base}www/`);
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  await page.waitForFunction(() => document.getElementById('mesh-caption').textContent.startsWith('Panel mesh'), null, { timeout: 30000 });
  assert.equal(await flapPixels(page, 'meshview'), 0, 'no flap on the plain wing');

  // The link with the flap: the form takes it, the mesh view draws the flap.
  await page.goto(`${base}www/#${hash}`);
  await page.reload();
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  await page.waitForFunction(() => document.getElementById('mesh-caption').textContent.startsWith('Panel mesh'), null, { timeout: 30000 });
  for (const [k, v] of SETTINGS) assert.equal(await page.inputValue(`#f-${k.replaceAll('.', '-')}`), v, `the link sets ${k}`);
  // The mesh shown (meshview.js's meshPanels) has the flap: its hinge line at 0.8 c from
  // η = 0.5 to the tip of the AR 2 wing (semispan 4 b).
  const meshFlap = await page.evaluate(async () => (await import('./meshview.js')).current().flap);
  assert.ok(meshFlap && !meshFlap.locked, `meshPanels gives the free flap: ${JSON.stringify(meshFlap)}`);
  const hinge = [[1.6, 2, 0], [1.6, 4, 0]];
  assert.ok(meshFlap.hinge.flat().every((v, i) => Math.abs(v - hinge.flat()[i]) < 1e-12), `the hinge line: ${meshFlap.hinge}`);
  const meshGreen = await flapPixels(page, 'meshview');
  assert.ok(meshGreen > 500, `the mesh view draws the flap: ${meshGreen} pixels of its colour`);
  mkdirSync(shotDir, { recursive: true });
  await page.locator('#meshview').screenshot({ path: join(shotDir, 'flap-mesh.png') });
  log(`mesh view: the flap in ${meshGreen} pixels of its colour; target/e2e/flap-mesh.png`);

  // The analysis: its config is the CLI's, its rows the CLI's numbers.
  await page.click('#run');
  await page.waitForSelector('#status[data-state="done"]', { timeout: 300000 });
  const last = await page.evaluate(() => window.bemromPage.last);
  assert.deepEqual(last.config.flap, native.config.flap, 'the page runs the CLI\'s flap');
  assert.deepEqual(last.config.feedback, native.config.feedback, 'the page runs the CLI\'s feedback law');
  shown(await page.textContent('#uf'), native.flutter.speed, 'U_F (closed loop)');

  assert.equal(await page.isVisible('#row-open'), true, 'the open-loop row is shown');
  const open = (await page.textContent('#open')).trim();
  const o = open.match(/^UF = (\S+), branch (\d+); UD = (\S+) bωθ$/);
  assert.ok(o, `the open-loop row: ${open}`);
  shown(o[1], native.open_loop.flutter.speed, 'open loop U_F');
  assert.equal(Number(o[2]), native.open_loop.flutter.branch, 'open loop branch');
  shown(o[3], native.open_loop.divergence, 'open loop U_D');

  assert.equal(await page.isVisible('#row-flap'), true, 'the flap row is shown');
  const flap = (await page.textContent('#flap')).trim();
  const f = flap.match(/^dCL\/dβ = (\S+), dCh\/dβ = (\S+) per rad; branch (\d+) is the flap's; reach into the open loop's branches at U = (\S+): (.+)$/);
  assert.ok(f, `the flap row: ${flap}`);
  const nf = native.flap;
  shown(f[1], nf.derivatives.lift, 'dC_L/dβ');
  shown(f[2], nf.derivatives.hinge, 'dC_h/dβ');
  assert.equal(Number(f[3]), nf.branch, "the flap's branch");
  shown(f[4], nf.reach_speed, 'the reach speed');
  const reach = f[5].split(', ').map((s) => s.split(': '));
  assert.deepEqual(reach.map(([i]) => Number(i)), nf.reach.map((_, i) => i + 1), 'the reach of each branch');
  reach.forEach(([i, x]) => shown(x, nf.reach[i - 1], `reach into branch ${i}`));
  log(`rows as the CLI's: open loop "${open}"; flap "${flap}"`);

  // The mode view: the flutter root's tip section with the flap turning about its hinge.
  await page.waitForFunction(() => document.getElementById('mode-info').textContent.startsWith('branch '), null, { timeout: 60000 });
  const info = await page.textContent('#mode-info');
  assert.match(info, /flap \|β\| = \d+\.\d°/, `the mode's flap rotation is described: ${info}`);
  const green = [await flapPixels(page, 'sectionview')];
  await page.waitForTimeout(300);
  green.push(await flapPixels(page, 'sectionview'));
  assert.ok(green.every((n) => n > 40), `the tip section draws the flap: ${green} pixels of its colour`);
  await page.locator('#sectionview').screenshot({ path: join(shotDir, 'flap-section.png') });
  log(`tip section: ${info.trim()}; the flap in ${green} pixels; target/e2e/flap-section.png`);

  assert.deepEqual(errors, [], 'no page errors');
  await context.close();
} catch (e) {
  failed = true;
  console.error(e);
} finally {
  await browser.close();
  server.kill();
}
if (failed) process.exit(1);
log('flap rows, mesh view and tip section ok');
