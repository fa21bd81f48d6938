// The units switch: Table 1 (dimensionless) or a wing in SI units. The SI form's fields
// come from siSchema() (the core's table, src/structure/si_form.rs); the core converts
// them (siConfig: the --structure file's conversion and the air's) and, for a kept
// reference, back (siForm). In SI mode the Table 1 fields the wing sets
// (siSchema().replaces: σ, a, x_α, μ̃, r_α, the beam's taper, AR, the flap's, V_D) show
// its values, read-only. The SI form's tables (siSchema().tables: the beam's sections and
// the point masses in SI) are tables.js's grids, shown in SI mode in place of Table 1's;
// with a beam table its row 0 is the root section, shown in the root's fields, read-only,
// and the tip's values are not used. (The results in SI units are results.js's.)
import { siConfig, siForm } from '../pkg/bemrom.js';
import { $ } from './dom.js';
import { fmt } from './format.js';
import { html, plain } from './markup.js';
import { control, getPath, readForm } from './form.js';
import { makeLive } from './live.js';
import * as tables from './tables.js';

let SI = null; // siSchema()
let units = 'table1'; // the units shown: 'table1' or 'si'
let kept = null; // what the last switch to Table 1 kept: { texts, table, form, reference }
let applied = null; // the last siConfig result of the form
let changed = () => {};

/// The units shown.
export const current = () => units;
/// The last siConfig result of the SI form (null in Table 1 mode).
export const siApplied = () => applied;
/// The SI form's table (null until init).
export const table = () => SI;
/// An SI field by its key or by its control's name (si.<key>).
export const fieldOf = (key) => SI?.fields.find((f) => f.key === key || `si.${f.key}` === key);
/// Whether the SI wing sets the Table 1 field `key`.
export const replaces = (key) => Boolean(SI?.replaces.includes(key));
export const siControl = (key) => document.querySelector(`.field[data-si-key="${key}"] :is(input, select)`);

// The SI beam table's key (structure.beam_table), and the root's fields its row 0 gives,
// each with its column and the factor from the column's unit to the field's (the c.g.: a
// fraction of the chord in the table, % in the form).
const BEAM = 'structure.beam_table';
const ROOT = { ei: ['ei', 1], gj: ['gj', 1], mass: ['mass', 1], inertia: ['inertia', 1], centre_of_gravity: ['centre_of_gravity', 100] };
const TIPS = ['ei_tip', 'gj_tip', 'mass_tip', 'inertia_tip'];
/// Whether the SI form has a beam table (rows in its grid): its row 0 is then the root.
export const hasBeamTable = () => tables.texts(BEAM).length > 0;
/// The SI root field `key` (ei … centre_of_gravity) as its beam table's cell of row 0
/// (structure.beam_table.0.ei), or null.
export const rootCell = (key) => (ROOT[key] ? `${BEAM}.0.${ROOT[key][0]}` : null);

/// Builds the SI form from `si` (siSchema()): one fieldset a group, a row a field, as
/// the Table 1 form's; `onSwitch()` follows a switch of the units (the page validates
/// and updates its link).
export function init(si, onSwitch) {
  SI = si;
  changed = onSwitch;
  const box = $('si-groups');
  for (const group of SI.groups) {
    const fs = document.createElement('fieldset');
    fs.className = 'group';
    const legend = document.createElement('legend');
    legend.textContent = group;
    fs.append(legend);
    for (const f of SI.fields.filter((q) => q.group === group)) {
      const row = document.createElement('div');
      row.className = 'field';
      row.dataset.siKey = f.key;
      row.dataset.kind = f.kind;
      if (f.when) row.dataset.when = f.when.join('=');
      const id = `si-${f.key}`;
      const label = document.createElement('label');
      label.className = 'sym';
      label.htmlFor = id;
      label.innerHTML = html(f.symbol);
      const what = document.createElement('span');
      what.className = 'what';
      what.innerHTML = html(f.meaning);
      const range = document.createElement('span');
      range.className = 'range';
      if (f.kind === 'choice') range.textContent = f.note;
      else range.innerHTML = `valid ${html(f.valid)}${f.note ? `; ${html(f.note)}` : ''}`;
      what.append(range);
      let c;
      if (f.kind === 'choice') {
        c = document.createElement('select');
        for (const o of f.choices) c.append(new Option(o.label, o.value));
      } else {
        c = document.createElement('input');
        c.type = 'text';
        c.inputMode = 'decimal';
        c.spellcheck = false;
        if (f.kind === 'optional' && !f.when) c.placeholder = f.key.endsWith('_tip') ? 'root' : 'none';
      }
      c.id = id;
      c.name = `si.${f.key}`;
      row.append(label, what, c);
      if (f.kind !== 'choice') {
        const unit = document.createElement('span');
        unit.className = 'unit';
        unit.innerHTML = html(f.unit);
        row.append(unit);
        if (f.rebuilds === 'structure') makeLive(c, false);
      }
      fs.append(row);
    }
    box.append(fs);
  }
  const scale = document.createElement('div');
  scale.className = 'si-scale';
  scale.id = 'si-scale';
  box.lastElementChild.append(scale);
  // What a beam table does to the root's and the tip's fields (shown with one).
  const root = siControl('ei').closest('fieldset');
  const note = document.createElement('div');
  note.className = 'si-table-note';
  note.id = 'si-table-note';
  note.hidden = true;
  note.textContent = 'The beam table (Spanwise tables, under the SI form) sets the sections: its row 0 is the root, ' +
    'shown here (edit it in the table; x_cg there as a fraction of the chord), and the tip values are not used.';
  root.querySelector('legend').after(note);
  tables.build(SI.tables ?? [], 'si');
  fill(null);
  for (const r of document.querySelectorAll('input[name="units"]')) r.addEventListener('change', () => switchTo(r.value));
}

