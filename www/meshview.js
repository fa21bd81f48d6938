// The mesh view: the panel mesh of the form's configuration (meshPanels), drawn by the
// wasm module (drawMesh) unless the mode view shows a root's motion on it, and its
// caption. The mesh depends only on the fields whose change rebuilds the aerodynamics
// (configSchema's `rebuilds`): a structural change, live or not, keeps the mesh and its
// drawing.
import { drawMesh, meshPanels } from '../pkg/bemrom.js';
import { $ } from './dom.js';
import { fmt } from './format.js';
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
    const ar = config.aspect_ratio;
    const d = config.body_diameter_ratio;
    const names = mesh.component_names;
    const counts = names
      .map((n, c) => [n, mesh.components.reduce((s, x) => s + (x === c), 0)])
      .filter(([, c]) => c > 0)
      .map(([n, c]) => `${n} ${c}`)
      .join(', ');
    // Auto or a preset: the count fields show the mesh's counts.
    if (typeof config.mesh !== 'object') showCounts([mesh.chordwise, mesh.spanwise]);
    $('mesh-caption').textContent =
      `Panel mesh: ${mesh.count} surface panels (${counts}), ${mesh.chordwise} chordwise × ${mesh.spanwise} spanwise ` +
      `a wing surface; ${d > 0 ? `wing on a fuselage of diameter ${d} c` : 'wing alone on the reflection plane y = 0'}, ` +
      `exposed semispan ${fmt(ar * 2, 2)} b (AR ${ar})${planformText(config)}; the half model, mirrored in y = 0.`;
  } catch (e) {
    clear(`No mesh view: ${e.message}`);
  }
}

/// No mesh: the view cleared and `caption` under it.
export function clear(caption) {
  mesh = null;
  const c = $('meshview');
  c.getContext('2d').clearRect(0, 0, c.width, c.height);
  $('mesh-caption').textContent = caption;
}

// ", taper λ 0.5, quarter-chord sweep Λ 30°" for a non-rectangular planform, else "".
function planformText(config) {
  const taper = config.taper_ratio ?? 1;
  const sweep = config.sweep_deg ?? 0;
  const parts = [];
  if (taper !== 1) parts.push(`taper λ ${taper}`);
  if (sweep !== 0) parts.push(`quarter-chord sweep Λ ${sweep}°`);
  return parts.length ? `, ${parts.join(', ')}` : '';
}
