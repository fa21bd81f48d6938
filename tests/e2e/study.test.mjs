// End-to-end test of the page's parameter study (www/studyview.js) in headless Debian
// Chromium, driven by playwright-core. Plain node script: exits non-zero on the first
// failure.
//
//   node tests/e2e/study.test.mjs [path/to/bemrom]
//
// It starts `bemrom serve --port 0`, runs the preset "the paper's conclusion" (U_F
// against the aspect ratio 0.5–7, wing alone and with the D/c 0.4 body: 40 points in
// the worker pool), checks that it draws two curves (read back from the figure the
// core draws, which the CLI's SVG is too) and that every point equals the same
// binary's `bemrom study` JSON (to 1e-6 relative: wasm against native) and the page's
// own single runs (to 1e-12), that a structural study kept the ROM, that
// Cancel stops a study with fewer points and the pool idle, that the shared link fills
// the view again, the canvas at devicePixelRatio 2, and reports (prints, does not assert) the times of the 20-point
// aspect-ratio study and of a 40-point mass-ratio study. Screenshot: target/e2e/study.png
// (update-readme.sh or the lead copies it to docs/study.png).
import { execFileSync } from 'node:child_process';
import { serve } from './serve.mjs';
import { mkdirSync, existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { launch } from './browser.mjs';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const bin = resolve(process.argv[2] ?? join(process.env.CARGO_TARGET_DIR ?? join(repo, 'target'), 'release/bemrom'));
const shotDir = join(repo, 'target/e2e');
assert.ok(existsSync(bin), `no bemrom binary at ${bin} (cargo build --release first, or pass its path)`);

const log = (...a) => console.log('e2e study:', ...a);

const { server, base } = await serve(bin, repo);

const native = (args) => JSON.parse(execFileSync(bin, ['study', ...args, '--format', 'json'], { encoding: 'utf8' }));

const browser = await launch();
let failed = false;
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
  await page.goto(`${base}www/`);
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  await page.waitForFunction(() => !document.getElementById('st-preset').disabled, null, { timeout: 10000 });

  // Waits for the study to end; returns its job state.
  const finished = () => page.waitForFunction(() => {
    const j = window.bemromStudy.job;
    return j && j.ms !== null ? j : null;
  }, null, { timeout: 600000 }).then((h) => h.jsonValue());

  // The preset: the paper's conclusion, two curves of 20 points.
  await page.click('#st-preset');
  const job = await finished();
  assert.equal(job.error, null, `the preset ran: ${job.error}`);
  assert.equal(job.done, 40, 'the preset ran its 40 points');
  log(`the paper's conclusion (2 × 20 points, aspect ratio 0.5–7, D/c 0 and 0.4): ${Math.round(job.ms)} ms on ${job.workers} workers`);
  const result = await page.evaluate(() => window.bemromStudy.result);
  assert.equal(result.param.key, 'aspect_ratio');
  assert.deepEqual(result.series.values, [0, 0.4]);

  // Two curves drawn: the figure's solid 2-px polylines in the first two colours, each
  // through the 20 points of its curve in the U_F graph.
  const fig = await page.evaluate(async () => {
    const { studyFigure } = await import('../pkg/bemrom.js');
    return studyFigure(window.bemromStudy.result, 800, 460);
  });
  const curves = fig.items.filter((it) => it.kind === 'polyline' && it.data.stroke.width === 2 && it.data.stroke.dash.length === 0
    && it.data.points.length === 20);
  assert.equal(curves.length, 4, `two curves in each graph: ${curves.length} polylines of 20 points`);
  assert.equal(new Set(curves.map((c) => c.data.stroke.colour)).size, 2, 'two colours');
  const inked = await page.evaluate(() => {
    const c = document.getElementById('studyview');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const count = (rgb) => {
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - rgb[0]) < 8 && Math.abs(d[i + 1] - rgb[1]) < 8 && Math.abs(d[i + 2] - rgb[2]) < 8) n++;
      return n;
    };
    return { blue: count([0x1f, 0x77, 0xb4]), red: count([0xd6, 0x27, 0x28]) };
  });
  log('curve pixels', inked);
  assert.ok(inked.blue > 200 && inked.red > 200, `both curves painted: ${JSON.stringify(inked)}`);

  // Every point equals the CLI's (the same core natively): to 1e-6 relative, the
  // project's tolerance between the wasm and the native builds (tests/wasm.rs: the
  // native build's SIMD kernels and fused multiply-adds round differently from wasm's,
  // measured 1e-8 here), the largest difference reported.
  const want = native(['--param', 'aspect_ratio', '--values', '0.5:7:20', '--series', 'body_diameter_ratio=0,0.4']);
  assert.equal(result.points.length, want.points.length);
  const worst = { speed: 0, frequency: 0, reduced_frequency: 0, divergence: 0 };
  const rel = (a, b) => Math.abs(a - b) / Math.max(Math.abs(b), 1e-300);
  result.points.forEach((p, i) => {
    const q = want.points[i];
    assert.equal(p.value, q.value);
    assert.equal(p.series, q.series);
    assert.equal(p.flutter === null, q.flutter === null, `flutter at ${p.value}`);
    if (p.flutter) {
      assert.equal(p.flutter.branch, q.flutter.branch);
      for (const k of ['speed', 'frequency', 'reduced_frequency']) worst[k] = Math.max(worst[k], rel(p.flutter[k], q.flutter[k]));
    }
    assert.equal(p.divergence === null, q.divergence === null, `divergence at ${p.value}`);
    if (p.divergence !== null) worst.divergence = Math.max(worst.divergence, rel(p.divergence, q.divergence));
  });
  log(`the page's points against bemrom study's, largest relative differences: ${JSON.stringify(worst)}`);
  for (const [k, v] of Object.entries(worst)) assert.ok(v <= 1e-6, `${k}: the page's points equal the CLI's to 1e-6: ${v}`);
  // And a point of the study is the page's own single run of its configuration (the
  // same wasm build), to 1e-12: the pool, the kept models and the plan change nothing.
  const single = await page.evaluate(async () => {
    const { analyze } = await import('../pkg/bemrom.js');
    const plan = window.bemromStudy.plan;
    const r = window.bemromStudy.result;
    return [0, plan.points.length - 1].map((i) => {
      const pt = plan.points[i];
      const got = r.points.find((p) => p.value === pt.value && p.series === pt.series);
      const once = analyze(pt.config);
      return [got.flutter.speed, once.flutter.speed, got.divergence, once.divergence];
    });
  });
  for (const [a, b, c, d] of single) {
    assert.ok(Math.abs(a - b) <= 1e-12 && Math.abs(c - d) <= 1e-12, `a study point is a single run: ${a} ${b}, ${c} ${d}`);
  }
  mkdirSync(shotDir, { recursive: true });
  await page.locator('#study').screenshot({ path: join(shotDir, 'study.png') });
  log('screenshot saved to', join(shotDir, 'study.png'));

  // The 20-point aspect-ratio study (wing alone), and a 40-point mass-ratio study (the
  // ROM kept: each worker builds it once).
  const study = async (param, min, max, count) => {
    await page.evaluate(([param, min, max, count]) => {
      document.getElementById('st-param').value = param;
      document.getElementById('st-min').value = min;
      document.getElementById('st-max').value = max;
      document.getElementById('st-count').value = count;
      document.getElementById('st-series').value = '';
      document.getElementById('st-run').click();
    }, [param, String(min), String(max), String(count)]);
    return finished();
  };
  const ar = await study('aspect_ratio', 0.5, 7, 20);
  assert.equal(ar.done, 20);
  log(`20-point aspect-ratio study: ${Math.round(ar.ms)} ms on ${ar.workers} workers`);
  const mu = await study('mass_ratio', 5, 45, 40);
  assert.equal(mu.done, 40);
  const muResult = await page.evaluate(() => window.bemromStudy.result);
  const kept = muResult.points.filter((p) => p.stages.join() === 'structure,coupling,sweep').length;
  assert.ok(kept >= 40 - 2 * mu.workers, `the mass-ratio study kept the ROM: ${kept} of 40 points`);
  log(`40-point mass-ratio study: ${Math.round(mu.ms)} ms on ${mu.workers} workers (${kept} points kept the ROM)`);
  const wantMu = native(['--param', 'mass_ratio', '--values', '5:45:40']);
  const worstMu = Math.max(...muResult.points.map((p, i) => rel(p.flutter.speed, wantMu.points[i].flutter.speed)));
  log(`mass-ratio study against bemrom study's: largest relative difference of U_F ${worstMu.toExponential(2)}`);
  assert.ok(worstMu <= 1e-6, `mass-ratio points equal the CLI's to 1e-6: ${worstMu}`);

  // Cancel: a 40-point aspect-ratio study stopped after its first points ends with
  // fewer points, the pool idle, and the points done drawn.
  await page.evaluate(() => {
    document.getElementById('st-param').value = 'aspect_ratio';
    document.getElementById('st-min').value = '0.5';
    document.getElementById('st-max').value = '7';
    document.getElementById('st-count').value = '40';
    document.getElementById('st-run').click();
  });
  await page.waitForFunction(() => window.bemromStudy.job?.done >= 2, null, { timeout: 60000 });
  await page.click('#st-cancel');
  const cancelled = await finished();
  assert.ok(cancelled.cancelled && cancelled.done < 40, `cancel stops the study: ${cancelled.done} of 40 points`);
  const idle = await page.evaluate(() => new Promise((ok) => setTimeout(() => ok({
    busy: window.bemromStudy.busyWorkers, points: window.bemromStudy.result.points.length, job: window.bemromStudy.job,
  }), 1500)));
  assert.equal(idle.busy, 0, 'the pool is idle after a cancel');
  assert.equal(idle.job.done, cancelled.done, 'no point finished after the cancel ended');
  assert.equal(idle.points, cancelled.done, 'the points done stay in the result');
  log(`cancelled after ${cancelled.done} of 40 points; pool idle`);
  assert.match(await page.textContent('#st-progress'), /^cancelled:/);

  // The link: the page's configuration and the study; opened, it fills the view.
  await page.evaluate(() => {
    document.getElementById('st-param').value = 'x_alpha';
    document.getElementById('st-min').value = '0.1';
    document.getElementById('st-max').value = '0.3';
    document.getElementById('st-count').value = '5';
    document.getElementById('st-series').value = 'mass_ratio';
    document.getElementById('st-series-values').value = '10,20';
  });
  const link = await page.evaluate(() => window.bemromStudy.link());
  assert.match(link, /study\.param=x_alpha/);
  assert.match(link, /sigma=/, 'the link carries the configuration too');
  const other = await context.newPage();
  await other.goto(link);
  await other.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  const filled = await other.evaluate(() => ['st-param', 'st-min', 'st-max', 'st-count', 'st-series', 'st-series-values']
    .map((id) => document.getElementById(id).value));
  assert.deepEqual(filled, ['x_alpha', '0.1', '0.3', '5', 'mass_ratio', '10,20'], 'the link fills the study view');
  await other.close();

  // HiDPI: on a 2× screen the study's canvas has twice its CSS pixels.
  const hidpi = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  const page2 = await hidpi.newPage();
  page2.on('pageerror', (e) => errors.push(`pageerror (HiDPI): ${e.message}`));
  await page2.goto(`${base}www/#study.param=mass_ratio&study.values=10:20:3`);
  await page2.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  await page2.waitForFunction(() => !document.getElementById('st-run').disabled, null, { timeout: 10000 });
  await page2.click('#st-run');
  await page2.waitForFunction(() => window.bemromStudy.job?.ms != null, null, { timeout: 300000 });
  const size = await page2.evaluate(() => {
    const c = document.getElementById('studyview');
    return { backing: [c.width, c.height], css: [c.clientWidth, c.clientHeight] };
  });
  assert.ok(size.css[0] > 0 && size.css[1] > 0, 'the study canvas is laid out');
  assert.deepEqual(size.backing, size.css.map((v) => 2 * v), `the study canvas at devicePixelRatio 2: ${JSON.stringify(size)}`);
  await hidpi.close();

  // A bad spec names its field; nothing runs.
  await page.evaluate(() => {
    document.getElementById('st-param').value = 'mass_ratio';
    document.getElementById('st-min').value = '-1';
    document.getElementById('st-series').value = '';
    document.getElementById('st-run').click();
  });
  const message = await page.textContent('#st-error');
  assert.match(message, /`mass_ratio`/, `the error names the field: ${message}`);
  assert.deepEqual(errors, [], 'no page errors');
  log('all checks passed');
} catch (e) {
  failed = true;
  console.error('e2e study: FAILED:', e.message);
} finally {
  await browser.close();
  server.kill();
}
process.exit(failed ? 1 : 0);