/// The SI form's texts and tables from a form object (siForm's), or the table's defaults
/// and no rows (null).
export function fill(form) {
  tables.fill(form ?? {}, 'si', 12);
  for (const f of SI.fields) {
    const c = siControl(f.key);
    if (f.kind === 'choice') c.value = form?.[f.key] ?? f.choices[0].value;
    else {
      const v = form ? form[f.key] : f.default;
      // 12 digits: a value computed back from Table 1 reads as it was typed.
      c.value = v == null || !Number.isFinite(v) ? '' : String(Number(v.toPrecision(12)));
    }
  }
  showChosen();
  showRoot();
}

/// With a beam table, the root's fields show its row 0 (a cell that is a number),
/// read-only, and the tip's are not used (read-only, their texts kept for when the
/// table is cleared); a note says so. Without one they are the form's own.
export function showRoot() {
  const rows = tables.texts(BEAM);
  const on = rows.length > 0;
  const cols = tables.list('si').find((t) => t.key === BEAM).columns.map((c) => c.name);
  for (const [key, [col, factor]] of Object.entries(ROOT)) {
    const c = siControl(key);
    const text = on ? rows[0][cols.indexOf(col)].replace('−', '-') : '';
    if (on && text !== '' && Number.isFinite(Number(text))) c.value = String(Number((Number(text) * factor).toPrecision(12)));
    readOnly(c, on, 'the beam table\'s row 0 (the root): edit it in the table');
  }
  for (const key of TIPS) {
    readOnly(siControl(key), on, 'not used with a beam table: the table sets the sections');
    siControl(key).placeholder = on ? 'table' : 'root';
  }
  $('si-table-note').hidden = !on;
}

// A field of the SI form read-only (and why) or not.
function readOnly(c, on, why) {
  const row = c.closest('.field');
  c.disabled = on;
  row.classList.toggle('derived', on);
  row.title = on ? why : '';
}

/// Only the chosen fields of a choice (the air's altitude or density, the flap spring's
/// frequency or stiffness).
export function showChosen() {
  for (const row of document.querySelectorAll('#si-groups .field[data-when]')) {
    const [key, value] = row.dataset.when.split('=');
    row.hidden = siControl(key).value !== value;
  }
}

// The SI form as siConfig takes it, or the fields that are not numbers. An empty optional
// field is left out (the tip's values: the root's; the flap's hinge: no flap; V_D: none);
// the other field of a choice is sent only when it is a number, and so is a flap's field
// without a flap.
function read() {
  showRoot();
  const form = {};
  const bad = [];
  const table = tables.read('si');
  form.beam_table = table.config.beam_table ?? null;
  form.point_masses = table.config.point_masses ?? null;
  bad.push(...table.bad);
  const hinge = siControl('flap_hinge')?.value.trim() ?? '';
  const flap = hinge !== '' && Number(hinge.replace('−', '-')) !== 0;
  for (const f of SI.fields) {
    const c = siControl(f.key);
    if (f.kind === 'choice') {
      form[f.key] = c.value;
      continue;
    }
    // Beside a beam table the tip's values are not used.
    if (form.beam_table && TIPS.includes(f.key)) continue;
    const text = c.value.trim();
    const v = Number(text.replace('−', '-'));
    const shown = !c.closest('.field').hidden;
    const used = shown && (flap || !f.with_flap);
    if (text === '' && (f.kind === 'optional' || !used) && !(f.when && used)) continue;
    if (text === '' || !Number.isFinite(v)) {
      if (used) bad.push([f.key, `enter a number (valid ${plain(f.valid)} ${plain(f.unit)})`]);
    } else form[f.key] = v;
  }
  return { form, bad };
}

// The Table 1 configuration the SI form applies to: its own tables left out (in SI mode
// the SI grids are the tables; none there is none).
const planform = (config) => {
  const { beam_table: _b, point_masses: _p, ...rest } = config;
  return rest;
};

