// The npm package as a user gets it: `npm pack` in pkg/ (no warnings), the tarball
// installed offline into an empty folder, then
//  1. Node: `import … from 'bemrom'`, initSync with the installed wasm's bytes, an
//     analysis whose U_F is the native CLI's (1e-6: the same arithmetic; tests/wasm.rs
//     finds them equal to round-off), a field's error, and a Model's frequency and gust
//     responses against the CLI's `frf` and `gust`;
//  2. the browser: a page in that folder that loads node_modules/bemrom/element.js with
//     one script tag, served by a plain static server of this script's (not `bemrom
//     serve`), whose <bemrom-flutter> draws a graph with the same U_F (1e-4: a browser's
//     wasm engine may round differently), with no console errors.
//   node tests/e2e/package.test.mjs [path/to/bemrom]
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, existsSync, rmSync, readdirSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { dirname, join, resolve, extname, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { launch } from './browser.mjs';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const bin = resolve(process.argv[2] ?? join(process.env.CARGO_TARGET_DIR ?? join(repo, 'target'), 'release/bemrom'));
assert.ok(existsSync(bin), `no bemrom binary at ${bin}`);
const log = (...a) => console.log('package:', ...a);
const version = JSON.parse(readFileSync(join(repo, 'pkg/package.json'), 'utf8')).version;
const cargoVersion = readFileSync(join(repo, 'Cargo.toml'), 'utf8').match(/^version = "([^"]+)"/m)[1];
assert.equal(version, cargoVersion, 'the package version is Cargo.toml\'s');

const dir = mkdtempSync(join(tmpdir(), 'bemrom-package-'));
let failed = false;
let browser = null;
let server = null;
try {
  // npm pack: clean, the files the package lists.
  const pack = spawnSync('npm', ['pack', '--pack-destination', dir, '--json'], { cwd: join(repo, 'pkg'), encoding: 'utf8' });
  assert.equal(pack.status, 0, pack.stderr);
  assert.doesNotMatch(pack.stderr, /warn/i, `npm pack warned:\n${pack.stderr}`);
  const [info] = JSON.parse(pack.stdout);
  const files = info.files.map((f) => f.path).sort();
  assert.deepEqual(files, ['README.md', 'bemrom.d.ts', 'bemrom.js', 'bemrom_bg.wasm', 'bemrom_bg.wasm.d.ts',
    'element-worker.js', 'element.d.ts', 'element.js', 'package.json', 'plain-error.js', 'schema.json'], 'the tarball\'s files');
  log(`${info.filename}: ${info.size} bytes packed, ${info.unpackedSize} unpacked`);

  // Installed offline from the file into an empty project.
  const app = join(dir, 'app');
  execFileSync('mkdir', ['-p', app]);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'try-bemrom', private: true, type: 'module' }));
  const install = spawnSync('npm', ['install', join(dir, info.filename), '--offline', '--no-audit', '--no-fund'],
    { cwd: app, encoding: 'utf8' });
  assert.equal(install.status, 0, install.stderr);
  assert.doesNotMatch(install.stderr, /warn/i, `npm install warned:\n${install.stderr}`);

  // 1. Node, as the package's README shows it.
  const native = (x) =>
    JSON.parse(execFileSync(bin, ['flutter', '--x-alpha', String(x), '--format', 'json'], { encoding: 'utf8' })).flutter.speed;
  writeFileSync(join(app, 'run.mjs'), `
import { readFileSync } from 'node:fs';
import { initSync, analyze, configSchema, Model } from 'bemrom';
initSync({ module: readFileSync(new URL(import.meta.resolve('bemrom/bemrom_bg.wasm'))) });
const r = analyze({ x_alpha: 0.2 });
let error = null;
try { analyze({ x_alpha: 5 }); } catch (e) { error = { parameter: e.parameter, message: e.message }; }
const m = Model.build({}, undefined);
const frf = m.frequencyResponse({ input: 'gust', speed: 2, k_min: 0.1, k_max: 1, points: 3 }).outputs[0].gain;
const gust = m.gust({ profile: '1-cos', length: 12.5, amplitude: 1 }, 2).peaks[0].max;
console.log(JSON.stringify({ uf: r.flutter.speed, keys: configSchema().params.length, error, frf, gust }));
`);
  const out = JSON.parse(execFileSync('node', ['run.mjs'], { cwd: app, encoding: 'utf8' }));
  // The gust's responses through the Model handle: the native CLI's (1e-6, as U_F).
  const cli = (args) => JSON.parse(execFileSync(bin, args, { encoding: 'utf8' }));
  const frf = cli(['frf', '--speed', '2', '--k-min', '0.1', '--k-max', '1', '--points', '3', '--format', 'json']);
  frf.outputs[0].gain.forEach((g, i) =>
    assert.ok(Math.abs(out.frf[i] / g - 1) < 1e-6, `Model.frequencyResponse: ${out.frf[i]} against the CLI's ${g}`));
  const peak = cli(['gust', '--speed', '2', '--format', 'json']).peaks[0].max;
  assert.ok(Math.abs(out.gust / peak - 1) < 1e-6, `Model.gust: ${out.gust} against the CLI's ${peak}`);
  assert.ok(Math.abs(out.uf - native(0.2)) < 1e-6, `Node: U_F ${out.uf} against the native ${native(0.2)}`);
  assert.ok(out.keys > 10, 'the schema is there');
  assert.equal(out.error?.parameter, 'x_alpha', `the error names its field: ${JSON.stringify(out.error)}`);
  log(`Node: U_F(x_alpha 0.2) = ${out.uf}, the native's to 1e-6; x_alpha 5: ${out.error.message}`);

  // 2. The element, in a page of that folder, from any static server.
  writeFileSync(join(app, 'index.html'), `<!doctype html><meta charset="utf-8"><title>t</title><link rel="icon" href="data:,">
<script type="module" src="node_modules/bemrom/element.js"></script>
<bemrom-flutter id="f" x-alpha="0.2" show="results frequency" style="width: 800px"></bemrom-flutter>`);
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json' };
  server = createServer((req, res) => {
    const path = normalize(join(app, decodeURIComponent(new URL(req.url, 'http://x').pathname)));
    if (!path.startsWith(app) || !existsSync(path)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': types[extname(path)] ?? 'application/octet-stream' });
    res.end(readFileSync(path));
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  browser = await launch();
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));
  await page.goto(`http://127.0.0.1:${server.address().port}/index.html`);
  await page.waitForFunction(() => ['done', 'error'].includes(document.getElementById('f')?.state), null, { timeout: 60000 });
  const shown = await page.evaluate(() => {
    const el = document.getElementById('f');
    const c = el.shadowRoot.querySelector('canvas.plots');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) ink++;
    return { state: el.state, uf: el.result?.flutter?.speed, ink, line: el.shadowRoot.querySelector('.results').textContent };
  });
  assert.equal(shown.state, 'done', JSON.stringify(shown));
  assert.ok(Math.abs(shown.uf - out.uf) < 1e-4, `the element's U_F ${shown.uf} against Node's ${out.uf}`);
  assert.ok(shown.ink > 2000, `a graph is drawn (${shown.ink} inked pixels)`);
  assert.deepEqual(errors, [], errors.join('\n'));
  log(`the element from the installed package: U_F = ${shown.uf.toFixed(6)}; ${shown.line}`);
  log('passed');
} catch (e) {
  failed = true;
  console.error('package: FAILED:', e.message);
} finally {
  await browser?.close();
  server?.close();
  rmSync(dir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
