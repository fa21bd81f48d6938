// End-to-end test of the web page in headless Debian Chromium, driven by playwright-core
// (no browser download). Plain node script: exits non-zero on the first failure.
//
//   node tests/e2e/page.test.mjs [path/to/bemrom]
//
// It starts `bemrom serve --port 0`, reads the URL from its stdout, runs the default
// case, checks U_F, the graphs, the mesh view, a field error, that no request left
// 127.0.0.1, that the page works offline once loaded, and saves a screenshot to
// target/e2e/screenshot.png (outside the tree CI checks; update-readme.sh copies it).
import { spawn } from 'node:child_process';
import { mkdirSync, existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const bin = resolve(process.argv[2] ?? join(process.env.CARGO_TARGET_DIR ?? join(repo, 'target'), 'release/bemrom'));
const shotDir = join(repo, 'target/e2e');
const chromiumPath = process.env.CHROMIUM ?? '/usr/bin/chromium';
assert.ok(existsSync(bin), `no bemrom binary at ${bin} (cargo build --release first, or pass its path)`);
assert.ok(existsSync(chromiumPath), `no Chromium at ${chromiumPath} (bash scripts/setup.sh installs it)`);

const log = (...a) => console.log('e2e:', ...a);

// The server, and its URL from the first line it prints.
const server = spawn(bin, ['serve', '--port', '0', '--root', repo], { stdio: ['ignore', 'pipe', 'inherit'] });
const base = await new Promise((ok, fail) => {
  let out = '';
  const t = setTimeout(() => fail(new Error(`no URL from bemrom serve: ${out}`)), 10000);
  server.stdout.on('data', (d) => {
    out += d;
    const m = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
    if (m) {
      clearTimeout(t);
      ok(m[0]);
    }
  });
  server.on('exit', (c) => fail(new Error(`bemrom serve exited with ${c}: ${out}`)));
});
log('server at', base);

const browser = await chromium.launch({
  executablePath: chromiumPath,
  // As root in a sandbox without a GPU; no background traffic (the network is closed).
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
let failed = false;
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const external = [];
  const errors = [];
  context.on('request', (r) => {
    const u = new URL(r.url());
    if (!['data:', 'blob:'].includes(u.protocol) && u.hostname !== '127.0.0.1') external.push(r.url());
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));

  await page.goto(base); // / redirects to /www/
  assert.match(page.url(), /\/www\/$/, 'the root redirects to /www/');
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  log('page ready');

  // Non-blank canvases: pixels that differ from the white background.
  const inked = (id) => page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 235 || d[i + 1] < 235 || d[i + 2] < 235) n++;
    return { n, total: c.width * c.height };
  }, id);

  const mesh = await inked('meshview');
  log('mesh view inked pixels', mesh);
  assert.ok(mesh.n > 0.02 * mesh.total, `the mesh view is blank (${mesh.n} of ${mesh.total} pixels)`);

  // The ranges the page prints are the ones Config::validate checks: at each end of
  // every numeric range, and beyond it, validateConfig accepts or names the field.
  const ranges = await page.evaluate(async () => {
    const { validateConfig } = await import('../pkg/bemrom.js');
    const refused = (key, v) => {
      const [a, b] = key.split('.');
      try {
        // The fuselage is checked only for a wing-body (D/c 0.4, the paper's).
        if (a === 'fuselage') validateConfig({ body_diameter_ratio: 0.4, fuselage: { [b]: v } });
        // The counts of a custom mesh: the other count small, so that 500 strips fit.
        else if (a === 'mesh') validateConfig({ mesh: { chordwise: 2, spanwise: 1, [b]: v } });
        else validateConfig(b ? { [a]: { min: 0.1, max: 5, count: 50, [b]: v } } : { [a]: v });
        return false;
      } catch (e) {
        return e.parameter === key;
      }
    };
    const bad = [];
    let checked = 0;
    for (const f of window.bemromPage.fields) {
      const real = f.range.replace(/−/g, '-').match(/^([[(])(-?[\d.]+), (-?[\d.]+)([\])])/);
      const int = f.range.match(/^(\d+)–(\d+)/);
      let cases = [];
      if (real) {
        const [, open, lo, hi, close] = real;
        cases = [[+lo, open === '('], [+lo - 1, true], [+hi, close === ')'], [+hi + 1, true]];
      } else if (int) {
        const [lo, hi] = [+int[1], +int[2]];
        cases = [[lo, false], [lo - 1, true], [hi, false], [hi + 1, true]];
      }
      for (const [v, expect] of cases) {
        checked++;
        if (refused(f.key, v) !== expect) bad.push(`${f.key} = ${v}: page says ${f.range}`);
      }
    }
    return { bad, checked };
  });
  log(`printed ranges checked against validateConfig at ${ranges.checked} points`);
  assert.deepEqual(ranges.bad, [], 'the printed ranges match Config::validate');
  assert.ok(ranges.checked >= 40, `ranges parsed: ${ranges.checked}`);

  // The default case.
  const t0 = Date.now();
  await page.click('#run');
  await page.waitForSelector('#status[data-state="done"]', { timeout: 120000 });
  const uf = Number(await page.getAttribute('#uf', 'data-value'));
  log(`U_F = ${uf} (${Date.now() - t0} ms in the page); shown as`, await page.textContent('#uf'));
  // Native gives 2.7416; the wasm build agrees to 1e-6 (tests/wasm.rs), but a browser's
  // wasm engine may round differently again (no FMA contraction guarantees, its own
  // Math functions), so the page is held to the value the README quotes, 2.74, ±0.5 %.
  assert.ok(Math.abs(uf - 2.74) <= 0.005 * 2.74, `U_F = ${uf}, expected 2.74 ± 0.5 %`);
  assert.equal((await page.textContent('#uf')).slice(0, 4), '2.74');
  for (const id of ['wf', 'kf', 'ud', 'freqs', 'mesh', 'timings']) {
    assert.notEqual((await page.textContent(`#${id}`)).trim(), '–', `#${id} is filled in`);
  }
  const plots = await inked('plots');
  log('plots inked pixels', plots);
  assert.ok(plots.n > 0.02 * plots.total, `the graphs are blank (${plots.n} of ${plots.total} pixels)`);
  // Both graphs drawn: ink in the left and the right half.
  const halves = await page.evaluate(() => {
    const c = document.getElementById('plots');
    const g = c.getContext('2d');
    const count = (x0) => {
      const d = g.getImageData(x0, 0, c.width / 2, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] < 200) n++;
      return n;
    };
    return [count(0), count(c.width / 2)];
  });
  assert.ok(halves[0] > 2000 && halves[1] > 2000, `both graphs drawn: ${halves}`);

  await page.screenshot({ path: join(shotDir, 'screenshot.png'), fullPage: false }).catch(async () => {
    mkdirSync(shotDir, { recursive: true });
    await page.screenshot({ path: join(shotDir, 'screenshot.png') });
  });
  log('screenshot saved to', join(shotDir, 'screenshot.png'));

  // The CSV download: a header and one row a speed.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#csv')]);
  const csvPath = join(shotDir, 'flutter.csv');
  await dl.saveAs(csvPath);
  const { readFileSync } = await import('node:fs');
  const lines = readFileSync(csvPath, 'utf8').trim().split('\n');
  assert.match(lines[0], /^U\/\(b\*omega_theta\),g_1,omega_1\/omega_theta,g_2/);
  assert.equal(lines.length, 51, 'CSV: header + 50 speeds');

  // The JSON download: the configuration and the analysis.
  const [dj] = await Promise.all([page.waitForEvent('download'), page.click('#json')]);
  const jsonPath = join(shotDir, 'flutter.json');
  await dj.saveAs(jsonPath);
  const saved = JSON.parse(readFileSync(jsonPath, 'utf8'));
  assert.equal(saved.analysis.flutter.speed, uf);
  assert.equal(saved.config.aspect_ratio, 2);
  assert.ok(saved.typical_section.flutter.speed > 2, 'the JSON has the typical section');

  // An invalid input is marked at its field with the message naming the parameter.
  await page.fill('#f-aspect_ratio', '-1');
  await page.waitForSelector('.field[data-key="aspect_ratio"].invalid .error', { timeout: 5000 });
  const msg = await page.textContent('.field[data-key="aspect_ratio"] .error');
  log('field error:', msg);
  assert.match(msg, /aspect_ratio/);
  assert.match(msg, /\[0\.1, 200\]/);
  assert.ok(await page.isDisabled('#run'), 'Run is disabled while a field is invalid');

  // The shareable URL restores the inputs.
  await page.fill('#f-aspect_ratio', '3');
  await page.waitForFunction(() => location.hash.includes('aspect_ratio=3'));
  const shared = page.url();
  const page2 = await context.newPage();
  await page2.goto(shared);
  await page2.waitForSelector('#status[data-state="ready"]');
  assert.equal(await page2.inputValue('#f-aspect_ratio'), '3', 'the link restores the aspect ratio');
  await page2.close();

  // An error of the analysis itself (more modes than the wake has, known only once the
  // mesh is built) is put at its field too.
  await page.fill('#f-aero_modes', '395');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  await page.click('#run');
  await page.waitForSelector('.field[data-key="aero_modes"].invalid .error', { timeout: 30000 });
  const modesMsg = await page.textContent('.field[data-key="aero_modes"] .error');
  log('analysis error at the field:', modesMsg);
  assert.match(modesMsg, /aero_modes.*at most/);
  await page.fill('#f-aero_modes', '20');

  // The paper's case buttons load their inputs (C′: wing-body, D/c 0.4, AR 1).
  await page.click('.cases button[data-case="C′"]');
  assert.equal(await page.inputValue('#f-aspect_ratio'), '1');
  assert.equal(await page.inputValue('#f-body_diameter_ratio'), '0.4');
  assert.equal(await page.inputValue('#f-mesh'), 'coarse');

  // A wing-body (D/c > 0): the page runs the wing alone as a second pass, which must
  // reproduce the D/c = 0 flutter speed; the body raises U_F a little (README: +0.5 %
  // at AR 2 for D/c 0.4). An invalid fuselage is marked at its field.
  await page.fill('#f-body_diameter_ratio', '0.5');
  await page.fill('#f-aspect_ratio', '2');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  await page.click('#run');
  await page.waitForSelector('#status[data-state="done"]', { timeout: 120000 });
  const wingAlone = Number(await page.textContent('#ufwing'));
  const wingBody = Number(await page.getAttribute('#uf', 'data-value'));
  log(`wing-body U_F = ${wingBody}, wing alone ${wingAlone}`);
  assert.ok(Math.abs(wingAlone - uf) < 1e-4, `the wing-alone pass gives the D/c = 0 speed: ${wingAlone}`);
  assert.ok(wingBody > wingAlone && wingBody < 1.03 * wingAlone, `wing-body ${wingBody} vs wing alone ${wingAlone}`);
  assert.match(await page.textContent('#mesh-caption'), /body \d+/);
  await page.fill('#f-fuselage-wing_position', '0.2');
  await page.waitForSelector('.field[data-key="fuselage.wing_position"].invalid .error', { timeout: 30000 });
  const posMsg = await page.textContent('.field[data-key="fuselage.wing_position"] .error');
  log('fuselage error at the field:', posMsg);
  assert.match(posMsg, /fuselage\.wing_position/);
  await page.fill('#f-fuselage-wing_position', '2.5');

  // A custom mesh: editing a count selects "custom"; a bad count is marked at its field.
  await page.fill('#f-mesh-chordwise', '1');
  await page.waitForSelector('.field[data-key="mesh.chordwise"].invalid .error', { timeout: 30000 });
  assert.equal(await page.inputValue('#f-mesh'), 'custom');
  log('custom mesh error at the field:', await page.textContent('.field[data-key="mesh.chordwise"] .error'));
  await page.selectOption('#f-mesh', 'coarse');
  assert.equal(await page.inputValue('#f-mesh-chordwise'), '16', 'a preset shows its counts');
  await page.fill('#f-body_diameter_ratio', '0');

  // Cancel: a long run (paper mesh) is cancelled and a fresh worker runs the next one.
  await page.selectOption('#f-mesh', 'paper');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  await page.click('#run');
  await page.waitForSelector('#status[data-state="running"]');
  await page.click('#cancel');
  await page.waitForSelector('#status[data-state="cancelled"]');
  await page.selectOption('#f-mesh', 'coarse');
  await page.fill('#f-aspect_ratio', '2');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  await page.click('#run');
  await page.waitForSelector('#status[data-state="done"]', { timeout: 120000 });
  assert.ok(Math.abs(Number(await page.getAttribute('#uf', 'data-value')) - uf) < 1e-9, 'the run after a cancel');

  // Offline once loaded: the service worker answers when the network is gone.
  await page.evaluate(() => navigator.serviceWorker.ready);
  await context.setOffline(true);
  await page.reload();
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  log('reloaded offline: ready');
  await context.setOffline(false);

  // HiDPI: on a 2× screen the canvases' backing stores have twice the CSS pixels.
  const hidpi = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  const page3 = await hidpi.newPage();
  await page3.goto(base);
  await page3.waitForSelector('#status[data-state="ready"]');
  const sizes = await page3.evaluate(() => {
    const c = document.getElementById('meshview');
    return [c.width, c.clientWidth];
  });
  assert.equal(sizes[0], 2 * sizes[1], `mesh canvas at devicePixelRatio 2: ${sizes}`);
  await hidpi.close();

  const violations = await page.evaluate(() => window.bemromPage.violations);
  assert.deepEqual(violations, [], 'no Content-Security-Policy violations');
  assert.deepEqual(external, [], 'no request left 127.0.0.1');
  // An offline reload logs failed fetches of the network-first worker; anything else counts.
  const real = errors.filter((e) => !/ERR_INTERNET_DISCONNECTED|Failed to fetch|net::/.test(e));
  assert.deepEqual(real, [], 'no page errors');
  log('all checks passed');
} catch (e) {
  failed = true;
  console.error('e2e: FAILED:', e.message);
} finally {
  await browser.close();
  server.kill();
}
process.exit(failed ? 1 : 0);