/// The SI form applied to the Table 1 form's `config` (siConfig): the configuration it
/// gives (null if it gives none), the SI fields and tables' cells that are not numbers
/// ([key, message]: an SI field's key, a cell's structure.beam_table.N.column) or the
/// core's error. The Table 1 fields the wing sets show its values, and the speed scale
/// its sweep.
export function convert(config) {
  applied = null;
  const si = read();
  let out = { config: null, bad: si.bad, error: null };
  if (!si.bad.length) {
    try {
      applied = siConfig(si.form, planform(config));
      showDerived(applied.config);
      out = { config: applied.config, bad: [], error: null };
    } catch (e) {
      out = { config: null, bad: [], error: e };
    }
  }
  showScale();
  return out;
}

// The Table 1 fields the SI wing sets, with its values (full precision: Table 1 then
// runs the same configuration, bit for bit).
function showDerived(config) {
  for (const key of SI.replaces) control(key).value = String(getPath(config, key));
}

// The speed scale bω_θ under the SI form: the sweep's speeds are in it.
function showScale() {
  const box = $('si-scale');
  if (!box) return;
  const a = applied;
  const sp = a?.config.speeds;
  box.textContent = a
    ? `speed scale bω_θ = ${fmt(a.speed_scale, 3)} m/s: the sweep's U = ${sp.min} … ${sp.max} bω_θ (Speeds) ` +
      `is ${fmt(a.speeds_tas[0], 1)} … ${fmt(a.speeds_tas[1], 1)} m/s TAS`
    : '';
}

/// The form in `to` units: the SI groups shown or not, the Table 1 fields the wing sets
/// read-only in SI mode.
export function setView(to) {
  units = to;
  for (const r of document.querySelectorAll('input[name="units"]')) r.checked = r.value === to;
  $('si-groups').hidden = to !== 'si';
  $('inputs').dataset.units = to;
  // The tables of the units shown, under their form: the SI ones beside the SI wing.
  tables.show(to);
  $(to === 'si' ? 'si-groups' : 'groups').after($('tables'));
  for (const key of SI.replaces) {
    const c = control(key);
    c.disabled = to === 'si';
    c.closest('.field').classList.toggle('derived', to === 'si');
    c.closest('.field').title = to === 'si' ? 'set by the SI wing (switch to Table 1 to edit it)' : '';
  }
  if (to !== 'si') applied = null;
}

// The texts of the fields a round trip compares: the Table 1 fields the SI wing sets and
// those its conversion reads (the planform's taper and sweep set the beam's length), and
// the Table 1 tables' cells.
const gridTexts = (set) => JSON.stringify(tables.list(set).map((t) => tables.texts(t.key)));
const tableTexts = () => [...[...SI.replaces, ...SI.reads].map((k) => control(k).value.trim()), gridTexts('table1')];
const siTexts = () => SI.fields.map((f) => siControl(f.key).value);

/// The switch. SI → Table 1: the Table 1 fields keep the values the wing maps to (its
/// tables the SI tables' ratios, to 12 digits), and the SI texts and tables are kept with
/// those values and the wing's reference (its chord, ω_θ and air).
/// Table 1 → SI: if those Table 1 fields are as they were left, the kept SI texts come
/// back as they were (the round trip is exact: the same texts, the same configuration);
/// else the core's inverse (siForm) gives the wing of the Table 1 values with the kept
/// reference (or the default wing's, when nothing was kept), shown to 12 digits, its
/// tables too (siForm's, in SI).
export function switchTo(to) {
  if (to === units || !SI) return;
  if (to === 'table1') {
    const si = read();
    let conv = null;
    try {
      conv = si.bad.length ? null : siConfig(si.form, planform(readForm().config));
    } catch {
      conv = null;
    }
    if (conv) {
      showDerived(conv.config);
      // The tables' ratios to 12 digits, as the SI form shows the inverse's: the way
      // back (siForm) gives the SI texts again, and U_F moves by ~1e-12.
      tables.fill(conv.config, 'table1', 12);
    }
    kept = {
      texts: siTexts(), grids: tables.list('si').map((t) => tables.texts(t.key)),
      table: conv ? tableTexts() : null, form: conv ? si.form : null, reference: conv?.reference ?? null,
    };
    setView('table1');
  } else {
    const was = kept;
    setView('si');
    if (was?.table && was.table.every((t, i) => t === tableTexts()[i])) {
      SI.fields.forEach((f, i) => (siControl(f.key).value = was.texts[i]));
      tables.fill(Object.fromEntries(tables.list('si').map((t, i) => [t.key.split('.').pop(),
        was.grids[i].map((cells) => Object.fromEntries(t.columns.map((c, j) => [c.name, cells[j]])))])), 'si');
      showChosen();
      showRoot();
    } else {
      const { config, bad } = readForm();
      let base = was?.form ? was : null;
      try {
        if (!base) {
          fill(null);
          const form = read().form;
          base = { form, reference: siConfig(form, config).reference };
        }
        if (bad.length === 0) fill(siForm(config, base.form, base.reference));
      } catch {
        // An invalid Table 1 form: the SI form keeps its texts and shows its own errors.
      }
    }
  }
  changed();
}
