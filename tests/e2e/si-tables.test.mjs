// End-to-end test of the SI form's tables (tables.js's grids from siSchema().tables, in
// SI mode in place of Table 1's), in headless Debian Chromium driven by playwright-core.
// Plain node script: exits non-zero on the first failure.
//
//   node tests/e2e/si-tables.test.mjs [path/to/bemrom]
//
// On the default SI wing (its root section read from the SI form's defaults) it pastes
// three rows of a beam table in SI, a step at mid-semispan to 0.6/0.7/0.8/0.75 of the
// root's EI/GJ/m/I_α with the c.g. 0.05 chord further aft (a header in another order),
// types the tip row and a tip mass of 0.3 kg 0.05 m ahead of the elastic axis, checks
// that the root's fields show row 0, read-only, and the tip's are not used, runs, and
// compares U_F (bω_θ and m/s) and f_F (Hz) shown with the same binary's `bemrom flutter
// --structure FILE --altitude KM --format json` for a file of the same fields (its `si`
// section), to the digits shown. A cell moved re-runs at once (the mass aft: the CLI's
// again). The link carries the SI tables and a reload brings them back. SI → Table 1
// shows the tables' ratios (the CLI's configuration's, to the digits shown) and runs to
// the same U_F; back to SI the rows are as typed; a Table 1 edit of the mass's offset
// comes back in SI through the core's inverse (siForm), the other rows as they were. A
// station beyond the semispan is siConfig's error under the SI grid at its cell, an
// unsorted one validateConfig's (from the SI wing), and row 0's EI the root's.
// Screenshots: target/e2e/si-tables.png (the SI tables filled) and
// target/e2e/si-tables-root.png (the SI form, its root's fields row 0's).
import { execFileSync } from 'node:child_process';
import { mkdirSync, existsSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { shown, cell, box, texts } from './checks.mjs';
import { serve } from './serve.mjs';
import { launch } from './browser.mjs';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const bin = resolve(process.argv[2] ?? join(process.env.CARGO_TARGET_DIR ?? join(repo, 'target'), 'release/bemrom'));
const shotDir = join(repo, 'target/e2e');
assert.ok(existsSync(bin), `no bemrom binary at ${bin} (cargo build --release first, or pass its path)`);

const log = (...a) => console.log('e2e si-tables:', ...a);
const BEAM = 'structure.beam_table';
const MASSES = 'structure.point_masses';

const close = (a, b, rel, what) =>
  assert.ok(Math.abs(a - b) <= rel * Math.max(Math.abs(a), Math.abs(b), 1e-300), `${what}: ${a} vs ${b} (rel ${rel})`);

// The SI results shown: U_F in m/s TAS and EAS (the text's first two numbers) and f_F in Hz.
async function siShown(page) {
  const m = (await page.textContent('#uf-si')).match(/^(\d+\.\d+) m\/s TAS, (\d+\.\d+) m\/s EAS/);
  assert.ok(m, 'U_F in m/s is shown');
  return { uf: await page.textContent('#uf'), tas: m[1], eas: m[2], hz: await page.textContent('#wf-si') };
}
function sameAsCli(s, ref, what) {
  shown(s.uf, ref.flutter.speed, `${what}: U_F/(bω_θ)`);
  shown(s.tas, ref.si.flutter.speed.tas, `${what}: U_F m/s TAS`);
  shown(s.eas, ref.si.flutter.speed.eas, `${what}: U_F m/s EAS`);
  shown(s.hz, ref.si.flutter.frequency_hz, `${what}: f_F Hz`);
}

const { server, base } = await serve(bin, repo);
const browser = await launch();
let failed = false;
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
  const ready = () => page.waitForFunction(() => !document.getElementById('run').disabled, null, { timeout: 10000 });
  const run = async () => {
    await ready();
    await page.click('#run');
    await page.waitForSelector('#status[data-state="done"]', { timeout: 300000 });
  };

  await page.goto(`${base}www/`);
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  await page.check('input[name="units"][value="si"]');
  assert.equal(await page.isVisible('#si-groups'), true, 'SI mode');

  // The SI grids are siSchema()'s tables, in place of Table 1's.
  const schema = await page.evaluate(async () => (await import('../pkg/bemrom.js')).siSchema().tables);
  assert.deepEqual(schema.map((t) => t.key), [BEAM, MASSES], 'the SI tables');
  await page.click('#tables > summary');
  for (const t of schema) {
    assert.ok(await page.isVisible(box(t.key)), `${t.key} is shown in SI mode`);
    const heads = await page.$$eval(`${box(t.key)} thead th[data-col]`, (ths) => ths.map((th) => ({
      col: th.dataset.col, unit: th.querySelector('.unit').textContent, title: th.title })));
    assert.deepEqual(heads.map((h) => h.col), t.columns.map((c) => c.name), `${t.key}: a column each`);
    heads.forEach((h, i) => assert.ok(h.unit === t.columns[i].unit && h.title.includes(`valid ${t.columns[i].valid}`),
      `${t.columns[i].key}: unit and range in the header (${h.unit}; ${h.title})`));
  }
  for (const key of ['beam_table', 'point_masses']) assert.equal(await page.isVisible(box(key)), false, `Table 1's ${key} is hidden`);
  assert.equal(await page.evaluate(() => document.getElementById('si-groups').nextElementSibling.id), 'tables', 'the SI tables under the SI form');

  // The default SI wing: its root section, chord, semispan, elastic axis and air.
  const si = Object.fromEntries(await Promise.all(['chord', 'semispan', 'ei', 'gj', 'mass', 'inertia', 'elastic_axis',
    'centre_of_gravity', 'altitude', 'dive_speed_eas'].map(async (k) => [k, (await page.inputValue(`#si-${k}`)).trim()])
    .map(async (p) => p.then(([k, text]) => [k, text === '' ? null : Number(text)]))));
  assert.equal(await page.inputValue('#si-air'), 'altitude', 'the default air is an altitude');
  const r12 = (v) => Number(v.toPrecision(12));
  const section = (station, [ei, gj, mass, inertia], aft) => ({ station, ei: r12(si.ei * ei), gj: r12(si.gj * gj),
    mass: r12(si.mass * mass), inertia: r12(si.inertia * inertia), centre_of_gravity: r12(si.centre_of_gravity / 100 + aft),
    elastic_axis: 0 });
  const half = si.semispan / 2;
  const step = [0.6, 0.7, 0.8, 0.75];
  const beam = [section(0, [1, 1, 1, 1], 0), section(half, [1, 1, 1, 1], 0), section(half, step, 0.05), section(si.semispan, step, 0.05)];
  const mass = { station: si.semispan, mass: 0.3, offset: -0.05, inertia: 0 };
  const cols = schema.map((t) => t.columns.map((c) => c.name));
  const row = (r, k) => cols[k].map((c) => String(r[c]));
  const cli = (masses) => {
    const file = join(tmpdir(), `bemrom-e2e-si-tables-${process.pid}.json`);
    writeFileSync(file, JSON.stringify({ chord: si.chord, semispan: si.semispan, elastic_axis: si.elastic_axis / 100,
      beam_table: beam, point_masses: masses }));
    const vd = si.dive_speed_eas == null ? [] : ['--dive-speed-eas', String(si.dive_speed_eas)];
    return JSON.parse(execFileSync(bin, ['flutter', '--structure', file, '--altitude', String(si.altitude), ...vd,
      '--format', 'json'], { encoding: 'utf8' }));
  };
  const ahead = cli([mass]);
  const aft = cli([{ ...mass, offset: 0.05 }]);
  assert.ok(ahead.flutter && aft.flutter && ahead.si && aft.si, 'the CLI finds both flutter points, in SI');

  // The beam: rows 0 to 2 pasted (comma-separated, the header in its own order), row 3
  // typed; the tip mass typed (its default inertia comes with the row).
  const order = ['station', 'mass', 'ei', 'gj', 'centre_of_gravity', 'inertia'];
  await page.click(`${box(BEAM)} [data-action="paste"]`);
  await page.fill(`${box(BEAM)} textarea`, [order, ...beam.slice(0, 3).map((r) => order.map((c) => r[c]))].map((r) => r.join(', ')).join('\n'));
  await page.click(`${box(BEAM)} [data-action="replace"]`);
  assert.deepEqual(await texts(page, BEAM), beam.slice(0, 3).map((r) => row(r, 0)), 'the paste, in the columns\' order');
  await page.click(`${box(BEAM)} [data-action="add"]`);
  for (const c of cols[0]) await page.fill(cell(BEAM, 3, c), String(beam[3][c]));
  await page.click(`${box(MASSES)} [data-action="add"]`);
  assert.deepEqual(await texts(page, MASSES), [['', '', '0', '0']], 'a new row takes the defaults');
  await page.fill(cell(MASSES, 0, 'station'), String(mass.station));
  await page.fill(cell(MASSES, 0, 'mass'), String(mass.mass));
  await page.fill(cell(MASSES, 0, 'offset'), '−0.05');
  await ready();

  // The root's fields are row 0's, read-only (once the form is validated, 120 ms after
  // the last keystroke); the tip's are not used.
  await page.waitForFunction(() => document.getElementById('si-ei').disabled, null, { timeout: 5000 });
  for (const k of ['ei', 'gj', 'mass', 'inertia', 'centre_of_gravity']) {
    assert.ok(await page.isDisabled(`#si-${k}`), `si.${k} is the table's`);
    assert.equal(Number(await page.inputValue(`#si-${k}`)), si[k], `si.${k} shows row 0`);
  }
  for (const k of ['ei_tip', 'gj_tip', 'mass_tip', 'inertia_tip']) assert.ok(await page.isDisabled(`#si-${k}`), `si.${k} is not used`);
  assert.ok(await page.isVisible('#si-table-note'), 'a note says so');
  mkdirSync(shotDir, { recursive: true });
  await page.locator('#si-groups').screenshot({ path: join(shotDir, 'si-tables-root.png') });
  await page.focus(cell(BEAM, 2, 'ei')); // a long number: its cell widens while edited
  await page.locator('#tables').screenshot({ path: join(shotDir, 'si-tables.png') });

  // The run: the CLI's numbers, to the digits shown.
  await run();
  const form = await page.evaluate(() => window.bemromPage.si);
  // (The structure file leaves a row's elastic_axis out where it is 0, the structure's.)
  const filed = beam.map(({ elastic_axis: ea, ...r }) => (ea ? { ...r, elastic_axis: ea } : r));
  assert.deepEqual(form.structure.beam_table, filed, 'the page\'s structure has the beam table typed');
  assert.deepEqual(form.structure.point_masses, [mass], 'and the point mass');
  const last = await page.evaluate(() => window.bemromPage.last.config);
  for (const key of ['beam_table', 'point_masses']) {
    last[key].forEach((r, i) => Object.entries(r).forEach(([c, v]) => close(v, ahead.config[key][i][c], 1e-12, `${key}.${i}.${c} in Table 1`)));
  }
  const run1 = await siShown(page);
  sameAsCli(run1, ahead, 'the mass ahead');
  log(`mass 0.05 m ahead: U_F ${run1.uf} bω_θ = ${run1.tas} m/s TAS, ${run1.eas} m/s EAS, f_F ${run1.hz} Hz; ` +
    `the CLI's ${ahead.flutter.speed}, ${ahead.si.flutter.speed.tas}, ${ahead.si.flutter.speed.eas}, ${ahead.si.flutter.frequency_hz}`);

  // A cell is live: the mass moved aft re-runs at once.
  await page.fill(cell(MASSES, 0, 'offset'), '0.05');
  await page.waitForFunction(() => window.bemromPage.si?.structure.point_masses?.[0].offset === 0.05 &&
    window.bemromPage.last?.config.point_masses?.[0].offset > 0 &&
    document.getElementById('status').dataset.state === 'done', null, { timeout: 60000 });
  const run2 = await siShown(page);
  sameAsCli(run2, aft, 'the mass aft (live)');
  log(`live, mass 0.05 m aft: U_F ${run2.uf} bω_θ = ${run2.tas} m/s TAS, f_F ${run2.hz} Hz; ` +
    `the CLI's ${aft.flutter.speed}, ${aft.si.flutter.speed.tas}, ${aft.si.flutter.frequency_hz}`);
  await page.fill(cell(MASSES, 0, 'offset'), '−0.05');

  // The link carries the SI tables; a reload brings them back, in SI mode.
  await page.waitForFunction(() => new URLSearchParams(location.hash.slice(1)).get('si.point_masses') === '1.6_0.3_−0.05_0', null, { timeout: 5000 });
  const hash = await page.evaluate(() => location.hash);
  const params = new URLSearchParams(hash.slice(1));
  assert.equal(params.get('units'), 'si');
  assert.equal(params.get('si.beam_table'), beam.map((r) => row(r, 0).join('_')).join('*'), 'the link\'s beam table');
  assert.ok(!params.has('beam_table') && !params.has('point_masses'), 'and not Table 1\'s');
  const before = [await texts(page, BEAM), await texts(page, MASSES)];
  await page.reload();
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  assert.ok(await page.isChecked('input[name="units"][value="si"]'), 'the reload is in SI mode');
  assert.deepEqual([await texts(page, BEAM), await texts(page, MASSES)], before, 'the reload restores the SI tables');
  assert.ok(await page.isDisabled('#si-ei') && await page.isVisible('#si-table-note'), 'the root is the table\'s again');
  await run();
  sameAsCli(await siShown(page), ahead, 'after the reload');
  log(`reload: ${before[0].length} beam rows and ${before[1].length} point mass back from ${hash.length} characters of link`);

  // SI → Table 1: the tables' ratios (the CLI's configuration's, to the digits shown), the
  // same U_F; back to SI, the rows as they were typed.
  await page.check('input[name="units"][value="table1"]');
  assert.ok(await page.isVisible(box('beam_table')) && !(await page.isVisible(box(BEAM))), 'Table 1\'s grids in Table 1 mode');
  const t1 = [await texts(page, 'beam_table'), await texts(page, 'point_masses')];
  for (const [k, key] of ['beam_table', 'point_masses'].entries()) {
    const columns = (await page.evaluate(async () => (await import('../pkg/bemrom.js')).configSchema().tables))[k].columns;
    assert.equal(t1[k].length, ahead.config[key].length, `${key}: a row each`);
    t1[k].forEach((cells, i) => columns.forEach((c, j) => shown(cells[j], ahead.config[key][i][c.name] ?? c.default, `Table 1 ${key}.${i}.${c.name}`)));
  }
  log(`Table 1: beam_table ${t1[0].map((r) => r.join(' ')).join(' | ')}; point_masses ${t1[1].map((r) => r.join(' ')).join(' | ')}`);
  await run();
  shown(await page.textContent('#uf'), ahead.flutter.speed, 'Table 1 U_F');
  assert.equal(await page.textContent('#uf'), run1.uf, 'Table 1 runs to the SI U_F');
  await page.check('input[name="units"][value="si"]');
  assert.deepEqual([await texts(page, BEAM), await texts(page, MASSES)], before, 'Table 1 → SI: the rows as typed');

  // A Table 1 edit (the mass's offset doubled) comes back through siForm: the SI offset
  // doubled, the beam's rows as they were (to the digits shown).
  await page.check('input[name="units"][value="table1"]');
  const offset = Number(t1[1][0][2]);
  await page.fill(cell('point_masses', 0, 'offset'), String(2 * offset));
  await ready();
  await page.check('input[name="units"][value="si"]');
  const back = [await texts(page, BEAM), await texts(page, MASSES)];
  back[0].forEach((cells, i) => cells.forEach((text, j) => shown(text, beam[i][cols[0][j]], `siForm: beam_table.${i}.${cols[0][j]}`)));
  shown(back[1][0][2], -0.1, 'siForm: the offset doubled, in m');
  shown(back[1][0][1], mass.mass, 'siForm: the mass in kg');
  log(`Table 1 offset ${offset} → ${2 * offset} b: SI offset ${back[1][0][2]} m; beam ${back[0].map((r) => r.join(' ')).join(' | ')}`);
  await page.fill(cell(MASSES, 0, 'offset'), '−0.05');

  // Errors under the SI grid, at the cell: siConfig's (beyond the semispan), validateConfig's
  // of the Table 1 table it makes (unsorted), and row 0's EI (the root's field).
  const err = `${box(BEAM)} > .table-error`;
  const marked = async (col, rowN, pattern, what) => {
    await page.waitForFunction(([s, p]) => new RegExp(p).test(document.querySelector(s)?.textContent ?? ''), [err, pattern.source], { timeout: 5000 });
    const msg = await page.textContent(err);
    assert.match(msg, pattern, `${what}: ${msg}`);
    assert.deepEqual(await page.$$eval(`${box(BEAM)} input.invalid`, (cs) => cs.map((c) => c.name)), [`${BEAM}.${rowN}.${col}`], `${what}: the cell marked`);
    assert.ok(await page.isDisabled('#run'), `${what}: Run is disabled`);
    log(`${what}: "${msg}"`);
  };
  await page.fill(cell(BEAM, 3, 'station'), '2');
  await marked('station', 3, /^y, row 3: invalid `structure\.beam_table\.station`: got 2 in row 3, expected .*\[0, 1\.6\] m/, 'beyond the semispan');
  await page.fill(cell(BEAM, 3, 'station'), String(si.semispan));
  await page.fill(cell(BEAM, 1, 'station'), '1');
  await marked('station', 2, /^y, row 2: from the SI wing: invalid `beam_table\.station`: got 0\.5 in row 2 after 0\.625/, 'unsorted');
  await page.fill(cell(BEAM, 1, 'station'), String(half));
  await page.fill(cell(BEAM, 0, 'ei'), '-1');
  await marked('ei', 0, /^row 0 \(the root\), EI: invalid `ei`: got -1/, 'row 0\'s EI');
  await page.fill(cell(BEAM, 0, 'ei'), String(si.ei));
  await ready();
  assert.equal(await page.isVisible(err), false, 'no error once mended');

  // Clear: no table, the root's fields the form's own again (row 0's values).
  await page.click(`${box(BEAM)} [data-action="clear"]`);
  await ready();
  assert.ok(!(await page.isDisabled('#si-ei')) && !(await page.isVisible('#si-table-note')), 'without a table the root is the form\'s');
  assert.equal(Number(await page.inputValue('#si-ei')), si.ei, 'the root keeps row 0\'s EI');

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
log('SI tables typed and pasted, run against the CLI, live, linked, switched and marked ok');
