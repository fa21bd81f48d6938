// First load of a page in headless Chromium: the bytes transferred (response bodies as
// sent, compressed or not, plus headers; workers' requests included) and the time from
// opening the page to its first drawn graph, cold (a fresh browser profile: empty HTTP
// cache) and warm (the same page opened again in that profile). Medians over runs.
//
//   node bench/first-load.mjs path/to/bemrom root [runs] [Mbit/s]
//
// With a rate, the page's network is throttled to it (Chromium's emulation, 20 ms
// latency; the workers' own requests are not throttled, but the wasm they need is in
// the HTTP cache by then).
// `root` is the tree `bemrom serve --root` serves (www/ and pkg/). Two pages:
// * calculator (www/index.html): opened, Run clicked as soon as it is enabled (the wasm
//   loaded and the form built), until the graphs' placeholder is gone (drawn); also
//   when the form appeared and when Run was enabled;
// * embed (www/embed.html, when the tree has it): until the first <bemrom-flutter> has
//   its result drawn.
// Needs playwright-core (tests/e2e/node_modules) and /usr/bin/chromium.
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { median } from './common.mjs';

const [bin, root, runsArg] = process.argv.slice(2);
const runs = Number(runsArg ?? 5);
const mbit = process.argv[5] ? Number(process.argv[5]) : null;
const require = createRequire(new URL('../tests/e2e/package.json', import.meta.url));
const { chromium } = require('playwright-core');

const server = spawn(resolve(bin), ['serve', '--port', '0', '--root', resolve(root)], { stdio: ['ignore', 'pipe', 'inherit'] });
const base = await new Promise((ok, fail) => {
  let out = '';
  server.stdout.on('data', (d) => {
    out += d;
    const m = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
    if (m) ok(m[0]);
  });
  server.on('exit', (c) => fail(new Error(`bemrom serve exited with ${c}`)));
});

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'],
});

const pages = {
  calculator: {
    path: 'www/index.html',
    async drawn(page, t0) {
      await page.waitForSelector('#groups .field', { timeout: 60000 });
      const form = Date.now() - t0;
      await page.waitForSelector('#run:not([disabled])', { timeout: 60000 });
      const ready = Date.now() - t0;
      await page.click('#run');
      await page.waitForSelector('#plots-empty[hidden]', { state: 'attached', timeout: 60000 });
      return { form, ready };
    },
  },
  embed: {
    path: 'www/embed.html',
    async drawn(page) {
      await page.waitForFunction(() => [...document.querySelectorAll('bemrom-flutter')].some((e) => e.state === 'done'), null, { timeout: 60000 });
    },
  },
};

/** One opening of `spec` in `context`: bytes and milliseconds to the first graph. */
async function open(context, spec) {
  const page = await context.newPage();
  if (mbit) {
    const cdp = await context.newCDPSession(page);
    await cdp.send('Network.enable');
    await cdp.send('Network.emulateNetworkConditions',
      { offline: false, latency: 20, downloadThroughput: (mbit * 1e6) / 8, uploadThroughput: (mbit * 1e6) / 8 });
  }
  let bytes = 0;
  const counted = [];
  const onDone = async (r) => {
    const s = await r.sizes().catch(() => null);
    if (s) {
      bytes += s.responseBodySize + s.responseHeadersSize;
      counted.push(r.url());
    }
  };
  context.on('requestfinished', onDone);
  const t0 = Date.now();
  await page.goto(base + spec.path);
  const marks = (await spec.drawn(page, t0)) ?? {};
  const ms = Date.now() - t0;
  await page.waitForTimeout(300); // the last sizes
  context.off('requestfinished', onDone);
  await page.close();
  return { bytes, ms, ...marks, requests: counted.length };
}

for (const [name, spec] of Object.entries(pages)) {
  if (!existsSync(join(root, spec.path))) continue;
  const cold = [];
  const warm = [];
  for (let i = 0; i < runs; i++) {
    // No service worker: it would answer the warm load from its own cache.
    const context = await browser.newContext({ serviceWorkers: 'block' });
    cold.push(await open(context, spec));
    warm.push(await open(context, spec));
    await context.close();
  }
  const show = (xs) => `${(median(xs.map((x) => x.bytes)) / 1000).toFixed(0)} kB in ${median(xs.map((x) => x.requests))} requests, ` +
    `${median(xs.map((x) => x.ms)).toFixed(0)} ms (min ${Math.min(...xs.map((x) => x.ms))})` +
    (xs[0].ready != null ? ` (the form at ${median(xs.map((x) => x.form)).toFixed(0)} ms, Run enabled at ${median(xs.map((x) => x.ready)).toFixed(0)} ms)` : '');
  console.log(`${name}${mbit ? ` at ${mbit} Mbit/s` : ''}: cold ${show(cold)}; warm ${show(warm)} — medians of ${runs}`);
}
await browser.close();
server.kill();
