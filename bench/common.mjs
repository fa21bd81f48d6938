// What the benchmarks share: the median, and a build of the wasm module loaded in an
// instance of its own (the glue pkg/bemrom.js copied beside it, so that two builds run
// side by side in one process, A/B).
import { readFileSync, mkdtempSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

/// The median of the numbers `xs` (the mean of the middle two for an even count).
export const median = (xs) => {
  const s = [...xs].sort((x, y) => x - y);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
};

/// The module pkg/bemrom.js instantiated with the wasm file `wasm` (a path), as a module
/// of its own.
export const loadBuild = async (wasm) => {
  const glue = new URL('../pkg/bemrom.js', import.meta.url);
  const dir = mkdtempSync(join(tmpdir(), 'bemrom-ab-'));
  copyFileSync(glue, join(dir, 'bemrom.js'));
  const m = await import(pathToFileURL(join(dir, 'bemrom.js')).href);
  m.initSync({ module: readFileSync(wasm) });
  return m;
};
