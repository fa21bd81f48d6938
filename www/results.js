// The results of the last run: the U-g and U-ω graphs (drawPlots, with the 2-D
// reference, the wing alone and the mode view's selected root as overlays), the results
// table (U_F, ω_F, k_F, the branch, U_D, the references, the flutter margin, the
// in-vacuo frequencies, the mesh, the timings; in SI units too for a wing in SI), and
// what the page offers to download of them: the CSV of the branches, the JSON of the
// run and the state space at a chosen speed (from the analysis worker's model).
import { branchesCsv, defaultConfig, drawPlots, marginText, siResults, typicalSection } from '../pkg/bemrom.js';
import { $, download } from './dom.js';
import { fmt } from './format.js';
import * as modeView from './modeview.js';
import { ANALYSIS, post } from './pool.js';

let last = null; // { config, reference, analysis, wing, section, sectionError, si }

/// The results shown, or null.
export const current = () => last;

/// Shows `result` from now on ({ config, reference, analysis, wing, section,
/// sectionError }); nothing is drawn yet.
export function set(result) {
  last = result;
}

/// The 2-D reference of a configuration (the typical section by Theodorsen, p-k):
/// microseconds a speed, so it is always computed, on the page (the worker runs the 3-D
/// analysis). A failure must not hide the 3-D result: it is kept beside it.
export function sectionOf(config) {
  try {
    return { section: typicalSection(config, 'theodorsen'), sectionError: null };
  } catch (e) {
    return { section: null, sectionError: { message: String(e?.message ?? e) } };
  }
}

/// The page's share of the warm-up: the first drawPlots of a page and its first 2-D
/// reference are many times slower than the later ones (the drawing code compiled, the
/// canvas's text set up; docs/performance.md, "The page's warm-up"). The worker's warm-up
/// result is drawn once on a detached canvas of the graphs' size with the default 2-D
/// reference, so that the first run's graphs and reference take the later runs' time.
export function warmDraw(analysis) {
  if (!analysis) return;
  const plots = $('plots');
  const c = document.createElement('canvas');
  c.width = plots.clientWidth || 800;
  c.height = plots.clientHeight || 400;
  try {
    drawPlots(c, analysis, { section: sectionOf(defaultConfig()).section });
  } catch {
    // Speed only: the first run draws (and reports) for itself.
  }
}

function overlays() {
  return {
    section: $('ov-section').checked ? last.section : null,
    wingAlone: $('ov-wing').checked ? last.wing : null,
    openLoop: $('ov-open').checked ? (last.analysis.open_loop ?? null) : null,
    selected: modeView.selected(),
    // A wing in SI units: the speed axis in m/s TAS.
    reference: last.reference ?? null,
  };
}

/// The graphs. The mesh view and the free response are the mode view's: it draws them
/// when its root and response for a new result arrive (modeview.js), and the plain mesh
/// is drawn when the mesh changes (meshview.js), so a result redraws neither.
export function redraw() {
  if (last) drawPlots($('plots'), last.analysis, overlays());
}

