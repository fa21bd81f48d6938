// The units switch: Table 1 (dimensionless) or a wing in SI units. The SI form's fields
// come from siSchema() (the core's table, src/structure/si_form.rs); the core converts
// them (siConfig: the --structure file's conversion and the air's) and, for a kept
// reference, back (siForm). In SI mode the Table 1 fields the wing sets
// (siSchema().replaces: σ, a, x_α, μ̃, r_α, the beam's taper, AR, the flap's, V_D) show
// its values, read-only. (The results in SI units are results.js's.)
import { siConfig, siForm } from '../pkg/bemrom.js';
import { $ } from './dom.js';
import { fmt } from './format.js';
import { html, plain } from './markup.js';
import { control, getPath, readForm } from './form.js';
import { makeLive } from './live.js';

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
  fill(null);
  for (const r of document.querySelectorAll('input[name="units"]')) r.addEventListener('change', () => switchTo(r.value));
}

/// The SI form's texts from a form object (siForm's), or the table's defaults (null).
export function fill(form) {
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
  const form = {};
  const bad = [];
  const hinge = siControl('flap_hinge')?.value.trim() ?? '';
  const flap = hinge !== '' && Number(hinge.replace('−', '-')) !== 0;
  for (const f of SI.fields) {
    const c = siControl(f.key);
    if (f.kind === 'choice') {
      form[f.key] = c.value;
      continue;
    }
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

/// The SI form applied to the Table 1 form's `config` (siConfig): the configuration it
/// gives (null if it gives none), the SI fields that are not numbers ([key, message]) or
/// the core's error. The Table 1 fields the wing sets show its values, and the speed
/// scale its sweep.
export function convert(config) {
  applied = null;
  const si = read();
  let out = { config: null, bad: si.bad, error: null };
  if (!si.bad.length) {
    try {
      applied = siConfig(si.form, config);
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
  for (const key of SI.replaces) {
    const c = control(key);
    c.disabled = to === 'si';
    c.closest('.field').classList.toggle('derived', to === 'si');
    c.closest('.field').title = to === 'si' ? 'set by the SI wing (switch to Table 1 to edit it)' : '';
  }
  if (to !== 'si') applied = null;
}

// The texts of the fields a round trip compares: the Table 1 fields the SI wing sets and
// those its conversion reads (the planform's taper and sweep set the beam's length).
const tableTexts = () => [...SI.replaces, ...SI.reads].map((k) => control(k).value.trim());
const siTexts = () => SI.fields.map((f) => siControl(f.key).value);

/// The switch. SI → Table 1: the Table 1 fields keep the values the wing maps to, and the
/// SI texts are kept with those values and the wing's reference (its chord, ω_θ and air).
/// Table 1 → SI: if those Table 1 fields are as they were left, the kept SI texts come
/// back as they were (the round trip is exact: the same texts, the same configuration);
/// else the core's inverse (siForm) gives the wing of the Table 1 values with the kept
/// reference (or the default wing's, when nothing was kept), shown to 12 digits.
export function switchTo(to) {
  if (to === units || !SI) return;
  if (to === 'table1') {
    const si = read();
    let conv = null;
    try {
      conv = si.bad.length ? null : siConfig(si.form, readForm().config);
    } catch {
      conv = null;
    }
    if (conv) showDerived(conv.config);
    kept = { texts: siTexts(), table: conv ? tableTexts() : null, form: conv ? si.form : null, reference: conv?.reference ?? null };
    setView('table1');
  } else {
    const was = kept;
    setView('si');
    if (was?.table && was.table.every((t, i) => t === tableTexts()[i])) {
      SI.fields.forEach((f, i) => (siControl(f.key).value = was.texts[i]));
      showChosen();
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
