// End-to-end test of the web page in headless Debian Chromium, driven by playwright-core
// (no browser download). Plain node script: exits non-zero on the first failure.
//
//   node tests/e2e/page.test.mjs [path/to/bemrom]
//
// It starts `bemrom serve --port 0`, reads the URL from its stdout, runs the default
// case, checks that the form, the ranges, the stages and the paper's cases are
// configSchema()'s, the auto mesh's counts in the count fields, U_F (against the same
// binary's `bemrom flutter`), the graphs, the mesh view, the error estimate (U_F ± the
// speedError of the two refinedConfigs runs, in a second worker; stale estimates
// discarded), the coarse-mesh warning at the mesh field, field errors (three at once
// from one validation), the CSV and JSON downloads, that no request left 127.0.0.1,
// that the page works offline once loaded, and saves a screenshot to
// target/e2e/screenshot.png (outside the tree CI checks; update-readme.sh copies it),
// the form with the three invalid fields to target/e2e/invalid-fields.png, the results
// with the estimate to target/e2e/estimate.png and the form with the mesh warning to
// target/e2e/mesh-warning.png.
import { spawn, execFileSync } from 'node:child_process';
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

  // The default mesh is auto, and the count fields show its counts (meshPanels: the
  // core's choice for the wing).
  const auto = await page.evaluate(async () => {
    const { meshPanels, defaultConfig } = await import('../pkg/bemrom.js');
    const m = meshPanels(defaultConfig());
    return {
      defaultMesh: defaultConfig().mesh,
      selected: document.getElementById('f-mesh').value,
      want: [m.chordwise, m.spanwise].map(String),
      shown: ['f-mesh-chordwise', 'f-mesh-spanwise'].map((id) => document.getElementById(id).value),
    };
  });
  log('default mesh', auto.selected, 'with', auto.shown.join(' × '));
  assert.equal(auto.defaultMesh, 'auto', 'defaultConfig().mesh');
  assert.equal(auto.selected, 'auto', 'the mesh field starts at auto');
  assert.deepEqual(auto.shown, auto.want, 'the count fields show the auto mesh');
  assert.equal(await page.isVisible('#mesh-warning'), false, 'no mesh warning on the auto mesh');

  // Milliseconds in the page from a click on `selector` to the first DOM change after
  // which each of `dones` (CSS selectors) matches: the graphs are drawn in the task that
  // turns the status to done, so '#status[data-state="done"]' times click to graph.
  const timedClick = (selector, ...dones) => page.evaluate(([selector, dones]) => new Promise((ok) => {
    const t0 = performance.now();
    const times = dones.map(() => null);
    const obs = new MutationObserver(() => {
      dones.forEach((d, i) => times[i] ??= document.querySelector(d) ? Math.round(performance.now() - t0) : null);
      if (times.every((t) => t !== null)) {
        obs.disconnect();
        ok(times);
      }
    });
    obs.observe(document.body, { attributes: true, childList: true, subtree: true, characterData: true });
    document.querySelector(selector).click();
  }), [selector, dones]);
  const DONE = '#status[data-state="done"]';
  const PM = '#uf-error[data-value]:not([data-value=""])';

  const mesh = await inked('meshview');
  log('mesh view inked pixels', mesh);
  assert.ok(mesh.n > 0.02 * mesh.total, `the mesh view is blank (${mesh.n} of ${mesh.total} pixels)`);

  // The form is the schema's: one .field a parameter, in configSchema()'s order, each
  // printing the schema's symbol and what is valid.
  const form = await page.evaluate(async () => {
    const { configSchema } = await import('../pkg/bemrom.js');
    const schema = configSchema();
    const text = (html) => {
      const t = document.createElement('template');
      t.innerHTML = html;
      return t.content.textContent;
    };
    const rows = [...document.querySelectorAll('#groups .field')];
    return {
      keys: rows.map((r) => r.dataset.key),
      schemaKeys: schema.params.map((p) => p.key),
      pageKeys: window.bemromPage.fields.map((p) => p.key),
      legends: [...document.querySelectorAll('#groups legend')].map((l) => l.textContent),
      groups: schema.groups,
      stages: [...document.querySelectorAll('#stages li')].map((li) => li.dataset.stage),
      schemaStages: schema.stages,
      mismatched: schema.params.flatMap((p) => {
        const row = document.querySelector(`.field[data-key="${p.key}"]`);
        if (!row) return [];
        const sym = row.querySelector('.sym').innerHTML;
        const range = row.querySelector('.range').textContent;
        const want = p.kind === 'choice' ? p.note : `valid ${text(p.valid_html)}`;
        const out = [];
        if (sym !== p.symbol_html) out.push(`${p.key}: symbol ${sym} ≠ ${p.symbol_html}`);
        if (range !== want) out.push(`${p.key}: range ${range} ≠ ${want}`);
        if (p.kind === 'choice') {
          const opts = [...row.querySelectorAll('option')].map((o) => `${o.value}=${o.textContent}`);
          const want = p.choices.map((c) => `${c.value}=${c.label}`);
          if (opts.join('|') !== want.join('|')) out.push(`${p.key}: options ${opts} ≠ ${want}`);
        }
        return out;
      }),
    };
  });
  assert.deepEqual(form.keys, form.schemaKeys, 'the form fields are configSchema().params, in order');
  assert.deepEqual(form.pageKeys, form.schemaKeys, 'bemromPage.fields are the schema params');
  assert.deepEqual(form.legends, form.groups, 'a fieldset a schema group, in order');
  assert.deepEqual(form.stages, form.schemaStages, 'the stage chips are the schema stages');
  assert.deepEqual(form.mismatched, [], 'each field prints the schema symbol, range and choices');
  log(`form built from the schema: ${form.keys.length} fields in ${form.legends.length} groups`);

  // The ranges the schema gives are the ones Config::validate checks: at each end of
  // every range, and just beyond it, validateConfig accepts the field or names it in its
  // `errors`. Ends that depend on other fields (lo_rule/hi_rule) are the schema's values
  // for the defaults, tested at the defaults; the fuselage (checked only with a body)
  // at D/c 0.4.
  const ranges = await page.evaluate(async () => {
    const { validateConfig, configSchema, defaultConfig } = await import('../pkg/bemrom.js');
    const names = (config, key) => {
      try {
        validateConfig(config);
        return false;
      } catch (e) {
        return (e.errors ?? []).some((x) => x.parameter === key);
      }
    };
    const bad = [];
    let checked = 0;
    for (const p of configSchema().params) {
      if (!p.range) continue;
      const { lo, hi, open_lo, open_hi } = p.range;
      const at = (v) => {
        const config = defaultConfig();
        if (p.with_body) config.body_diameter_ratio = 0.4;
        const [a, b] = p.key.split('.');
        // The counts of a custom mesh: the other count small, so that 500 strips fit.
        if (a === 'mesh') config.mesh = { chordwise: 2, spanwise: 1, [b]: v };
        else if (b) config[a][b] = v;
        else config[a] = v;
        return config;
      };
      // Just beyond an end: the next count, or a millionth (relative) for a number.
      const step = (end) => (p.kind === 'integer' ? 1 : 1e-6 * Math.max(1, Math.abs(end)));
      const cases = [[lo, open_lo], [lo - step(lo), true], [hi, open_hi], [hi + step(hi), true]];
      for (const [v, refused] of cases) {
        checked++;
        if (names(at(v), p.key) !== refused) {
          bad.push(`${p.key} = ${v}: the schema's range ${p.valid_html} says ${refused ? 'invalid' : 'valid'}`);
        }
      }
    }
    return { bad, checked };
  });
  log(`schema ranges checked against validateConfig at ${ranges.checked} points`);
  assert.deepEqual(ranges.bad, [], 'the schema ranges match Config::validate');
  assert.ok(ranges.checked >= 40, `range points: ${ranges.checked}`);

  // The paper's cases come from the schema: a button each, its name the label and its
  // title the tooltip.
  const cases = await page.evaluate(async () => {
    const { configSchema } = await import('../pkg/bemrom.js');
    return {
      buttons: [...document.querySelectorAll('.cases button')].map((b) => [b.dataset.case, b.textContent, b.title]),
      schema: configSchema().cases.map((c) => [c.name, c.name, c.title]),
    };
  });
  assert.deepEqual(cases.buttons, cases.schema, 'the case buttons are the schema cases');
  assert.deepEqual(cases.buttons.map(([n]) => n), ['A', 'B', 'C', 'C′']);

  // The default case (auto mesh), against the same binary's native analysis.
  const native = JSON.parse(execFileSync(bin, ['flutter', '--format', 'json'], { encoding: 'utf8' }));
  const [defaultMs] = await timedClick('#run', DONE);
  const uf = Number(await page.getAttribute('#uf', 'data-value'));
  log(`U_F = ${uf} (${defaultMs} ms click to graph, auto mesh); shown as`, await page.textContent('#uf'),
    `; native ${native.flutter.speed}`);
  // The wasm build agrees with native to 1e-6 (tests/wasm.rs), but a browser's wasm
  // engine may round differently again (no FMA contraction guarantees, its own Math
  // functions): held to 1e-4.
  assert.ok(Math.abs(uf - native.flutter.speed) <= 1e-4 * native.flutter.speed,
    `U_F = ${uf}, native ${native.flutter.speed}`);
  assert.ok(Math.abs(Number(await page.textContent('#uf')) - uf) <= 5e-5, 'U_F shown to 4 decimals');
  const ran = await page.evaluate(() => window.bemromPage.last.analysis.mesh);
  assert.deepEqual([ran.chordwise, ran.spanwise].map(String), auto.want, 'the run used the auto mesh');
  assert.equal((await page.textContent('#uf-error')).trim(), '', 'no ± without the error estimate');
  assert.equal(await page.isVisible('#row-estimate'), false, 'no estimate row without the box');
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

  mkdirSync(shotDir, { recursive: true });
  await page.screenshot({ path: join(shotDir, 'screenshot.png'), fullPage: false });
  log('screenshot saved to', join(shotDir, 'screenshot.png'));

  // The CSV download (branchesCsv, the CLI's layout): a header and one row a branch and
  // speed, 4 structural modes × 50 speeds for the default.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#csv')]);
  const csvPath = join(shotDir, 'flutter.csv');
  await dl.saveAs(csvPath);
  const { readFileSync } = await import('node:fs');
  const lines = readFileSync(csvPath, 'utf8').trim().split('\n');
  assert.equal(lines[0], 'branch,speed,damping,frequency');
  assert.equal(lines.length, 1 + 4 * 50, 'CSV: header + 4 branches × 50 speeds');
  assert.match(lines[1], /^1,0\.1,/, 'CSV: branch 1 first, at the lowest speed');

  // The JSON download: the configuration and the analysis.
  const [dj] = await Promise.all([page.waitForEvent('download'), page.click('#json')]);
  const jsonPath = join(shotDir, 'flutter.json');
  await dj.saveAs(jsonPath);
  const saved = JSON.parse(readFileSync(jsonPath, 'utf8'));
  assert.equal(saved.analysis.flutter.speed, uf);
  assert.equal(saved.config.aspect_ratio, 2);
  assert.ok(saved.typical_section.flutter.speed > 2, 'the JSON has the typical section');
  assert.equal(saved.analysis.flutter.speed_error, null, 'no speed_error without the estimate');

  // The error estimate. Ticked after the run: the two refined runs of the shown results
  // start in the second worker ("estimating…"), then U_F ± speedError(U_F, [u_c, u_s]),
  // which must equal the same computed here from two analyze() runs of refinedConfigs.
  const ticked = timedClick('#estimate', PM);
  await page.waitForSelector('#estimate-note:text("estimating…")', { timeout: 5000 });
  await page.locator('#results').screenshot({ path: join(shotDir, 'estimating.png') });
  const [estimateMs] = await ticked;
  assert.ok(await page.isChecked('#estimate'));
  const err = Number(await page.getAttribute('#uf-error', 'data-value'));
  log(`U_F ± ${err}: "${(await page.textContent('#results tr')).replace(/\s+/g, ' ').trim()}" ` +
    `(estimate ${estimateMs} ms after the run)`);
  assert.match(await page.textContent('#uf-error'), /^± \d\.\d{4}$/);
  assert.ok(err > 0 && err < 0.03 * uf, `the estimate ${err} is positive and below 3 % of U_F ${uf}`);
  const check = await page.evaluate(async () => {
    const { analyze, refinedConfigs, speedError } = await import('../pkg/bemrom.js');
    const { config, analysis } = window.bemromPage.last;
    const refined = refinedConfigs(config).map((c) => analyze(c).flutter.speed);
    return { err: speedError(analysis.flutter.speed, refined), refined, shown: window.bemromPage.estimate.speeds };
  });
  log('refined U_F (chordwise, spanwise) in the page context', check.refined, '→ ±', check.err);
  assert.deepEqual(check.shown, check.refined, 'the second worker ran the refinedConfigs');
  assert.ok(Math.abs(err - check.err) <= 1e-12, `± ${err} = speedError ${check.err}`);
  assert.match(await page.textContent('#estimate-detail'), /× .*×/, 'the estimate row names the refined meshes');
  await page.locator('#results').screenshot({ path: join(shotDir, 'estimate.png') });
  // The JSON download carries it as flutter.speed_error (the CLI's --error-estimate).
  const [de] = await Promise.all([page.waitForEvent('download'), page.click('#json')]);
  await de.saveAs(jsonPath);
  assert.equal(JSON.parse(readFileSync(jsonPath, 'utf8')).analysis.flutter.speed_error, err);
  // The shared link keeps the box ticked.
  await page.waitForFunction(() => location.hash.includes('estimate=1'));
  const page4 = await context.newPage();
  await page4.goto(page.url());
  await page4.waitForSelector('#status[data-state="ready"]');
  assert.ok(await page4.isChecked('#estimate'), 'the link keeps the error-estimate box');
  await page4.close();

  // Stale estimates: a run of another configuration (AR 3) drops the ± at once; when
  // its main run is done and its estimate still runs, a run of AR 2 again discards that
  // one (its worker stopped) and ends with AR 2's estimate, the same ± as before.
  await page.fill('#f-aspect_ratio', '3');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  await page.click('#run');
  assert.equal(await page.getAttribute('#uf-error', 'data-value'), '', 'the old ± goes with a new run');
  assert.match(await page.textContent('#estimate-note'), /estimating…/);
  await page.waitForSelector('#status[data-state="done"]', { timeout: 120000 });
  const mid = await page.evaluate(() => ({ id: window.bemromPage.estimate.id, done: window.bemromPage.estimate.done }));
  await page.fill('#f-aspect_ratio', '2');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  const [withEstimateMs, bothMs] = await timedClick('#run', DONE, PM);
  const again = await page.evaluate(() => ({
    err: Number(document.getElementById('uf-error').dataset.value),
    key: window.bemromPage.estimate.key,
    config: JSON.stringify(window.bemromPage.last.config),
    id: window.bemromPage.estimate.id,
  }));
  log(`AR 3's estimate ${mid.done ? 'had finished' : 'discarded while running'}; AR 2 again: ` +
    `${withEstimateMs} ms click to graph with the estimate beside it, ${bothMs} ms click to ±`);
  assert.ok(again.id > mid.id, 'a new estimate for the new run');
  assert.equal(again.key, again.config, 'the estimate shown is of the results shown');
  assert.ok(Math.abs(again.err - err) <= 1e-12, `AR 2 again: ± ${again.err} = ${err}`);
  // Unticked: no ±, no row.
  await page.uncheck('#estimate');
  assert.equal((await page.textContent('#uf-error')).trim(), '');
  assert.equal((await page.textContent('#estimate-note')).trim(), '');
  assert.equal(await page.isVisible('#row-estimate'), false);

  // The coarse-mesh warning: the coarse preset on a 4 % section is coarser than its auto
  // mesh, and the warning (meshWarning's text) shows at the mesh field, as a warning:
  // Run stays enabled. The auto mesh hides it, and its counts follow t/c.
  await page.selectOption('#f-mesh', 'coarse');
  await page.fill('#f-thickness_ratio', '0.04');
  await page.waitForSelector('#mesh-warning:visible', { timeout: 5000 });
  const warning = await page.evaluate(async () => {
    const { meshWarning, defaultConfig } = await import('../pkg/bemrom.js');
    return {
      shown: document.getElementById('mesh-warning').textContent,
      want: meshWarning({ ...defaultConfig(), thickness_ratio: 0.04, mesh: 'coarse' }),
      inRow: !!document.querySelector('.field[data-key="mesh"] #mesh-warning'),
      color: getComputedStyle(document.getElementById('mesh-warning')).color,
    };
  });
  log('mesh warning:', warning.shown);
  assert.equal(warning.shown, warning.want, 'the warning is meshWarning(config)');
  assert.ok(warning.inRow, 'at the mesh field');
  assert.equal(await page.locator('.field.invalid').count(), 0, 'a warning, not an error');
  assert.ok(!(await page.isDisabled('#run')), 'Run stays enabled with the warning');
  await page.locator('.inputs').screenshot({ path: join(shotDir, 'mesh-warning.png') });
  await page.selectOption('#f-mesh', 'auto');
  await page.waitForSelector('#mesh-warning', { state: 'hidden', timeout: 5000 });
  const thin = await page.evaluate(async () => {
    const { meshPanels, defaultConfig } = await import('../pkg/bemrom.js');
    const m = meshPanels({ ...defaultConfig(), thickness_ratio: 0.04 });
    return [m.chordwise, m.spanwise].map(String);
  });
  assert.deepEqual([await page.inputValue('#f-mesh-chordwise'), await page.inputValue('#f-mesh-spanwise')], thin,
    'auto at t/c 0.04: the count fields show its mesh');
  assert.notDeepEqual(thin, auto.want, 'the thin section has another auto mesh');
  await page.fill('#f-thickness_ratio', '0.12');
  await page.waitForFunction((want) => document.getElementById('f-mesh-chordwise').value === want[0], auto.want);
  // The coarse preset at the defaults (the old default mesh), for the timing.
  await page.selectOption('#f-mesh', 'coarse');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  const [coarseMs] = await timedClick('#run', DONE);
  const wasmMs = () => page.evaluate(() => Math.round(window.bemromPage.last.analysis.timings.reduce((s, [, ms]) => s + ms, 0)));
  log(`coarse 16 × 10 (the old default): ${coarseMs} ms click to graph (analysis ${await wasmMs()} ms); ` +
    `auto: ${defaultMs} ms`);
  assert.ok(await page.isVisible('#mesh-warning'), 'coarse at t/c 0.12 is coarser than auto too');
  await page.selectOption('#f-mesh', 'auto');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  const [againMs] = await timedClick('#run', DONE);
  log(`auto again: ${againMs} ms click to graph (analysis ${await wasmMs()} ms)`);

  // Three invalid fields (σ = −1, AR = 0, N = 1), entered without waiting for the
  // validation as one types, then Run: one validation marks exactly those three rows,
  // Run stays disabled and no run starts.
  const three = { sigma: '-1', aspect_ratio: '0', 'speeds.count': '1' };
  const before = await page.evaluate(() => window.bemromPage.validations);
  await page.evaluate((three) => {
    for (const [key, v] of Object.entries(three)) document.querySelector(`.field[data-key="${key}"] input`).value = v;
  }, three);
  await page.click('#run');
  const marked = await page.evaluate(() => ({
    keys: [...document.querySelectorAll('.field.invalid')].map((r) => r.dataset.key),
    messages: [...document.querySelectorAll('.field.invalid .error')].map((e) => e.textContent),
    validations: window.bemromPage.validations,
    formError: !document.getElementById('form-error').hidden,
  }));
  log('three invalid fields marked:', marked.keys.join(', '), `(${marked.validations - before} validation)`);
  assert.deepEqual(marked.keys, Object.keys(three), 'exactly the three invalid rows are marked');
  assert.equal(marked.validations - before, 1, 'from one validation');
  assert.equal(marked.formError, false, 'no form-level error');
  marked.messages.forEach((m, i) => assert.ok(m.includes(Object.keys(three)[i]), `the message names its field: ${m}`));
  assert.ok(await page.isDisabled('#run'), 'Run is disabled with three invalid fields');
  await page.waitForTimeout(300);
  assert.equal(await page.getAttribute('#status', 'data-state'), 'done', 'no run started');
  // Typed: the debounced validation marks the same three.
  await page.fill('#f-speeds-count', '1');
  await page.waitForFunction((n) => window.bemromPage.validations > n, marked.validations);
  await page.waitForTimeout(200);
  assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll('.field.invalid')].map((r) => r.dataset.key)),
    Object.keys(three), 'typed: the same three rows');
  await page.locator('.inputs').screenshot({ path: join(shotDir, 'invalid-fields.png') });
  await page.fill('#f-sigma', '0.4');
  await page.fill('#f-speeds-count', '50');
  await page.fill('#f-aspect_ratio', '2');
  await page.waitForFunction(() => !document.getElementById('run').disabled);
  assert.equal(await page.locator('.field.invalid').count(), 0, 'the marks go when the fields are fixed');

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
  assert.equal(await page.inputValue('#f-mesh'), 'auto');
  assert.equal(await page.inputValue('#f-sigma'), '0.4', 'a case starts from the defaults');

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
  await page.selectOption('#f-mesh', 'auto');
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
