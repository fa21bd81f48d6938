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
// from one validation), the CSV and JSON downloads (the CSV's numbers against the
// JSON's), that no request left 127.0.0.1, the Content-Security-Policy (header and meta
// tag, enforced in the page's own script and in the worker, no violation from the first
// load on), what the graphs show (each branch's line in its colour and the flutter
// point, read back from the drawn figure and the canvas's pixels), HiDPI on every
// canvas, that an analysis runs offline once the page is loaded, and saves a screenshot to
// target/e2e/screenshot.png (outside the tree CI checks; update-readme.sh copies it),
// the form with the three invalid fields to target/e2e/invalid-fields.png, the results
// with the estimate to target/e2e/estimate.png, the form with the mesh warning to
// target/e2e/mesh-warning.png, the page after its offline run to target/e2e/offline.png
// and the graphs at devicePixelRatio 2 to target/e2e/hidpi-graphs.png. The units switch
// and the SI results: tests/e2e/units.mjs (target/e2e/si.png, si-form.png).
import { execFileSync } from 'node:child_process';
import { serve } from './serve.mjs';
import { mkdirSync, existsSync, readFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { launch } from './browser.mjs';
import { checkUnits } from './units.mjs';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const bin = resolve(process.argv[2] ?? join(process.env.CARGO_TARGET_DIR ?? join(repo, 'target'), 'release/bemrom'));
const shotDir = join(repo, 'target/e2e');
assert.ok(existsSync(bin), `no bemrom binary at ${bin} (cargo build --release first, or pass its path)`);

const log = (...a) => console.log('e2e:', ...a);

// The server, and its URL from the first line it prints.
const { server, base } = await serve(bin, repo);
log('server at', base);

// An address of another origin for the CSP probe: a listener of this test's on another
// port of 127.0.0.1, which counts the requests that reach it. With the policy enforced,
// none does.
let probeHits = 0;
const probeServer = createServer((req, res) => {
  probeHits++;
  res.writeHead(200, { 'access-control-allow-origin': '*', 'content-type': 'text/plain' });
  res.end('reached');
});
await new Promise((ok) => probeServer.listen(0, '127.0.0.1', ok));
const probeUrl = `http://127.0.0.1:${probeServer.address().port}/probe`;

// The branch colours, from their one definition (src/render/plot.rs, COLOURS): branch i
// (0-based, in the analysis's order) is drawn in PALETTE[i mod 8].
const PALETTE = [...readFileSync(join(repo, 'src/render/plot.rs'), 'utf8')
  .match(/pub const COLOURS: \[&str; \d+\] = \[([^\]]*)\]/)[1].matchAll(/"(#[0-9a-f]{6})"/g)].map((m) => m[1]);
assert.ok(PALETTE.length >= 4, `the palette from plot.rs: ${PALETTE}`);
const rgbOf = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
// What else a pixel of the graphs may be: the sheet, ink, the grid, the frames.
const OTHER_INK = ['#ffffff', '#000000', '#222222', '#e4e6ea', '#555555', '#999999'];

// Every securitypolicyviolation event of a context's pages, from the first load on: an
// init script (run before any of the page's own, at every load and reload) listens on
// the document and hands each event to the test. (A worker's events stay in the
// worker: the probe there reports its own.)
async function watchCsp(context, into) {
  await context.exposeBinding('bemromCspViolation', ({ frame }, v) => into.push({ page: frame.url(), ...v }));
  await context.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => window.bemromCspViolation({
      directive: e.effectiveDirective || e.violatedDirective, blocked: e.blockedURI,
    }), true);
  });
}

// The CSP probe's two attempts, refused: the eval (script-src) and the fetch of the
// probe's address (connect-src), each reported as a violation where it ran.
function assertRefused(where, p, { fetch = true } = {}) {
  assert.ok(p && !p.error, `${where}: the probe ran (${JSON.stringify(p)})`);
  const seen = p.violations.map((v) => `${v.directive} ${v.blocked}`);
  assert.match(p.eval, /^refused \(EvalError\)/, `${where}: eval is refused (${p.eval})`);
  assert.ok(seen.includes('script-src eval'), `${where}: the eval is a script-src violation (${seen})`);
  if (!fetch) return;
  assert.match(p.fetch, /^refused/, `${where}: a fetch of another origin is refused (${p.fetch})`);
  assert.ok(seen.some((v) => v.startsWith('connect-src ') && v.includes(new URL(probeUrl).host)),
    `${where}: the fetch is a connect-src violation (${seen})`);
}

