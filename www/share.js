// The shareable link: the inputs in the hash, e.g. #sigma=0.4&speeds.max=5 (the keys are
// the schema's; the counts are read only for a custom mesh; units=si with the SI form's
// texts as si.<key>; estimate=1 ticks the error-estimate box; a table of rows as its key,
// e.g. point_masses=1_0.4_-1_0, the cells' texts in the schema's column order, `_`
// between cells, `*` between rows: characters a URLSearchParams link keeps as they are;
// in SI mode the SI form's tables instead, as si.beam_table and si.point_masses). The page writes it into
// the address bar as the inputs change and reads it when opened from it (the study's
// additions to it are studyview.js's).
import { $ } from './dom.js';
import { control, isCount, params, setField } from './form.js';
import * as tables from './tables.js';
import * as units from './units.js';

// A live step's link follows once the input has been still for URL_MS: Chromium commits
// every history.replaceState through the browser process, on the cores the worker and the
// page share, and it throttles a page that calls it more than about 100 times in 10 s,
// as a long drag would.
const URL_MS = 250;
let timer = 0;

export const hashParams = () => new URLSearchParams(location.hash.slice(1));

// A table's texts in the link and back; a cell's own `%`, `_` or `*` escaped as %XX.
const escape = (text) => text.replace(/[%_*]/g, (c) => `%${c.charCodeAt(0).toString(16).toUpperCase()}`);
const tableText = (rows) => rows.map((cells) => cells.map(escape).join('_')).join('*');
const tableRows = (text) => (text === '' ? [] : text.split('*').map((r) => r.split('_').map((c) => {
  try {
    return decodeURIComponent(c);
  } catch {
    return c;
  }
})));

// A table's rows from the link's text: a cell a number, or the text (the form shows it
// and marks it); an empty cell left out.
const rowsOf = (t, text) => tableRows(text).map((cells) => Object.fromEntries(t.columns
  .map((c, j) => [c.name, (cells[j] ?? '').trim()])
  .filter(([, cell]) => cell !== '')
  .map(([name, cell]) => [name, Number.isFinite(Number(cell)) ? Number(cell) : cell])));
// A table's field in the link's si.<field> (structure.beam_table: si.beam_table).
const siField = (t) => `si.${t.key.split('.').pop()}`;

/// `config` with the hash's fields set (and the SI form's texts and tables and the units
/// shown, once the SI form is built).
export function fromHash(config) {
  const hash = hashParams();
  const SI = units.table();
  if (SI) {
    const si = hash.get('units') === 'si';
    if (si) {
      for (const f of SI.fields) if (hash.has(`si.${f.key}`)) units.siControl(f.key).value = hash.get(`si.${f.key}`);
      tables.fill(Object.fromEntries(tables.list('si').map((t) => [t.key.split('.').pop(), rowsOf(t, hash.get(siField(t)) ?? '')])), 'si');
      units.showChosen();
    }
    units.setView(si ? 'si' : 'table1');
    if (si) units.showRoot();
  }
  const custom = hash.get('mesh') === 'custom';
  for (const p of params()) {
    if (!hash.has(p.key) || (isCount(p.key) && !custom)) continue;
    setField(config, p.key, hash.get(p.key));
  }
  for (const t of tables.list()) if (hash.has(t.key)) config[t.key] = rowsOf(t, hash.get(t.key));
  return config;
}

/// The link to the form's inputs.
export function shareUrl() {
  const out = new URLSearchParams();
  for (const p of params()) out.set(p.key, control(p.key).value.trim());
  // The tables of the units shown (in SI mode Table 1's are the SI ones' conversion).
  const si = units.current() === 'si';
  for (const t of tables.list(si ? 'si' : 'table1')) {
    const rows = tables.texts(t.key);
    if (rows.length) out.set(si ? siField(t) : t.key, tableText(rows));
  }
  if (si) {
    out.set('units', 'si');
    for (const f of units.table().fields) out.set(`si.${f.key}`, units.siControl(f.key).value.trim());
  }
  if ($('estimate').checked) out.set('estimate', '1');
  return `${location.origin}${location.pathname}#${out.toString()}`;
}

/// The address bar shows the form's link now (or `url`).
export function now(url = shareUrl()) {
  clearTimeout(timer);
  history.replaceState(null, '', url);
}

/// The address bar follows once the input has been still for URL_MS.
export function later() {
  clearTimeout(timer);
  timer = setTimeout(() => history.replaceState(null, '', shareUrl()), URL_MS);
}
