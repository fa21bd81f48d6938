// Completes the package.json wasm-pack wrote in pkg/ (name, version, description and
// license from Cargo.toml) with what a registry and a bundler need: the entry points
// (`exports`), the files, the types, which modules have side effects (element.js
// defines the element), keywords. Run by scripts/build-pkg.sh; deterministic.
import { readFileSync, writeFileSync } from 'node:fs';

const path = process.argv[2];
const p = JSON.parse(readFileSync(path, 'utf8'));
const out = {
  name: p.name,
  version: p.version,
  description: p.description,
  license: p.license,
  keywords: ['flutter', 'aeroelasticity', 'panel-method', 'boundary-element', 'reduced-order-model',
    'wasm', 'webassembly', 'web-component', 'custom-element'],
  type: 'module',
  main: './bemrom.js',
  module: './bemrom.js',
  types: './bemrom.d.ts',
  exports: {
    '.': { types: './bemrom.d.ts', default: './bemrom.js' },
    './element.js': { types: './element.d.ts', default: './element.js' },
    './element-worker.js': './element-worker.js',
    './bemrom_bg.wasm': './bemrom_bg.wasm',
    './schema.json': './schema.json',
    './package.json': './package.json',
  },
  files: ['bemrom.js', 'bemrom.d.ts', 'bemrom_bg.wasm', 'bemrom_bg.wasm.d.ts', 'element.js', 'element.d.ts',
    'element-worker.js', 'plain-error.js', 'schema.json', 'README.md'],
  sideEffects: ['./element.js'],
  engines: { node: '>=18' },
};
writeFileSync(path, `${JSON.stringify(out, null, 2)}\n`);