// What the graph canvas shows, read back two ways: the figure drawPlots painted last
// (lastPlotsFigure: its primitives and each graph's data-to-pixel frame) against the
// analysis the page drew, and the canvas's pixels at the figure's points, at the
// screen's pixel ratio `dpr`.
// * Branch i is drawn in PALETTE[i]: every point of it inside a graph is a vertex of a
//   solid line of that colour there (on the U-ω graph, every point), and the pixel at
//   the middle of each segment between two such points has that colour, unless the
//   figure paints something over it later (a later branch where the lines cross, the
//   dashed U_F line, a marker, a callout box, a label, the frame).
// * The flutter point is a white circle with a black ring at (U_F, 0) on the U-g graph
//   and (U_F, ω_F) on the U-ω graph, and the flutter branch's line crosses the zero
//   line there, from below (stable) to above.
async function checkGraphs(page, label, dpr) {
  const { fig, analysis, size } = await page.evaluate(async () => {
    const { lastPlotsFigure } = await import('../pkg/bemrom.js');
    const c = document.getElementById('plots');
    return { fig: lastPlotsFigure(), analysis: window.bemromPage.last.analysis, size: [c.width, c.height, c.clientWidth, c.clientHeight] };
  });
  assert.ok(fig, `${label}: drawPlots drew a figure`);
  assert.equal(fig.scale, dpr, `${label}: the figure is painted at devicePixelRatio ${dpr}`);
  assert.deepEqual(size, [Math.round(dpr * fig.width), Math.round(dpr * fig.height), fig.width, fig.height],
    `${label}: the canvas's backing store is its CSS size × ${dpr}`);
  assert.deepEqual(fig.frames.map((f) => f.graph), ['damping', 'frequency'], `${label}: the U-g and U-ω graphs`);
  const at = (f, u, v) => [f.rect[0] + ((u - f.x[0]) / (f.x[1] - f.x[0])) * f.rect[2],
    f.rect[1] + ((f.y[1] - v) / (f.y[1] - f.y[0])) * f.rect[3]];
  const inside = (f, [x, y]) => x >= f.rect[0] - 1e-9 && x <= f.rect[0] + f.rect[2] + 1e-9 &&
    y >= f.rect[1] - 1e-9 && y <= f.rect[1] + f.rect[3] + 1e-9;
  const same = ([a, b], [c, d]) => Math.abs(a - c) < 1e-6 && Math.abs(b - d) < 1e-6;
  const items = fig.items.map((it, idx) => ({ ...it, idx }));
  const lines = items.filter((it) => it.kind === 'polyline');
  const solid = (l, colour, f) => l.data.stroke.colour === colour && l.data.stroke.dash.length === 0 &&
    l.data.stroke.opacity === 1 && l.data.points.every((p) => inside(f, p));
  // Whether item `it` paints within a pixel of p; `covered`: any item after `idx` does.
  const toSegment = ([x, y], [ax, ay], [bx, by]) => {
    const [dx, dy] = [bx - ax, by - ay];
    const t = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy || 1)));
    return Math.hypot(x - ax - t * dx, y - ay - t * dy);
  };
  const coversOne = (p, it) => {
    const d = it.data;
    switch (it.kind) {
      case 'polyline':
        return d.points.slice(1).some((q, j) => toSegment(p, d.points[j], q) < 0.5 * d.stroke.width + 1);
      case 'polygon': {
        const xs = d.points.map((q) => q[0]);
        const ys = d.points.map((q) => q[1]);
        return p[0] > Math.min(...xs) - 1 && p[0] < Math.max(...xs) + 1 && p[1] > Math.min(...ys) - 1 && p[1] < Math.max(...ys) + 1;
      }
      case 'rect': {
        const [x, y, w, h] = d.rect;
        const m = d.stroke ? 0.5 * d.stroke.width + 1 : 1;
        const near = p[0] > x - m && p[0] < x + w + m && p[1] > y - m && p[1] < y + h + m;
        if (d.fill) return near;
        // An outline only: near one of its sides.
        const within = p[0] > x + m && p[0] < x + w - m && p[1] > y + m && p[1] < y + h - m;
        return near && !within;
      }
      case 'marker':
        return Math.hypot(p[0] - d.x, p[1] - d.y) < d.size + 2;
      case 'text': {
        // Its box, generously: 0.75 em a character (the figure's own estimate is below
        // that), in the text's own axes (rotated about its anchor point).
        const w = 0.75 * d.size * d.spans.reduce((n, sp) => n + [...sp.text].length, 0);
        const x0 = d.anchor === 'start' ? 0 : d.anchor === 'middle' ? -w / 2 : -w;
        const [c, sn] = [Math.cos((d.rotate * Math.PI) / 180), Math.sin((d.rotate * Math.PI) / 180)];
        const [dx, dy] = [p[0] - d.x, p[1] - d.y];
        const [u, v] = [c * dx + sn * dy, -sn * dx + c * dy];
        return u > x0 - 1 && u < x0 + w + 1 && v > -0.6 * d.size - 1 && v < 0.9 * d.size + 1;
      }
      default:
        return false;
    }
  };
  const covered = (p, idx) => items.slice(idx + 1).some((it) => coversOne(p, it));
  const samples = []; // { p: [x, y] CSS px, colour, key }
  const shown = {};
  for (const f of fig.frames) {
    analysis.branches.forEach((b, i) => {
      const colour = PALETTE[i % PALETTE.length];
      const own = lines.filter((l) => solid(l, colour, f));
      const values = f.graph === 'damping' ? b.damping : b.frequency;
      const pts = b.speed.map((u, k) => at(f, u, values[k]));
      const key = `${f.graph} branch ${b.mode}`;
      const on = pts.filter((p) => inside(f, p));
      const off = on.filter((p) => !own.some((l) => l.data.points.some((q) => same(p, q))));
      assert.equal(off.length, 0, `${label}: ${key}: ${off.length} of its ${on.length} points on the graph are not on a ` +
        `${colour} line (${own.length} such lines)`);
      // The U-ω axis is the frequencies' range: every point is on the graph.
      if (f.graph === 'frequency') assert.equal(on.length, b.speed.length, `${label}: ${key}: every point on the graph`);
      // The middle of each segment of its line between two neighbouring speeds.
      let segments = 0;
      for (let k = 0; k + 1 < pts.length; k++) {
        const l = own.find((l) => l.data.points.some((q, j) => same(q, pts[k]) && j + 1 < l.data.points.length &&
          same(l.data.points[j + 1], pts[k + 1])));
        if (!l) continue;
        segments++;
        const mid = [0.5 * (pts[k][0] + pts[k + 1][0]), 0.5 * (pts[k][1] + pts[k + 1][1])];
        if (!covered(mid, l.idx)) samples.push({ p: mid, colour, key });
      }
      shown[key] = { points: on.length, segments, visible: samples.filter((x) => x.key === key).length };
    });
  }
  // The flutter branch crosses the zero line at the marker, from below (stable) to above.
  const fl = analysis.flutter;
  assert.ok(fl, `${label}: a flutter point`);
  const fb = analysis.branches.findIndex((b) => b.mode === fl.branch);
  // The curves are the ROM's: they cross at its crossing (U_F is the full-order point).
  const crossing = fl.rom_speed ?? fl.speed;
  const k = analysis.branches[fb].speed.findIndex((u) => u > crossing);
  assert.ok(analysis.branches[fb].damping[k - 1] < 0 && analysis.branches[fb].damping[k] >= 0,
    `${label}: branch ${fl.branch}'s damping changes sign at the ROM's crossing`);
  const markers = items.filter((it) => it.kind === 'marker' && it.data.shape === 'circle').map((it) => it.data);
  const rings = [];
  for (const f of fig.frames) {
    const want = at(f, fl.speed, f.graph === 'damping' ? 0 : fl.frequency);
    const m = markers.find((m) => same([m.x, m.y], want));
    assert.ok(m, `${label}: the flutter point on the ${f.graph} graph at ${want} (circles at ${markers.map((m) => [m.x, m.y])})`);
    rings.push({ graph: f.graph, m });
    if (f.graph === 'damping') {
      const pts = lines.filter((l) => solid(l, PALETTE[fb % PALETTE.length], f)).flatMap((l) => l.data.points);
      assert.ok(pts.some(([x, y]) => x < m.x && y > m.y) && pts.some(([x, y]) => x > m.x && y < m.y),
        `${label}: the flutter branch's line crosses the zero line at the marker`);
    }
  }
  // The pixels: each sample's, each marker's centre and 8 points on its ring.
  const ringAt = (m) => Array.from({ length: 8 }, (_, j) => [m.x + m.size * Math.cos(j * Math.PI / 4), m.y + m.size * Math.sin(j * Math.PI / 4)]);
  const points = [...samples.map((x) => x.p), ...rings.flatMap(({ m }) => [[m.x, m.y], ...ringAt(m)])];
  const rgb = await page.evaluate(([points, dpr]) => {
    const c = document.getElementById('plots');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    return points.map(([x, y]) => {
      const i = 4 * (Math.floor(y * dpr) * c.width + Math.floor(x * dpr));
      return [d[i], d[i + 1], d[i + 2]];
    });
  }, [points, dpr]);
  // A pixel's colour: the nearest of the figure's colours.
  const candidates = [...PALETTE, ...OTHER_INK].map((h) => [h, rgbOf(h)]);
  const nearest = (c) => candidates.reduce((a, [h, v]) => {
    const d = Math.hypot(c[0] - v[0], c[1] - v[1], c[2] - v[2]);
    return d < a[1] ? [h, d] : a;
  }, ['', Infinity])[0];
  const wrong = samples.map((x, j) => ({ ...x, got: rgb[j] })).filter((x) => nearest(x.got) !== x.colour);
  log(`${label}: each line's points on the graph, segments, and uncovered segment middles sampled:`,
    Object.entries(shown).map(([key, n]) => `${key} ${n.points}/${n.segments}/${n.visible}`).join(', '),
    `; ${wrong.length} of ${samples.length} samples not in their branch's colour`);
  // Every line is seen: a graph's line with points on it has uncovered segments to sample
  // (at least a fifth of them; measured: a third or more).
  for (const [key, n] of Object.entries(shown)) {
    if (n.segments > 0) assert.ok(n.visible >= Math.max(3, n.segments / 5), `${label}: ${key}: ${n.visible} of ${n.segments} segments uncovered`);
  }
  // And each sample shows its branch's colour: 98 % (measured: all).
  assert.ok(wrong.length <= 0.02 * samples.length,
    `${label}: ${wrong.length} of ${samples.length} line pixels not in their branch's colour, e.g. ` +
    JSON.stringify(wrong.slice(0, 4).map((x) => [x.key, x.colour, x.p.map((v) => +v.toFixed(1)), x.got])));
  let j = samples.length;
  for (const { graph } of rings) {
    const centre = rgb[j++];
    const ring = rgb.slice(j, j + 8);
    j += 8;
    assert.ok(centre.every((v) => v >= 230), `${label}: the flutter point on the ${graph} graph is white inside (${centre})`);
    const dark = ring.filter((c) => Math.max(...c) < 128).length;
    assert.ok(dark >= 6, `${label}: the flutter point on the ${graph} graph has its black ring (${dark} of 8 dark: ${JSON.stringify(ring)})`);
  }
  return shown;
}

