// End-to-end test of the example page of <bemrom-flutter> (www/embed.html) in headless
// Debian Chromium, served by `bemrom serve`. Plain node script: exits non-zero on the
// first failure.
//
//   node tests/e2e/embed.test.mjs [path/to/bemrom]
//
// It checks that the three elements draw their U-g graph (ink on the canvas, the
// figure's single damping frame) with three different flutter speeds, each the same
// binary's `bemrom flutter --x-alpha X` to 1e-4 (a browser's wasm engine may round
// differently from the native build; they agree to 1e-6 under Node), that they share
// one pool of at most min(hardwareConcurrency, 4) workers, that changing an attribute
// runs again (a new result event, another U_F) and that the live inputs do the same,
// that an invalid attribute (out of range, and not a number) shows its error with the
// attribute's name inside the element and keeps the last graph, that the element
// resizes with its box, that an element made by script takes a JSON `config` with
// attributes over it, that the CSS custom properties style it, and that there are no console errors, page errors, CSP
// violations or requests off 127.0.0.1. Screenshots: target/e2e/embed.png (the page)
// and target/e2e/embed-error.png (an element showing its error).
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
mkdirSync(shotDir, { recursive: true });
const log = (...a) => console.log('e2e embed:', ...a);

/** The native flutter speed of the default case with x_alpha = `x` (the reference). */
const nativeUf = (x) =>
  JSON.parse(execFileSync(bin, ['flutter', '--x-alpha', String(x), '--format', 'json'], { encoding: 'utf8' })).flutter.speed;

const { server, base } = await serve(bin, repo);

const browser = await launch();

/** Waits until element `id` is in `state` with a result other than `not` (a new run). */
const settled = (page, id, not = null) =>
  page.waitForFunction(([id, not]) => {
    const el = document.getElementById(id);
    return el && (el.state === 'done' || el.state === 'error') && (not === null || el.result?.flutter?.speed !== not || el.state === 'error');
  }, [id, not], { timeout: 60000 });

/** How many pixels of an element's graph canvas are not the white sheet (ink drawn). */
const ink = (page, id) =>
  page.evaluate((id) => {
    const c = document.getElementById(id).shadowRoot.querySelector('canvas.plots');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
    return { n, width: c.width, height: c.height, css: c.clientWidth };
  }, id);