/// The results in the panel, and the graphs unless `graphs` is false (drawn already).
export function show(graphs = true) {
  const { analysis: r, section, wing } = last;
  const f = r.flutter;
  $('uf').textContent = f ? fmt(f.speed) : `none up to ${last.config.speeds.max}`;
  $('uf').dataset.value = f ? String(f.speed) : '';
  $('wf').textContent = f ? fmt(f.frequency) : '–';
  $('kf').textContent = f ? fmt(f.reduced_frequency) : '–';
  // Branches are numbered by the in-vacuo mode they start from (1 = the lowest).
  $('branch').innerHTML = f
    ? `from in-vacuo mode ${f.branch} (ω<sub>${f.branch}</sub> = ${fmt(r.frequencies[f.branch - 1], 3)} ω<sub>θ</sub>)`
    : '–';
  $('row-rom').hidden = f?.rom_speed == null;
  $('urom').textContent = f?.rom_speed == null ? '–' : fmt(f.rom_speed);
  $('ud').textContent = r.divergence == null ? 'none' : fmt(r.divergence);
  showFlap(r);
  $('uf2d').textContent = section?.flutter ? fmt(section.flutter.speed) : section ? 'none' : last.sectionError?.message ?? '–';
  $('row-wing').hidden = !wing;
  $('ufwing').textContent = wing?.flutter ? fmt(wing.flutter.speed) : 'none';
  $('freqs').textContent = r.frequencies.map((w) => fmt(w)).join(', ');
  // Which mode a store has changed: each mode's share of the mass and of the inertia.
  $('shares').textContent = (r.mass_shares ?? []).map((s) => `${fmt(100 * s.plunge, 1)}/${fmt(100 * s.pitch, 1)}`).join(', ');
  const m = r.mesh;
  $('mesh').textContent = `${m.body} surface + ${m.wake} wake panels (${m.chordwise} × ${m.spanwise} a surface), ${r.aero_states} aerodynamic states`;
  const total = r.timings.reduce((s, [, ms]) => s + ms, 0);
  $('timings').textContent = `${r.timings.map(([k, ms]) => `${k} ${ms.toFixed(0)}`).join(' · ')}; total ${total.toFixed(0)}`;
  showMargin(r);
  showSi(r);
  showStateSpace(r);
  $('plots-empty').hidden = true;
  $('csv').disabled = false;
  $('json').disabled = false;
  if (graphs) redraw();
}

// A free flap: its steady derivatives, its branch and how well it reaches the branches;
// with a feedback law the open loop's flutter point (the rest is the closed loop's).
function showFlap(r) {
  const o = r.open_loop;
  $('row-open').hidden = !o;
  if (o) {
    const f = o.flutter;
    $('open').innerHTML = `${f ? `U<sub>F</sub> = ${fmt(f.speed)}, branch ${f.branch}` : 'no flutter in the sweep'}; U<sub>D</sub> = ${o.divergence == null ? 'none' : fmt(o.divergence)} <span class="unit">bω<sub>θ</sub></span>`;
  }
  const flap = r.flap;
  $('row-flap').hidden = !flap;
  if (!flap) return;
  const d = flap.derivatives;
  const reach = flap.reach.map((x, i) => `${i + 1}: ${fmt(x, 2)}`).join(', ');
  $('flap').innerHTML = `dC<sub>L</sub>/dβ = ${fmt(d.lift)}, dC<sub>h</sub>/dβ = ${fmt(d.hinge)} per rad; branch ${flap.branch} is the flap's` +
    (flap.reach_speed == null ? '' : `; reach into the open loop's branches at U = ${fmt(flap.reach_speed)}: ${reach}`);
}

// U_F/V_D and whether it clears 1.2 V_D (14 CFR 23.629(c)), with a design dive speed:
// the CLI's words (marginText).
function showMargin(r) {
  const m = r.margin;
  $('row-margin').hidden = !m;
  if (!m) return;
  $('margin').textContent = m.ratio == null ? '–' : fmt(m.ratio, 3);
  $('margin').dataset.clears = String(m.clears);
  $('margin-verdict').textContent = marginText(m);
}

