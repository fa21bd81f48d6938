// Offline copy of the page and the wasm package. Network first, so that a rebuilt
// pkg/ or an edited page is seen at once while the server runs; the cache answers
// only when the network does not (offline, server stopped).
const CACHE = 'bemrom-v10';
// The page's modules (every one app.js imports, directly or not), its worker and pkg/.
const MODULES = ['app.js', 'csp-probe.js', 'dom.js', 'estimate.js', 'form.js', 'format.js', 'gustview.js', 'live.js',
  'marks.js', 'markup.js', 'meshview.js', 'modeview.js', 'pool.js', 'progress.js', 'results.js', 'runner.js',
  'share.js', 'studyview.js', 'tables.js', 'units.js', 'worker.js'];
const FILES = ['./', './index.html', './style.css', ...MODULES.map((m) => `./${m}`),
  '../pkg/bemrom.js', '../pkg/bemrom_bg.wasm', '../pkg/plain-error.js', '../pkg/schema.json'];

self.addEventListener('install', (e) => {
  e.waitUntil(caches.open(CACHE).then((c) => c.addAll(FILES)).then(() => self.skipWaiting()));
});

self.addEventListener('activate', (e) => {
  e.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('fetch', (e) => {
  const url = new URL(e.request.url);
  if (e.request.method !== 'GET' || url.origin !== location.origin) return;
  e.respondWith(
    fetch(e.request)
      .then((r) => {
        if (r.ok) {
          const copy = r.clone();
          caches.open(CACHE).then((c) => c.put(e.request, copy));
        }
        return r;
      })
      // ignoreSearch: the shared links carry the inputs in the hash, but be lenient.
      .catch(() => caches.match(e.request, { ignoreSearch: true }).then((r) => r ?? Response.error())),
  );
});
