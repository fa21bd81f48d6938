// End-to-end test of the page's gust view (www/gustview.js) in headless Debian Chromium,
// driven by playwright-core. Plain node script: exits non-zero on the first failure.
//
//   node tests/e2e/gust.test.mjs [path/to/bemrom]
//
// It starts `bemrom serve --port 0`, opens the gust view (which runs it: the default
// wing, a 1-cos gust of H = 12.5 b and W = 1 bω_θ at 0.8 U_F, von Kármán turbulence of
// σ_w = 1 bω_θ and L = 500 b), and checks the peaks table against the same binary's
// `bemrom gust --length 12.5 --amplitude 1 --format json` and the turbulence table's
// RMS against `bemrom turbulence --format json` (to 1e-6 of each output's size: wasm
// against native, as tests/wasm.rs), that the Bode and the other panels are painted,
// that a new H reruns only the gust's parts, and that the link carries the view's
// inputs. Screenshot: target/e2e/gust.png.
import { execFileSync } from 'node:child_process';
import { mkdirSync, existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { serve } from './serve.mjs';
import { launch } from './browser.mjs';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const bin = resolve(process.argv[2] ?? join(process.env.CARGO_TARGET_DIR ?? join(repo, 'target'), 'release/bemrom'));
const shotDir = join(repo, 'target/e2e');
assert.ok(existsSync(bin), `no bemrom binary at ${bin} (cargo build --release first, or pass its path)`);

const log = (...a) => console.log('e2e gust:', ...a);
const native = (args) => JSON.parse(execFileSync(bin, [...args, '--format', 'json'], { encoding: 'utf8' }));

const { server, base } = await serve(bin, repo);
const browser = await launch();
let failed = false;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
  await page.goto(`${base}www/`);
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  const finished = () => page.waitForFunction(() => !window.bemromGust.running && window.bemromGust.last, null,
    { timeout: 120000 });

  // Opening the view runs it.
  const t0 = Date.now();
  await page.click('#gust > summary');
  await finished();
  log(`the default gust view in ${Date.now() - t0} ms: ${await page.textContent('#gu-progress')}`);
  assert.equal(await page.isVisible('#gu-error'), false, `no error: ${await page.textContent('#gu-error')}`);

  // Each output's peaks, the CLI's.
  const want = native(['gust', '--length', '12.5', '--amplitude', '1']);
  const rows = await page.$$eval('#gu-peaks tr[data-output]', (trs) => trs.map((tr) => ({
    name: tr.dataset.output, values: [...tr.querySelectorAll('td[data-value]')].map((td) => Number(td.dataset.value)),
  })));
  assert.equal(rows.length, want.peaks.length, 'a row an output');
  let worst = 0;
  for (const [i, p] of want.peaks.entries()) {
    const { name, values: [max, maxTime, min, minTime] } = rows[i];
    assert.equal(name, p.name);
    const size = Math.max(Math.abs(p.max), Math.abs(p.min));
    for (const [got, w] of [[max, p.max], [min, p.min]]) worst = Math.max(worst, Math.abs(got - w) / size);
    assert.ok(Math.abs(maxTime - p.max_time) <= 1e-9 * p.max_time + 1e-12 && Math.abs(minTime - p.min_time) <= 1e-9 * p.min_time + 1e-12,
      `${name}: the peaks' times ${maxTime}, ${minTime} against ${p.max_time}, ${p.min_time}`);
  }
  log(`peaks against bemrom gust's: largest difference ${worst.toExponential(2)} of an output's size`);
  assert.ok(worst <= 1e-6, `the peaks are the CLI's to 1e-6: ${worst}`);

  // The turbulence table's RMS, the CLI's.
  const turb = native(['turbulence']);
  const rms = await page.$$eval('#gu-rms tr[data-output]', (trs) => trs.map((tr) => [tr.dataset.output, Number(tr.querySelector('td').dataset.value)]));
  assert.equal(rms.length, turb.outputs.length);
  const worstRms = Math.max(...turb.outputs.map((o, i) => {
    assert.equal(rms[i][0], o.name);
    return Math.abs(rms[i][1] - o.rms) / o.rms;
  }));
  log(`RMS against bemrom turbulence's: largest relative difference ${worstRms.toExponential(2)}`);
  assert.ok(worstRms <= 1e-6, `the RMS values are the CLI's to 1e-6: ${worstRms}`);

  // Every panel painted: the default outputs' colours on each canvas.
  const inked = await page.evaluate(() => Object.fromEntries(['gu-time', 'gu-bode', 'gu-psd', 'gu-tuned'].map((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let blue = 0;
    let red = 0;
    for (let i = 0; i < d.length; i += 4) {
      const near = (rgb) => Math.abs(d[i] - rgb[0]) < 10 && Math.abs(d[i + 1] - rgb[1]) < 10 && Math.abs(d[i + 2] - rgb[2]) < 10;
      if (near([0x1f, 0x77, 0xb4])) blue++;
      if (near([0xd6, 0x27, 0x28])) red++;
    }
    return [id, { blue, red, size: [c.width, c.height] }];
  })));
  log('curve pixels', JSON.stringify(inked));
  for (const [id, v] of Object.entries(inked)) assert.ok(v.blue > 150 && v.red > 150, `${id} is painted: ${JSON.stringify(v)}`);
  mkdirSync(shotDir, { recursive: true });
  await page.locator('#gust').screenshot({ path: join(shotDir, 'gust.png') });

  // A new H reruns the gust and the tuned sweep only (the spectra and Bode are kept),
  // and the peaks follow the CLI's.
  const before = await page.evaluate(() => ({ psd: window.bemromGust.last.psd, bode: window.bemromGust.last.bode }));
  await page.fill('#gu-length', '20');
  await page.waitForFunction(() => window.bemromGust.running, null, { timeout: 5000 });
  await finished();
  const after = await page.evaluate(() => ({
    parts: window.bemromGust.parts, psd: window.bemromGust.last.psd, bode: window.bemromGust.last.bode,
    max: Number(document.querySelector('#gu-peaks tr[data-output="root_bending_moment"] td').dataset.value),
  }));
  assert.deepEqual(after.parts, ['gust', 'tuned'], 'a new H reruns the gust and the tuned sweep');
  assert.deepEqual(after.psd, before.psd, 'the spectra are kept');
  const long = native(['gust', '--length', '20', '--amplitude', '1']).peaks.find((p) => p.name === 'root_bending_moment');
  assert.ok(Math.abs(after.max - long.max) <= 1e-6 * Math.abs(long.max), `H = 20 b: ${after.max} against ${long.max}`);

  // The link carries the view's inputs; opened, it fills and opens the view.
  const link = await page.evaluate(() => window.bemromGust.link());
  assert.match(link, /gust\.length=20/);
  assert.match(link, /sigma=/, 'the link carries the configuration too');
  const other = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await other.goto(link);
  await other.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  assert.equal(await other.inputValue('#gu-length'), '20');
  assert.equal(await other.evaluate(() => document.getElementById('gust').open), true, 'the link opens the view');
  await other.close();
  // The canvases' heights set from the script are no inline style the policy refuses.
  assert.deepEqual(await page.evaluate(() => window.bemromPage.violations), [], 'no CSP violations');
  assert.deepEqual(errors, [], 'no page errors');
  log('all checks passed');
} catch (e) {
  failed = true;
  console.error('e2e gust: FAILED:', e.message);
} finally {
  await browser.close();
  server.kill();
}
process.exit(failed ? 1 : 0);