// The results in SI units beside the dimensionless ones (siResults: the core's
// conversion of the analysis with the run's reference); data-* hold the full values.
function showSi(r) {
  const rows = document.querySelectorAll('#results tr.si');
  const ref = last.reference;
  for (const row of rows) row.hidden = !ref;
  if (!ref) return;
  const si = siResults(r, ref);
  last.si = si;
  const speed = (el, s) => {
    el.dataset.tas = s ? String(s.tas) : '';
    el.dataset.eas = s ? String(s.eas) : '';
    el.dataset.tasKnots = s ? String(s.tas_knots) : '';
    el.dataset.easKnots = s ? String(s.eas_knots) : '';
    el.textContent = s
      ? `${fmt(s.tas, 2)} m/s TAS, ${fmt(s.eas, 2)} m/s EAS; ${fmt(s.tas_knots, 1)} kn TAS, ${fmt(s.eas_knots, 1)} kn EAS` +
        (s.mach == null ? '' : `; Mach ${fmt(s.mach, 3)}`)
      : 'none';
  };
  speed($('uf-si'), si.flutter?.speed ?? null);
  $('wf-si').textContent = si.flutter ? fmt(si.flutter.frequency_hz, 3) : '–';
  $('wf-si').dataset.value = si.flutter ? String(si.flutter.frequency_hz) : '';
  speed($('ud-si'), si.divergence);
  $('row-vd-si').hidden = !si.design_dive_speed;
  if (si.design_dive_speed) {
    const [vd, req] = [si.design_dive_speed, si.required];
    $('vd-si').dataset.eas = String(vd.eas);
    $('vd-si').textContent = `V_D ${fmt(vd.eas, 2)} m/s EAS (${fmt(vd.tas, 2)} m/s TAS), 1.2 V_D ${fmt(req.eas, 2)} m/s EAS (${fmt(req.tas, 2)} m/s TAS)`;
  }
  $('freqs-si').textContent = si.frequencies_hz.map((f) => fmt(f, 3)).join(', ');
  const a = si.reference.atmosphere;
  $('air-si').textContent = `b = ${si.reference.semichord} m, ω_θ = ${fmt(si.reference.omega_theta, 3)} rad/s, ` +
    `bω_θ = ${fmt(si.speed_scale, 3)} m/s; ρ = ${fmt(si.reference.density, 5)} kg/m³` +
    (a ? ` (ISA at ${a.altitude} m: T = ${fmt(a.temperature, 2)} K, a = ${fmt(a.speed_of_sound, 2)} m/s)` : '');
}

// The speed the export is offered at: the ROM's flutter crossing (where the exported
// system is neutral, as the CLI's default), else the sweep's last speed.
function showStateSpace(r) {
  const u = r.flutter ? modeView.neutral(r.flutter) : last.config.speeds.max;
  $('ss-speed').value = String(Number(u.toPrecision(6)));
  $('ss-speed').disabled = false;
  $('ss-download').disabled = false;
  $('ss-note').textContent = '';
}

// The system of the results' configuration at the chosen speed, from the analysis
// worker's model of it (model.stateSpace: no rebuild; the worker builds one only when
// its model is of another configuration).
function downloadStateSpace() {
  const speed = Number($('ss-speed').value.replace('−', '-'));
  $('ss-note').textContent = 'computing…';
  post(ANALYSIS, { type: 'state-space', config: last.config, speed }, (data) => {
    if (data.type === 'state-space') {
      const s = data.stateSpace;
      download(`bemrom-state-space-U${speed}.json`, 'application/json', JSON.stringify(s, null, 2));
      $('ss-note').textContent = `${s.states.length} states, ${s.inputs.length} inputs, ${s.outputs.length} outputs`;
    } else {
      $('ss-note').textContent = data.type === 'lost' ? 'cancelled' : data.error.message;
    }
  });
}

// The run as JSON: its configuration, the analysis (with the estimate shown, its
// flutter.speed_error, as the CLI's --error-estimate gives it), the references and, for
// a wing in SI units, the SI results.
function downloadJson() {
  const analysis = structuredClone(last.analysis);
  const err = Number($('uf-error').dataset.value || NaN);
  if (analysis.flutter && Number.isFinite(err)) analysis.flutter.speed_error = err;
  download('bemrom-flutter.json', 'application/json',
    JSON.stringify({
      config: last.config, analysis, typical_section: last.section, wing_alone: last.wing,
      ...(last.reference ? { si: siResults(last.analysis, last.reference) } : {}),
    }, null, 2));
}

/// The panel's buttons and the overlay boxes.
export function init() {
  $('ov-section').addEventListener('change', redraw);
  $('ov-wing').addEventListener('change', redraw);
  $('ov-open').addEventListener('change', redraw);
  $('csv').addEventListener('click', () => download('bemrom-flutter.csv', 'text/csv', branchesCsv(last.analysis)));
  $('ss-download').addEventListener('click', downloadStateSpace);
  $('json').addEventListener('click', downloadJson);
}
