// The mesh view: the panel mesh of the form's configuration (meshPanels), drawn by the
// wasm module (drawMesh) unless the mode view shows a root's motion on it, and its
// caption (the core's, with meshPanels). The mesh depends only on the fields whose change rebuilds the aerodynamics
// (configSchema's `rebuilds`): a structural change, live or not, keeps the mesh and its
// drawing.
import { drawMesh, meshPanels } from '../pkg/bemrom.js';
import { $ } from './dom.js';
import { getPath, params, showCounts } from './form.js';
import * as modeView from './modeview.js';

let mesh = null; // meshPanels of the configuration shown, or null
let key = null;

const keyOf = (config) => JSON.stringify(params().filter((p) => p.rebuilds === 'aerodynamics').map((p) => getPath(config, p.key)));

/// The mesh shown (meshPanels), or null.
export const current = () => mesh;

/// The mesh of `config` (validated), unless it is the one shown.
export function update(config) {
  const k = keyOf(config);
  if (mesh && k === key) return;
  key = k;
  try {
    mesh = meshPanels(config);
    if (!modeView.draw()) drawMesh($('meshview'), mesh);
    // Auto or a preset: the count fields show the mesh's counts.
    if (typeof config.mesh !== 'object') showCounts([mesh.chordwise, mesh.spanwise]);
    $('mesh-caption').textContent = mesh.caption;
  } catch (e) {
    clear(`No mesh view: ${e.message}`);
  }
}

/// The mesh shown drawn again (when the mode view gives the canvas back).
export function redraw() {
  if (mesh) drawMesh($('meshview'), mesh);
}

/// No mesh: the view cleared and `caption` under it.
export function clear(caption) {
  mesh = null;
  const c = $('meshview');
  c.getContext('2d').clearRect(0, 0, c.width, c.height);
  $('mesh-caption').textContent = caption;
}
