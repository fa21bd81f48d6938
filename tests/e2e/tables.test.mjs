// End-to-end test of the page's table editor (tables.js: the beam's spanwise table and
// the point masses), in headless Debian Chromium driven by playwright-core. Plain node
// script: exits non-zero on the first failure.
//
//   node tests/e2e/tables.test.mjs [path/to/bemrom]
//
// It starts `bemrom serve --port 0`, opens the page (the section closed, no rows: the
// default page), builds each grid's header from configSchema().tables, types a tip mass
// one semichord ahead of the elastic axis into the point masses' grid, pastes three rows
// of a beam table with a step at η = 0.5 (a header in another order, the c.g. shift left
// out) and types the shift and the tip row, runs, and checks the page's U_F, ω_F and U_D
// against the same binary's `bemrom flutter --set point_masses=… --set beam_table=…
// --format json` to the digits shown. A cell changed after the result re-runs at once
// (the mass moved aft: the CLI's U_F again); the link carries the tables and a reload
// brings them back. A paste without a required column, or with a row short of one, is
// refused with a message naming the paste's row and the column (too many rows: the first
// row beyond the limit), the table as it was; an
// unsorted station is validateConfig's error beside the grid, at its row's cell.
// Screenshots: target/e2e/tables.png (the editor filled) and target/e2e/tables-error.png
// (the unsorted station).
import { execFileSync } from 'node:child_process';
import { mkdirSync, existsSync } from 'node:fs';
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

const log = (...a) => console.log('e2e tables:', ...a);

// The inputs: a sweep far enough for the balanced wing's flutter point, and the tables.
const SPEEDS = [['speeds.min', '0.5'], ['speeds.max', '10'], ['speeds.count', '120']];
const MASS = { station: 1, mass: 0.4, offset: -1, inertia: 0 };
const ratios = (station, ei, gj, mass, inertia, cg_shift) => ({ station, ei, gj, mass, inertia, cg_shift });
const BEAM = [ratios(0, 1, 1, 1, 1, 0), ratios(0.5, 1, 1, 1, 1, 0), ratios(0.5, 0.6, 0.7, 0.8, 0.8, 0.1),
  ratios(1, 0.6, 0.7, 0.8, 0.8, 0.1)];
const cli = (masses) => JSON.parse(execFileSync(bin, ['flutter', ...SPEEDS.flatMap(([k, v]) => ['--set', `${k}=${v}`]),
  '--set', `point_masses=${JSON.stringify(masses)}`, '--set', `beam_table=${JSON.stringify(BEAM)}`, '--format', 'json'],
{ encoding: 'utf8' }));
const native = cli([MASS]);
const aft = cli([{ ...MASS, offset: 1 }]);
assert.ok(native.flutter && aft.flutter, 'the CLI finds both flutter points');


// Text pasted into a cell, as a spreadsheet's copy arrives (a paste event's clipboard).
const pasteInto = (page, selector, text) => page.$eval(selector, (el, text) => {
  const data = new DataTransfer();
  data.setData('text/plain', text);
  el.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }));
}, text);