const browser = await launch();
let failed = false;
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
  const csp = [];
  await watchCsp(context, csp);
  const page = await context.newPage();
  const external = [];
  const errors = [];
  context.on('request', (r) => {
    const u = new URL(r.url());
    if (!['data:', 'blob:'].includes(u.protocol) && u.hostname !== '127.0.0.1') external.push(r.url());
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && errors.push(`console: ${m.text()}`));

  const first = await page.goto(base); // / redirects to /www/
  assert.match(page.url(), /\/www\/$/, 'the root redirects to /www/');
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  log('page ready');

  // The Content-Security-Policy. The page carries it as its meta tag (its policy where
  // it is served without the header: any static file server), `bemrom serve` sends it
  // as the page's header (with frame-ancestors, which a meta tag cannot carry) and as
  // each script's, which is a worker's policy. It forbids eval ('wasm-unsafe-eval'
  // only) and connections off this origin.
  const meta = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.content ?? null);
  assert.ok(meta, 'the page has its Content-Security-Policy meta tag');
  assert.match(meta, /script-src 'self' 'wasm-unsafe-eval';/);
  assert.match(meta, /connect-src 'self';/);
  assert.doesNotMatch(meta, /'unsafe-eval'|'unsafe-inline'|\*/, 'no unsafe-eval, unsafe-inline or wildcard');
  assert.equal(first.headers()['content-security-policy'], `${meta}; frame-ancestors 'self'`, 'the page\'s CSP header');
  const workerCsp = (await page.request.get(new URL('worker.js', page.url()).href)).headers()['content-security-policy'];
  assert.equal(workerCsp, meta, 'worker.js is served with the page\'s policy');
  // Enforced: the probe's eval and fetch of another origin, run by the page's own script
  // and inside a worker of worker.js, are refused and reported, and nothing reached the
  // other origin.
  const probe = await page.evaluate((url) => window.bemromPage.cspProbe(url), probeUrl);
  assertRefused('page', probe.page);
  assertRefused('worker', probe.worker);
  assert.equal(probeHits, 0, 'no request reached the other origin');
  log('CSP: header and meta tag;', `page: eval ${probe.page.eval}, fetch ${probe.page.fetch};`,
    `worker: eval ${probe.worker.eval}, fetch ${probe.worker.fetch}`);
  // The meta tag alone: served without the header (a plain file server), the page's
  // script is refused both just the same.
  {
    const bare = await browser.newContext({ serviceWorkers: 'block' });
    const bareCsp = [];
    await watchCsp(bare, bareCsp);
    await bare.route('**/www/', async (route) => {
      const r = await route.fetch();
      const headers = { ...r.headers() };
      delete headers['content-security-policy'];
      await route.fulfill({ response: r, headers });
    });
    const p = await bare.newPage();
    const r = await p.goto(`${base}www/`);
    assert.equal(r.headers()['content-security-policy'], undefined, 'the header is stripped');
    await p.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
    const only = await p.evaluate((url) => window.bemromPage.cspProbe(url), probeUrl);
    assertRefused('page with the meta tag alone', only.page);
    assert.equal(probeHits, 0, 'no request reached the other origin');
    assert.equal(bareCsp.length, only.page.violations.length, `the collector saw the probe's violations: ${JSON.stringify(bareCsp)}`);
    await bare.close();
    log('CSP: the meta tag alone refuses both too');
  }

  // Non-blank canvases: pixels that differ from the white background.
  const inked = (id, on = page) => on.evaluate((id) => {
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
  // printing the schema's symbol and what is valid (its markup rendered: markup.js).
  const form = await page.evaluate(async () => {
    const { configSchema } = await import('../pkg/bemrom.js');
    const { html, plain } = await import('./markup.js');
    const schema = configSchema();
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
        const want = p.kind === 'choice' ? p.note : `valid ${plain(p.valid)}`;
        const out = [];
        if (sym !== html(p.symbol)) out.push(`${p.key}: symbol ${sym} ≠ ${html(p.symbol)}`);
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
    // A run refused for its estimated memory or time ("the analysis would need …") may
    // name a count at the end of its range: that is the resource limit's, not the range's.
    const names = (config, key) => {
      try {
        validateConfig(config);
        return false;
      } catch (e) {
        return (e.errors ?? []).some((x) => x.parameter === key && !x.message.includes('the analysis would need'));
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
          bad.push(`${p.key} = ${v}: the schema's range ${p.valid} says ${refused ? 'invalid' : 'valid'}`);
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
  // The worker's warm-up (worker.js) runs as the page opens; a user reads the form first.
  await page.waitForFunction(() => window.bemromPage.warmUpMs !== undefined, null, { timeout: 60000 });
  const warmUpMs = await page.evaluate(() => window.bemromPage.warmUpMs);
  assert.ok(warmUpMs !== null, 'the warm-up ran');
  const [defaultMs] = await timedClick('#run', DONE);
  const uf = Number(await page.getAttribute('#uf', 'data-value'));
  // The worker's stages of that run, for the record: "mesh 1 influence 40 …" (ms).
  const firstStages = await page.evaluate(() => window.bemromPage.last.analysis.timings.map(([s, ms]) => `${s} ${Math.round(ms)}`).join(' '));
  log(`U_F = ${uf} (${defaultMs} ms click to graph after the ${warmUpMs.toFixed(0)} ms warm-up, auto mesh; the worker's ${firstStages} ms); shown as`, await page.textContent('#uf'),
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
  await checkGraphs(page, 'default case', 1);

  mkdirSync(shotDir, { recursive: true });
  await page.screenshot({ path: join(shotDir, 'screenshot.png'), fullPage: false });
  log('screenshot saved to', join(shotDir, 'screenshot.png'));

  // The mode view (www/modeview.js): clicking the flutter point selects its root (the
  // worker's kept model answers, no rebuild); the mesh view animates it (two pictures
  // 200 ms apart differ), with the colour bar of ΔC_p and the phase of twist relative
  // to plunge, the same as the native `bemrom mode`; the root is ringed on the graphs; a
  // legend entry selects its in-vacuo mode; the free response draws, decays below U_F
  // and grows above it.
  {
    const nativeMode = JSON.parse(execFileSync(bin, ['mode', '--format', 'json'], { encoding: 'utf8' }));
    const [fx, fy, fbranch, fspeed, rx] = await page.evaluate(async () => {
      const { lastPlotsFigure } = await import('../pkg/bemrom.js');
      const f = lastPlotsFigure().frames.find((g) => g.graph === 'damping');
      const p = window.bemromPage.last.analysis.flutter;
      const x = (u) => f.rect[0] + ((u - f.x[0]) / (f.x[1] - f.x[0])) * f.rect[2];
      return [x(p.speed), f.rect[1] + ((f.y[1] - 0) / (f.y[1] - f.y[0])) * f.rect[3], p.branch, p.speed,
        x(p.rom_speed ?? p.speed)];
    });
    // First another root (a legend entry: in-vacuo mode 1), then the flutter point.
    const legend = await page.evaluate(async () => {
      const { lastPlotsFigure } = await import('../pkg/bemrom.js');
      const t = lastPlotsFigure().items.find((it) => it.kind === 'text' && it.data.spans.map((s) => s.text).join('').startsWith('branch 1'));
      return [t.data.x + 10, t.data.y];
    });
    const box = await page.locator('#plots').boundingBox();
    await page.mouse.click(box.x + legend[0], box.y + legend[1]);
    await page.waitForFunction(() => /^in-vacuo mode 1:/.test(document.getElementById('mode-info').textContent), null, { timeout: 30000 });
    const t0 = Date.now();
    await page.mouse.click(box.x + fx, box.y + fy);
    await page.waitForFunction((b) => document.getElementById('mode-info').textContent.startsWith(`branch ${b} at U = `), fbranch, { timeout: 30000 });
    log(`mode view: the flutter root in ${Date.now() - t0} ms from the click (no rebuild)`);
    const phase = Number(await page.getAttribute('#mode-phase', 'data-value'));
    // The browser's wasm against native: the eigenvector's phase to 1e-6 degrees.
    assert.ok(Math.abs(phase - nativeMode.tip.phase_deg) < 1e-6, `phase ${phase} vs native ${nativeMode.tip.phase_deg}`);
    assert.ok((await page.textContent('#mode-info')).includes(`twist leads plunge by ${phase.toFixed(0)}°`), 'the phase is shown');
    // The ring of the selected root on both graphs, at the flutter point.
    const rings = await page.evaluate(async () => {
      const { lastPlotsFigure } = await import('../pkg/bemrom.js');
      return lastPlotsFigure().items.filter((it) => it.kind === 'polyline' && it.data.stroke.colour === '#111' && it.data.points.length === 33)
        .map((it) => [0.5 * (it.data.points[0][0] + it.data.points[16][0]), it.data.points[0][1]]);
    });
    assert.equal(rings.length, 2, `the selected root ringed on both graphs: ${JSON.stringify(rings)}`);
    // The ring is on the ROM's root, neutral at its crossing (the marker is U_F's).
    assert.ok(Math.hypot(rings[0][0] - rx, rings[0][1] - fy) < 1, `the U-g ring at the ROM's crossing: ${rings[0]} vs ${[rx, fy]}`);
    // Animated: two pictures of the mesh view 200 ms apart differ.
    const a1 = await page.locator('#meshview').screenshot();
    await page.waitForTimeout(200);
    const a2 = await page.locator('#meshview').screenshot();
    assert.ok(!a1.equals(a2), 'the mode view is animated');
    // The colour bar: the ramp's top colour (viridis yellow) is on the canvas.
    const yellow = await page.evaluate(() => {
      const c = document.getElementById('meshview');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] > 225 && d[i + 1] > 200 && d[i + 2] < 90) n++;
      return n;
    });
    assert.ok(yellow > 20, `the colour bar's top is drawn (${yellow} pixels)`);
    const section = await inked('sectionview');
    assert.ok(section.n > 0.01 * section.total, `the tip section is drawn (${section.n} of ${section.total})`);
    // The free response: drawn, decaying below U_F and growing above, at the rate the
    // worker's root gives, and the picture changes as the speed moves past U_F.
    const respond = async (u) => {
      const before = await page.getAttribute('#timeview', 'data-speed');
      await page.fill('#tr-speed-value', String(u));
      await page.dispatchEvent('#tr-speed-value', 'change');
      await page.waitForFunction(([u, b]) => {
        const s = document.getElementById('timeview').dataset.speed;
        return s !== b && Math.abs(Number(s) - u) < 1e-9;
      }, [u, before], { timeout: 30000 });
      return { rate: Number(await page.getAttribute('#timeview', 'data-rate')), text: await page.textContent('#tr-info'),
        shot: await page.locator('#timeview').screenshot() };
    };
    const below = await respond(Number((0.9 * fspeed).toFixed(4)));
    const above = await respond(Number((1.1 * fspeed).toFixed(4)));
    assert.ok(below.rate < 0 && below.text.includes('decays'), `below U_F: ${below.text}`);
    assert.ok(above.rate > 0 && above.text.includes('grows'), `above U_F: ${above.text}`);
    assert.ok(!below.shot.equals(above.shot), 'the response graph changes past U_F');
    const tv = await inked('timeview');
    assert.ok(tv.n > 0.01 * tv.total, `the free response is drawn (${tv.n} of ${tv.total})`);
    await page.locator('.output').screenshot({ path: join(shotDir, 'mode.png') });
    log('mode view checked; screenshot saved to', join(shotDir, 'mode.png'));
  }

  // Live structural inputs: an arrow key on x_α re-runs at once, and the worker's kept
  // model redoes only the structure, the coupling and the sweep (the aerodynamic ROM is
  // kept); dragging across μ̃ re-runs too. The flutter speed follows, and equals the
  // native analysis of the new value.
  {
    const before = await page.evaluate(() => window.bemromPage.last.analysis.flutter.speed);
    const done = (prev) => page.waitForFunction((prev) => {
      const l = window.bemromPage.last;
      return l && l.analysis.flutter && l.analysis.flutter.speed !== prev && document.getElementById('status').dataset.state === 'done';
    }, prev, { timeout: 60000 });
    const t0 = Date.now();
    await page.focus('#f-x_alpha');
    await page.keyboard.press('ArrowUp');
    await done(before);
    const liveMs = Date.now() - t0;
    const live = await page.evaluate(() => ({ config: window.bemromPage.last.config, a: window.bemromPage.last.analysis }));
    assert.equal(live.config.x_alpha, 0.11, 'ArrowUp steps x_α from 0.1 by 0.01');
    assert.deepEqual(live.a.timings.map(([s]) => s), ['structure', 'coupling', 'sweep'], 'a structural change keeps the aerodynamics');
    const nativeLive = JSON.parse(execFileSync(bin, ['flutter', '--x-alpha', '0.11', '--format', 'json'], { encoding: 'utf8' }));
    assert.ok(Math.abs(live.a.flutter.speed - nativeLive.flutter.speed) <= 1e-4 * nativeLive.flutter.speed,
      `live U_F ${live.a.flutter.speed} vs native ${nativeLive.flutter.speed}`);
    // The step's 2-D reference follows its drawing (app.js, the run's `show` hook): the typical section
    // of x_α 0.11, as the CLI computes it (the same p-k iteration; 1e-9 for libm's last bits).
    const native2d = JSON.parse(execFileSync(bin, ['typical-section', '--x-alpha', '0.11', '--format', 'json'], { encoding: 'utf8' }));
    await page.waitForFunction((u) => {
      const s = window.bemromPage.last.section;
      return s && s.flutter && Math.abs(s.flutter.speed - u) <= 1e-9 * u;
    }, native2d.flutter.speed, { timeout: 5000 });
    log(`live input: x_α 0.1 → 0.11 re-ran in ${liveMs} ms (key to result; stages ${live.a.timings.map(([s, ms]) => `${s} ${ms.toFixed(0)}`).join(', ')}); U_F ${before} → ${live.a.flutter.speed}`);
    // A drag is many such steps: eight more (down and up in turn), each awaited. The
    // first call of new code in a tab runs in V8's baseline tier, so the steps after it
    // are what a drag feels; their medians are reported (not asserted).
    {
      const steps = [];
      let prev = live.a.flutter.speed;
      let crossing = live.a.flutter.rom_speed ?? prev;
      for (let k = 0; k < 8; k++) {
        const s0 = Date.now();
        await page.keyboard.press(k % 2 === 0 ? 'ArrowDown' : 'ArrowUp');
        await done(prev);
        const r = await page.evaluate(() => ({ run: window.bemromPage.lastRun, a: window.bemromPage.last.analysis }));
        prev = r.a.flutter.speed;
        crossing = r.a.flutter.rom_speed ?? prev;
        steps.push({ key: Date.now() - s0, ...r.run, stages: Object.fromEntries(r.a.timings) });
      }
      const med = (f) => { const v = steps.map(f).sort((x, y) => x - y); return v[v.length >> 1]; };
      log(`live input, 8 steps (medians, ms): key to result ${med((s) => s.key)}; in the page: reply ${med((s) => s.arrived).toFixed(0)}, drawn ${med((s) => s.drawn).toFixed(0)}; worker ${med((s) => s.worker).toFixed(0)} of which analysis ${med((s) => s.analysis).toFixed(0)} (structure ${med((s) => s.stages.structure).toFixed(1)}, coupling ${med((s) => s.stages.coupling).toFixed(1)}, sweep ${med((s) => s.stages.sweep).toFixed(1)})`);
      // The mode view follows once the input is still (modeview.js SETTLE_MS): the root
      // it shows is the last step's flutter root, at the ROM's crossing where it is
      // neutral, and its free response just above it.
      const settled = await page.waitForFunction((uf) => {
        const s = document.getElementById('mode-info').textContent;
        const at = Number(document.getElementById('timeview').dataset.speed);
        return s.includes(`U = ${uf.toFixed(3)}`) && at === Number(Math.min(5, 1.04 * uf).toFixed(3)) ? s : null;
      }, crossing, { timeout: 10000 }).then((h) => h.jsonValue());
      log(`mode view followed the live input: ${settled.slice(0, 60)}…`);
    }
    // Dragging across μ̃ (20 → 24: a step of 1 every 4 px).
    const box = await page.locator('#f-mass_ratio').boundingBox();
    const y = box.y + box.height / 2;
    await page.mouse.move(box.x + 10, y);
    await page.mouse.down();
    for (let dx = 2; dx <= 16; dx += 2) await page.mouse.move(box.x + 10 + dx, y);
    await page.mouse.up();
    await page.waitForFunction(() => document.getElementById('f-mass_ratio').value === '24', null, { timeout: 5000 });
    await page.waitForFunction(() => window.bemromPage.last.config.mass_ratio === 24 && document.getElementById('status').dataset.state === 'done',
      null, { timeout: 60000 });
    const dragged = await page.evaluate(() => window.bemromPage.last.analysis.timings.map(([s]) => s));
    assert.deepEqual(dragged, ['structure', 'coupling', 'sweep'], 'the drag kept the aerodynamics');
    log('drag on μ̃ 20 → 24 re-ran the structure only');
    // The link follows a live input once it is still (share.js, URL_MS), not at every step.
    await page.waitForFunction(() => new URLSearchParams(location.hash.slice(1)).get('mass_ratio') === '24', null, { timeout: 5000 });
    // Live steps end without a validation of the untouched form (app.js, the run's `ended` hook): Run is back.
    assert.equal(await page.isDisabled('#run'), false, 'Run is enabled after the live steps');
    // Back to the defaults for what follows.
    await page.click('#reset');
    await page.click('#run');
    // The same arithmetic on the kept ROM as the first run: U_F to 1e-12.
    await page.waitForFunction((u) => window.bemromPage.last.config.mass_ratio === 20 &&
      Math.abs(window.bemromPage.last.analysis.flutter.speed - u) <= 1e-12 * u && document.getElementById('status').dataset.state === 'done',
    before, { timeout: 60000 });
  }

  // The CSV download (branchesCsv, the CLI's layout): a header and one row a branch and
  // speed, 4 structural modes × 50 speeds for the default.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#csv')]);
  const csvPath = join(shotDir, 'flutter.csv');
  await dl.saveAs(csvPath);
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
  // The CSV's numbers are the JSON's: row by row, branch by branch in order, each value
  // the same double exactly (both files print shortest round-trip decimals: Rust's
  // Display for the CSV, JSON.stringify for the JSON).
  const csvRows = lines.slice(1).map((l) => l.split(',').map(Number));
  const jsonRows = saved.analysis.branches.flatMap((b) => b.speed.map((u, k) => [b.mode, u, b.damping[k], b.frequency[k]]));
  assert.equal(csvRows.length, jsonRows.length, 'a CSV row for each branch and speed of the JSON');
  const unequal = csvRows.map((r, k) => [k + 2, r, jsonRows[k]]).filter(([, r, w]) => r.some((v, i) => v !== w[i]));
  assert.deepEqual(unequal.slice(0, 3), [], `CSV rows (line, CSV, JSON) that differ from the JSON: ${unequal.length}`);
  assert.ok(csvRows.every((r) => r.every(Number.isFinite)), 'every CSV value a finite number');
  log(`CSV: ${csvRows.length} rows, every value the JSON's`);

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

  // Offline once loaded: the service worker is active (its install caches the page and
  // pkg/; a file it cannot fetch fails the install, and it never becomes ready), the
  // network goes, the page reloads from it, runs the default case in its worker and
  // draws the graphs; the policy holds offline too (eval refused in the page and in the
  // worker, whose script and its header come from the cache).
  const sw = await page.evaluate(() => Promise.race([
    navigator.serviceWorker.ready.then((r) => r.active?.state ?? 'no active worker'),
    new Promise((ok) => setTimeout(() => ok('not ready 15 s after the load (did its install fail?)'), 15000)),
  ]));
  assert.equal(sw, 'activated', `the service worker: ${sw}`);
  await context.setOffline(true);
  await page.reload();
  await page.waitForSelector('#status[data-state="ready"]', { timeout: 30000 });
  assert.ok(await page.evaluate(() => navigator.serviceWorker.controller !== null), 'the service worker serves the page');
  const [offlineMs] = await timedClick('#run', DONE);
  const offlineUf = Number(await page.getAttribute('#uf', 'data-value'));
  log(`offline: reloaded from the service worker, ran in ${offlineMs} ms, U_F = ${offlineUf}`);
  assert.ok(Math.abs(offlineUf - uf) < 1e-9, `offline U_F ${offlineUf} = ${uf}`);
  await checkGraphs(page, 'offline', 1);
  await page.screenshot({ path: join(shotDir, 'offline.png') });
  const offlineProbe = await page.evaluate((url) => window.bemromPage.cspProbe(url), probeUrl);
  assertRefused('offline page', offlineProbe.page, { fetch: false });
  assertRefused('offline worker', offlineProbe.worker, { fetch: false });
  await context.setOffline(false);

  // HiDPI: on a 2× screen every canvas's backing store has twice its CSS pixels, and
  // the graphs are painted at that scale (the same figure check at devicePixelRatio 2).
  const hidpi = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  const hidpiCsp = [];
  await watchCsp(hidpi, hidpiCsp);
  const page3 = await hidpi.newPage();
  page3.on('pageerror', (e) => errors.push(`pageerror (HiDPI): ${e.message}`));
  await page3.goto(base);
  await page3.waitForSelector('#status[data-state="ready"]');
  await page3.click('#run');
  await page3.waitForSelector(DONE, { timeout: 120000 });
  // The mode view's canvases are drawn when the worker's root and response arrive.
  await page3.waitForFunction(() => document.getElementById('mode-phase') && document.getElementById('timeview').dataset.speed,
    null, { timeout: 30000 });
  // (The study view's canvas, shown once a study has run, is study.test.mjs's; the
  // gust view's, shown once it has run, gust.test.mjs's.)
  const sizes = await page3.evaluate(() => [...document.querySelectorAll('canvas:not(#studyview):not(#gust canvas)')].map((c) =>
    ({ id: c.id, backing: [c.width, c.height], css: [c.clientWidth, c.clientHeight] })));
  assert.deepEqual(sizes.map((c) => c.id), ['plots', 'meshview', 'sectionview', 'timeview'], 'the canvases');
  for (const c of sizes) {
    assert.ok(c.css[0] > 0 && c.css[1] > 0, `${c.id} is laid out`);
    assert.deepEqual(c.backing, c.css.map((v) => 2 * v), `${c.id} at devicePixelRatio 2: ${JSON.stringify(c)}`);
  }
  const mesh2 = await inked('meshview', page3);
  assert.ok(mesh2.n > 0.02 * mesh2.total, `the mesh view at devicePixelRatio 2 is blank (${mesh2.n} of ${mesh2.total})`);
  await checkGraphs(page3, 'HiDPI', 2);
  await page3.locator('.plots').screenshot({ path: join(shotDir, 'hidpi-graphs.png') });
  assert.deepEqual(hidpiCsp, [], 'no Content-Security-Policy violations at HiDPI');
  await hidpi.close();

  // The units switch, the SI form and results, and a swept tapered wing-body in SI
  // (tests/e2e/units.mjs), in this context: the checks below cover its pages too.
  await checkUnits(context, { base, bin, repo, shotDir, log });
  log('units switch checked; screenshots saved to', join(shotDir, 'si.png'), 'and si-form.png');

  // No policy violation in any page of the context from the first load on, except the
  // probes' own (an eval and a fetch of the probe's address each time).
  const probeHost = new URL(probeUrl).host;
  const probes = csp.filter((v) => (v.directive === 'script-src' && v.blocked === 'eval') ||
    (v.directive === 'connect-src' && v.blocked.includes(probeHost)));
  assert.deepEqual(csp.filter((v) => !probes.includes(v)), [], 'no Content-Security-Policy violations');
  assert.equal(probes.length, probe.page.violations.length + offlineProbe.page.violations.length,
    `the collector saw the page probes' violations, online and offline: ${JSON.stringify(probes)}`);
  assert.equal(probeHits, 0, 'no request reached the other origin');
  assert.deepEqual(external, [], 'no request left 127.0.0.1');
  // An offline reload logs failed fetches of the network-first worker; anything else counts.
  // The probes' refused fetches are logged as console errors too.
  const real = errors.filter((e) => !/ERR_INTERNET_DISCONNECTED|Failed to fetch|net::/.test(e) && !e.includes(new URL(probeUrl).host));
  assert.deepEqual(real, [], 'no page errors');
  log('all checks passed');
} catch (e) {
  failed = true;
  console.error('e2e: FAILED:', e.message);
} finally {
  await browser.close();
  server.kill();
  probeServer.close();
}
process.exit(failed ? 1 : 0);
