// The Table 1 form: its field groups built from configSchema() (the one parameter table
// in the core), the paper's cases as buttons, a configuration written into the fields
// (fill, setField: as the CLI's --set) and read back from them (readForm: the fields
// that are not numbers at all listed, the rest left to validateConfig), and the panel
// counts of the mesh fields. The tables of rows (beam_table, point_masses) are
// tables.js's, read and filled with the fields.
import { meshPanels } from '../pkg/bemrom.js';
import { $ } from './dom.js';
import { html, plain } from './markup.js';
import { makeLive } from './live.js';
import * as tables from './tables.js';

// From configSchema(): the parameters in the order the form shows them, the fixed mesh
// presets' panel counts (shown in the count fields while a preset is selected; the auto
// mesh's come from meshPanels), and the defaults.
let schema = null;
let PARAMS = [];
let PRESETS = {};
let defaults = null;

export const params = () => PARAMS;
export const paramOf = (key) => PARAMS.find((p) => p.key === key);
export const defaultConfig = () => structuredClone(defaults);
// The custom mesh's counts (mesh.chordwise, mesh.spanwise): editing one makes the mesh
// custom; with auto or a preset they only show its counts.
export const isCount = (key) => key.startsWith('mesh.');
export const control = (key) => document.querySelector(`.field[data-key="${key}"] :is(input, select)`);

export const getPath = (obj, path) => path.split('.').reduce((o, k) => (o == null ? undefined : o[k]), obj);
const setPath = (obj, path, v) => {
  const ks = path.split('.');
  const last = ks.pop();
  ks.reduce((o, k) => (o[k] ??= {}), obj)[last] = v;
};

/// Builds the form from the schema (configSchema()) and the default configuration:
/// one fieldset a group, in the schema's order; a row a parameter: symbol, meaning with
/// what is valid (or a choice's note), the control and the unit. The structural fields
/// are live (live.js), and so are the tables' cells (tables.js).
export function build(s, d) {
  schema = s;
  PARAMS = s.params;
  PRESETS = Object.fromEntries(s.presets.map((p) => [p.name, p]));
  defaults = d;
  const groups = $('groups');
  for (const group of schema.groups) {
    const fs = document.createElement('fieldset');
    fs.className = 'group';
    const legend = document.createElement('legend');
    legend.textContent = group;
    fs.append(legend);
    for (const p of PARAMS.filter((q) => q.group === group)) {
      const row = document.createElement('div');
      row.className = 'field';
      row.dataset.key = p.key;
      row.dataset.kind = p.kind;
      if (p.with_body) row.dataset.withBody = '';
      const id = `f-${p.key.replaceAll('.', '-')}`;
      const label = document.createElement('label');
      label.className = 'sym';
      label.htmlFor = id;
      label.innerHTML = html(p.symbol);
      const what = document.createElement('span');
      what.className = 'what';
      what.innerHTML = html(p.meaning);
      const range = document.createElement('span');
      range.className = 'range';
      if (p.kind === 'choice') range.textContent = p.note;
      else range.innerHTML = `valid ${html(p.valid)}`;
      what.append(range);
      let c;
      if (p.kind === 'choice') {
        c = document.createElement('select');
        for (const o of p.choices) c.append(new Option(o.label, o.value));
      } else {
        c = document.createElement('input');
        c.type = 'text';
        c.inputMode = p.kind === 'integer' ? 'numeric' : 'decimal';
        c.spellcheck = false;
      }
      c.id = id;
      c.name = p.key;
      row.append(label, what, c);
      if (p.kind !== 'choice') {
        const unit = document.createElement('span');
        unit.className = 'unit';
        unit.innerHTML = html(p.unit);
        row.append(unit);
      }
      fs.append(row);
    }
    groups.append(fs);
  }
  for (const p of PARAMS.filter((q) => q.rebuilds === 'structure' && q.kind !== 'choice')) {
    makeLive(control(p.key), p.kind === 'integer');
  }
  tables.build(s.tables);
}

/// The paper's cases as buttons: the name as the label, the title as the tooltip. A
/// click calls `before()`, then `pick(config)` with the defaults and the case's settings.
export function buildCases(before, pick) {
  const box = document.querySelector('.cases');
  for (const c of schema.cases) {
    const b = document.createElement('button');
    b.type = 'button';
    b.dataset.case = c.name;
    b.title = c.title;
    b.textContent = c.name;
    b.addEventListener('click', () => {
      before();
      const config = defaultConfig();
      for (const [key, text] of c.settings) setField(config, key, text);
      pick(config);
    });
    box.append(b);
  }
}

/// The panel counts of a configuration's mesh: the custom ones, a preset's, or the auto
/// mesh's, which the core chooses from the wing (meshPanels builds the mesh: a few
/// milliseconds). A configuration too invalid for a mesh keeps the counts shown.
export function counts(config) {
  const m = config.mesh;
  if (typeof m === 'object' && m) return [m.chordwise, m.spanwise];
  const p = PRESETS[m];
  if (p) return [p.chordwise, p.spanwise];
  try {
    const { chordwise, spanwise } = meshPanels(config);
    return [chordwise, spanwise];
  } catch {
    return ['mesh.chordwise', 'mesh.spanwise'].map((k) => control(k).value.trim() || String(paramOf(k).default));
  }
}

export function showCounts([nc, ns]) {
  control('mesh.chordwise').value = String(nc);
  control('mesh.spanwise').value = String(ns);
}

/// Sets one field of `config` from its text form, as the CLI's --set does: a number,
/// a count or a choice; mesh = custom keeps the current counts, and a count makes the
/// mesh custom.
export function setField(config, key, text) {
  const p = paramOf(key);
  if (!p) return;
  if (key === 'mesh' && text === 'custom') {
    const [chordwise, spanwise] = counts(config);
    config.mesh = { chordwise, spanwise };
  } else if (isCount(key)) {
    const [chordwise, spanwise] = counts(config);
    config.mesh = { chordwise, spanwise, [key.split('.')[1]]: Number(text) };
  } else {
    setPath(config, key, p.kind === 'choice' ? text : Number(String(text).trim().replace('−', '-')));
  }
}

/// The fields and the tables from `config`.
export function fill(config) {
  const m = config.mesh;
  for (const p of PARAMS) {
    if (p.key === 'mesh') control(p.key).value = typeof m === 'object' ? 'custom' : m;
    else if (!isCount(p.key)) control(p.key).value = String(getPath(config, p.key));
  }
  showCounts(counts(config));
  tables.fill(config);
}

/// The configuration the form describes, and the fields (and tables' cells) that are
/// not numbers at all (those never reach validateConfig: JSON would turn NaN into null).
export function readForm() {
  const config = defaultConfig();
  const bad = [];
  const custom = control('mesh').value === 'custom';
  if (custom) config.mesh = {};
  for (const p of PARAMS) {
    const text = control(p.key).value.trim();
    if (p.kind === 'choice') {
      if (p.key !== 'mesh' || !custom) setPath(config, p.key, text);
      continue;
    }
    // With auto or a preset the counts only show its counts.
    if (isCount(p.key) && !custom) continue;
    const v = Number(text.replace('−', '-'));
    if (text === '' || !Number.isFinite(v)) bad.push([p.key, `enter a number (valid ${plain(p.valid)})`]);
    else if (p.kind === 'integer' && !Number.isInteger(v)) bad.push([p.key, 'enter a whole number']);
    else setPath(config, p.key, v);
  }
  const t = tables.read();
  Object.assign(config, t.config);
  bad.push(...t.bad);
  return { config, bad };
}