let failed = false;
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const errors = [];
  const external = [];
  const workers = [];
  context.on('request', (r) => {
    const u = new URL(r.url());
    if (!['data:', 'blob:'].includes(u.protocol) && u.hostname !== '127.0.0.1') external.push(r.url());
  });
  const page = await context.newPage();
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
  page.on('worker', (w) => workers.push(w.url()));
  await page.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  const t0 = Date.now();
  await page.goto(`${base}www/embed.html`);
  // Before the solver is there, each element says so in its box.
  const early = await page.evaluate(() => document.getElementById('cg-0').shadowRoot.querySelector('.state').textContent);
  assert.match(early, /loading the solver|computing/, `the loading state: ${early}`);
  for (const id of ['cg-0', 'cg-1', 'cg-2', 'live']) await settled(page, id);
  log(`four elements done ${Date.now() - t0} ms after opening the page`);

  // Three graphs, three different flutter speeds, each the native one.
  const speeds = [];
  for (const [id, x] of [['cg-0', 0], ['cg-1', 0.1], ['cg-2', 0.2]]) {
    const r = await page.evaluate((id) => {
      const el = document.getElementById(id);
      return { state: el.state, uf: el.result?.flutter?.speed, x: el.result?.config?.x_alpha, line: el.shadowRoot.querySelector('.results').textContent };
    }, id);
    assert.equal(r.state, 'done', `${id}: ${JSON.stringify(r)}`);
    assert.equal(r.x, x, `${id}: the attribute x-alpha reached the configuration`);
    const native = nativeUf(x);
    assert.ok(Math.abs(r.uf - native) < 1e-4, `${id}: U_F ${r.uf} against the native ${native}`);
    assert.ok(r.line.includes(`UF = ${r.uf.toFixed(3)}`), `${id}: the results line: ${r.line}`);
    const px = await ink(page, id);
    assert.ok(px.n > 2000 && px.width === px.css, `${id}: a graph is drawn (${JSON.stringify(px)})`);
    speeds.push(r.uf);
  }
  assert.ok(speeds[0] > speeds[1] + 0.1 && speeds[1] > speeds[2] + 0.1, `U_F falls as the c.g. moves aft: ${speeds}`);
  log('U_F for x_alpha 0, 0.1, 0.2:', speeds.map((s) => s.toFixed(4)).join(', '));
  // The page's table from the result events.
  const table = await page.$$eval('#summary tbody tr', (rows) => rows.map((r) => r.children[1].textContent));
  assert.deepEqual(table, speeds.map((s) => s.toFixed(3)), 'the summary table holds the three U_F');
  // One pool: the module's workers, at most min(hardwareConcurrency, 4), for four elements.
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  const poolWorkers = workers.filter((u) => u.endsWith('/pkg/element-worker.js'));
  assert.ok(poolWorkers.length >= 1 && poolWorkers.length <= Math.min(cores, 4), `pool of ${poolWorkers.length} workers (${cores} cores): ${workers}`);
  log(`${poolWorkers.length} workers for 4 elements (${cores} cores)`);
  await page.screenshot({ path: join(shotDir, 'embed.png'), fullPage: true });

  // Changing an attribute runs again: a result event with the new configuration.
  const rerun = await page.evaluate(() => new Promise((ok) => {
    const el = document.getElementById('cg-1');
    el.addEventListener('result', (e) => ok({ x: e.detail.config.x_alpha, uf: e.detail.flutter?.speed, same: e.detail === el.result }), { once: true });
    el.setAttribute('x-alpha', '0.3');
  }));
  assert.equal(rerun.x, 0.3, `the re-run's configuration: ${JSON.stringify(rerun)}`);
  assert.ok(rerun.same && Math.abs(rerun.uf - nativeUf(0.3)) < 1e-4, `re-run U_F ${rerun.uf} against ${nativeUf(0.3)}`);
  log('x-alpha 0.1 → 0.3: U_F', rerun.uf.toFixed(4));
  // Several changes in a burst are one run (debounced), with the last value.
  const burst = await page.evaluate(() => new Promise((ok) => {
    const el = document.getElementById('cg-1');
    let n = 0;
    el.addEventListener('result', () => n++);
    for (const x of ['0.25', '0.22', '0.05']) el.setAttribute('x-alpha', x);
    setTimeout(() => ok({ n, x: el.result.config.x_alpha }), 4000);
  }));
  assert.deepEqual(burst, { n: 1, x: 0.05 }, `a burst of three changes: ${JSON.stringify(burst)}`);

  // The live inputs: typing sets the attribute and runs.
  const live = page.locator('#live').locator('input[name="x_alpha"]');
  const before = await page.evaluate(() => document.getElementById('live').result.flutter.speed);
  await live.fill('0.05');
  await settled(page, 'live', before);
  const after = await page.evaluate(() => {
    const el = document.getElementById('live');
    return { attr: el.getAttribute('x-alpha'), uf: el.result.flutter.speed, frames: el.shadowRoot.querySelectorAll('input').length };
  });
  assert.equal(after.attr, '0.05', 'the input wrote its attribute');
  assert.equal(after.frames, 2, 'two live inputs (controls="x_alpha, mass_ratio")');
  assert.ok(Math.abs(after.uf - nativeUf(0.05)) < 1e-4, `live U_F ${after.uf} against ${nativeUf(0.05)}`);

  // Invalid attributes: the message, with the attribute's name, inside the element.
  for (const [value, expect] of [['5', /attribute x-alpha: .*x_alpha.*\(-1, 1\)/], ['abc', /attribute x-alpha: "abc" is not a number/]]) {
    await page.evaluate((v) => document.getElementById('cg-2').setAttribute('x-alpha', v), value);
    await page.waitForFunction((re) => {
      const el = document.getElementById('cg-2');
      return el.state === 'error' && new RegExp(re).test(el.shadowRoot.querySelector('.error').textContent);
    }, expect.source, { timeout: 30000 }).catch(() => {});
    const shown = await page.evaluate(() => {
      const el = document.getElementById('cg-2');
      const box = el.shadowRoot.querySelector('.error');
      return { text: box.textContent, hidden: box.hidden, visible: box.getBoundingClientRect().height > 0, keeps: el.result?.config?.x_alpha };
    });
    assert.ok(!shown.hidden && shown.visible && expect.test(shown.text), `x-alpha="${value}": ${JSON.stringify(shown)}`);
    assert.equal(shown.keeps, 0.2, 'the last good result stays');
    log(`x-alpha="${value}":`, shown.text);
  }
  await page.locator('#cg-2').screenshot({ path: join(shotDir, 'embed-error.png') });
  // A JSON config that is not an object, and a good value again clears the error.
  await page.evaluate(() => document.getElementById('cg-2').setAttribute('config', '[1, 2]'));
  await page.waitForFunction(() => /attribute config: a JSON object/.test(document.getElementById('cg-2').shadowRoot.querySelector('.error').textContent));
  await page.evaluate(() => {
    const el = document.getElementById('cg-2');
    el.removeAttribute('config');
    el.setAttribute('x-alpha', '0.2');
  });
  await page.waitForFunction(() => document.getElementById('cg-2').state === 'done', null, { timeout: 60000 });
  assert.ok(await page.evaluate(() => document.getElementById('cg-2').shadowRoot.querySelector('.error').hidden), 'the error is cleared');
  // The figure drawPlots painted last (this element's, just drawn): the U-g graph alone.
  const graphs = () => page.evaluate(async () => (await import('../pkg/bemrom.js')).lastPlotsFigure()?.frames.map((f) => f.graph));
  assert.deepEqual(await graphs(), ['damping'], 'show without "frequency": the U-g graph alone');

  // It resizes with its box: a narrower element redraws its canvas at the new width.
  await page.evaluate(() => (document.getElementById('live').style.width = '500px'));
  await page.waitForFunction(() => {
    const c = document.getElementById('live').shadowRoot.querySelector('canvas.plots');
    return c.width === c.clientWidth && c.clientWidth < 500;
  }, null, { timeout: 10000 });
  assert.ok((await ink(page, 'live')).n > 2000, 'redrawn after the resize');
  assert.deepEqual(await graphs(), ['damping', 'frequency'], 'show="frequency": both graphs');

  // An element made by script, configured by JSON and an attribute over it: the nested
  // `speeds` keeps its default min and count; the flutter speed is the CLI's.
  const made = await page.evaluate(() => new Promise((ok) => {
    const el = document.createElement('bemrom-flutter');
    el.setAttribute('config', JSON.stringify({ aspect_ratio: 3, x_alpha: 0.3 }));
    el.setAttribute('speeds-max', '4');
    el.setAttribute('x-alpha', '0.15');
    el.addEventListener('result', (e) => ok({ config: e.detail.config, uf: e.detail.flutter?.speed }), { once: true });
    document.querySelector('article').append(el);
  }));
  assert.equal(made.config.aspect_ratio, 3);
  assert.equal(made.config.x_alpha, 0.15, 'the attribute wins over the JSON');
  assert.deepEqual([made.config.speeds.min, made.config.speeds.max, made.config.speeds.count], [0.1, 4, 50]);
  const cli = JSON.parse(execFileSync(bin, ['flutter', '--aspect-ratio', '3', '--x-alpha', '0.15', '--speeds-max', '4', '--format', 'json'],
    { encoding: 'utf8' })).flutter.speed;
  assert.ok(Math.abs(made.uf - cli) < 1e-4, `config + attributes: U_F ${made.uf} against the CLI's ${cli}`);
  // Themeable: the custom properties reach the shadow DOM.
  const themed = await page.evaluate(async () => {
    const el = document.getElementById('cg-0');
    el.style.setProperty('--bemrom-background', 'rgb(1, 2, 3)');
    el.style.setProperty('--bemrom-height', '200px');
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return { bg: getComputedStyle(el).backgroundColor, h: el.shadowRoot.querySelector('canvas.plots').clientHeight };
  });
  assert.deepEqual(themed, { bg: 'rgb(1, 2, 3)', h: 200 }, 'the custom properties style the element');

  const csp = await page.evaluate(() => window.__csp);
  assert.deepEqual(csp, [], `no CSP violation: ${csp}`);
  assert.deepEqual(errors, [], `no console or page errors:\n${errors.join('\n')}`);
  assert.deepEqual(external, [], `no request off 127.0.0.1: ${external}`);
  await context.close();
  log('passed');
} catch (e) {
  failed = true;
  console.error('e2e embed: FAILED:', e.message);
} finally {
  await browser.close();
  server.kill();
}
process.exit(failed ? 1 : 0);