const { server, base } = await serve(bin, repo);
const browser = await launch();
let failed = false;
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));

  await page.goto(`${base}www/#${new URLSearchParams(SPEEDS)}`);
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  assert.equal(await page.getAttribute('#tables', 'open'), null, 'the tables\' section is closed');
  assert.deepEqual([await texts(page, 'beam_table'), await texts(page, 'point_masses')], [[], []], 'no rows by default');

  // The grids' headers are the schema's columns: symbol, unit, meaning and range.
  const schema = await page.evaluate(async () => (await import('../pkg/bemrom.js')).configSchema().tables);
  for (const t of schema) {
    const heads = await page.$$eval(`${box(t.key)} thead th[data-col]`, (ths) => ths.map((th) => ({
      col: th.dataset.col, unit: th.querySelector('.unit').textContent, title: th.title })));
    assert.deepEqual(heads.map((h) => h.col), t.columns.map((c) => c.name), `${t.key}: a column each`);
    heads.forEach((h, i) => {
      const c = t.columns[i];
      assert.ok(h.title.includes(`valid ${c.valid}`) && h.unit.length > 0, `${c.key}: range and unit in the header (${h.title})`);
    });
  }
  await page.click('#tables > summary');

  // The point mass, typed (its default inertia comes with the row).
  await page.click(`${box('point_masses')} [data-action="add"]`);
  assert.equal(await page.inputValue(cell('point_masses', 0, 'inertia')), '0', 'a new row takes the defaults');
  await page.fill(cell('point_masses', 0, 'station'), '1');
  await page.fill(cell('point_masses', 0, 'mass'), '0.4');
  await page.fill(cell('point_masses', 0, 'offset'), '−1');

  // The beam: three rows pasted (tab-separated, the header in its own order, no cg_shift
  // column: the default 0), then row 2's shift and the tip row typed.
  await page.click(`${box('beam_table')} [data-action="paste"]`);
  await page.fill(`${box('beam_table')} textarea`,
    'station\tmass\tei\tgj\tinertia\n0\t1\t1\t1\t1\n0.5\t1\t1\t1\t1\n0.5\t0.8\t0.6\t0.7\t0.8\n');
  await page.click(`${box('beam_table')} [data-action="replace"]`);
  assert.deepEqual(await texts(page, 'beam_table'), [['0', '1', '1', '1', '1', '0', '0'], ['0.5', '1', '1', '1', '1', '0', '0'],
    ['0.5', '0.6', '0.7', '0.8', '0.8', '0', '0']], 'the paste, in the columns\' order, the shifts 0');
  assert.equal(await page.isVisible(`${box('beam_table')} textarea`), false, 'the paste panel closes once taken');
  await page.fill(cell('beam_table', 2, 'cg_shift'), '0.1');
  await page.click(`${box('beam_table')} [data-action="add"]`);
  for (const [col, v] of Object.entries(BEAM[3])) await page.fill(cell('beam_table', 3, col), String(v));
  await page.waitForFunction(() => !document.getElementById('run').disabled, null, { timeout: 10000 });
  mkdirSync(shotDir, { recursive: true });
  await page.locator('#tables').screenshot({ path: join(shotDir, 'tables.png') });

  // The run: the CLI's configuration and numbers.
  await page.click('#run');
  await page.waitForSelector('#status[data-state="done"]', { timeout: 300000 });
  const last = await page.evaluate(() => window.bemromPage.last);
  assert.deepEqual(last.config.point_masses, native.config.point_masses, 'the page runs the CLI\'s point masses');
  assert.deepEqual(last.config.beam_table, native.config.beam_table, 'the page runs the CLI\'s beam table');
  const [uf, wf, ud] = [await page.textContent('#uf'), await page.textContent('#wf'), await page.textContent('#ud')];
  shown(uf, native.flutter.speed, 'U_F');
  shown(wf, native.flutter.frequency, 'ω_F');
  shown(ud, native.divergence, 'U_D');
  log(`U_F ${uf}, ω_F ${wf}, U_D ${ud}: the CLI's ${native.flutter.speed}, ${native.flutter.frequency}, ${native.divergence}`);

  // A cell is live: the mass moved aft re-runs at once (the structure only).
  await page.fill(cell('point_masses', 0, 'offset'), '1');
  await page.waitForFunction(() => window.bemromPage.last?.config.point_masses?.[0].offset === 1 &&
    document.getElementById('status').dataset.state === 'done', null, { timeout: 60000 });
  const ufAft = await page.textContent('#uf');
  shown(ufAft, aft.flutter.speed, 'U_F with the mass aft (live)');
  log(`live: offset 1 gives U_F ${ufAft}, the CLI's ${aft.flutter.speed}`);

  // The link carries the tables; a reload brings them back.
  await page.waitForFunction(() => new URLSearchParams(location.hash.slice(1)).get('point_masses') === '1_0.4_1_0', null, { timeout: 5000 });
  const before = [await texts(page, 'beam_table'), await texts(page, 'point_masses')];
  const hash = await page.evaluate(() => location.hash);
  assert.match(hash, /beam_table=0_1_1_1_1_0_0\*0\.5_1_1_1_1_0_0\*0\.5_0\.6_0\.7_0\.8_0\.8_0\.1_0\*1_0\.6_0\.7_0\.8_0\.8_0\.1_0/, `the link: ${hash}`);
  await page.reload();
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  assert.deepEqual([await texts(page, 'beam_table'), await texts(page, 'point_masses')], before, 'the reload restores the tables');
  assert.equal(await page.getAttribute('#tables', 'open'), '', 'the section opens with rows');
  log(`reload: ${before[0].length} beam rows and ${before[1].length} point mass back from ${hash.length} characters of link`);

  // A paste missing a required column, or a row short of one, is refused: the message
  // names the paste's row (from 1) and the column; the table is as it was.
  const refused = async (key, text, what, pattern) => {
    const was = await texts(page, key);
    await pasteInto(page, cell(key, 0, 'mass'), text);
    const msg = await page.textContent(`${box(key)} .paste-error`);
    assert.match(msg, pattern, `${what}: ${msg}`);
    assert.ok(await page.isVisible(`${box(key)} .paste-error`), `${what}: the message is shown`);
    assert.deepEqual(await texts(page, key), was, `${what}: the table is as it was`);
    log(`${what}: "${msg}"`);
  };
  await refused('beam_table', 'station,ei,gj,inertia\n0,1,1,1\n1,0.5,0.5,0.5', 'no mass column', /row 1 of the paste \(counted from 1, the header included\), the header: no column mass/);
  await refused('beam_table', '0,1,1,1,1\n1,0.5,0.5', 'a short row', /row 2 of the paste \(counted from 1\), column mass/);
  await refused('beam_table', '0\t1\t1\t1\t1\n1\t0,5\t1\t1\t1', 'a decimal comma', /row 2 of the paste.*column ei.*"0,5" is not a number/);
  await refused('point_masses', `station,mass\n${'1,0.1\n'.repeat(51)}`, 'too many rows',
    /row 52 of the paste \(counted from 1, the header included\): 51 rows, more than the 50 of point_masses/);

  // An unsorted station: validateConfig's error beside the grid, at its row's cell.
  await page.fill(cell('beam_table', 1, 'station'), '0.6');
  const err = `${box('beam_table')} > .table-error`;
  await page.waitForFunction((s) => document.querySelector(s)?.textContent.includes('after 0.6'), err, { timeout: 5000 });
  const msg = await page.textContent(err);
  assert.match(msg, /^η, row 2: .*beam_table\.station.*0\.5 in row 2 after 0\.6/, `the error: ${msg}`);
  assert.ok(await page.$eval(cell('beam_table', 2, 'station'), (c) => c.classList.contains('invalid')), 'row 2\'s η is marked');
  assert.equal(await page.$$eval(`${box('beam_table')} input.invalid`, (cs) => cs.length), 1, 'only that cell');
  assert.equal(await page.isDisabled('#run'), true, 'Run is disabled');
  await page.locator('#tables').screenshot({ path: join(shotDir, 'tables-error.png') });
  log(`unsorted station: "${msg}"`);

  // A cell that is not a number is marked at it; Clear leaves the table out.
  await page.fill(cell('beam_table', 1, 'station'), 'x');
  await page.waitForFunction((s) => document.querySelector(s)?.textContent.includes('enter a number'), err, { timeout: 5000 });
  await page.click(`${box('beam_table')} [data-action="clear"]`);
  await page.waitForFunction(() => !document.getElementById('run').disabled, null, { timeout: 5000 });
  assert.equal(await page.isVisible(err), false, 'no error once cleared');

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
log('tables typed and pasted, run, live, linked, refused and marked ok');
