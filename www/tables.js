// The spanwise tables and point masses, the Table 1 form's (configSchema().tables:
// beam_table, point_masses) and the SI form's (siSchema().tables: structure.beam_table,
// structure.point_masses): a grid a table, built from the schema's columns (symbol,
// unit, meaning, range, default), its rows numbered from 0 as the core's messages and
// `--set KEY.N.column` count them. Each set of tables ('table1', 'si') is read and
// filled on its own, its rows under the table's last key (beam_table); the set of the
// units shown is the one on screen (show). Rows are added, removed, cleared, or replaced
// by a paste from a spreadsheet (parse: tab- or comma-separated, an optional header of
// the column names). The cells' texts are the form's: read into the configuration
// (read), written from it (fill), carried in the link (share.js) and marked with the
// errors of their column (mark).
import { $ } from './dom.js';
import { html, plain } from './markup.js';
import { makeLive } from './live.js';

let TABLES = []; // every set's tables, each with its `set`
let shown = 'table1'; // the set on screen

/// The tables of `set`.
export const list = (set = 'table1') => TABLES.filter((t) => t.set === set);
/// The set a table belongs to ('table1', 'si'), by any key of it (a cell's, a column's).
export const setOf = (key) => tableOf(key)?.set ?? null;
// A table's field in a configuration or an SI form: its key's last part (beam_table).
const field = (t) => t.key.split('.').pop();
const tableOf = (key) => TABLES.find((t) => key === t.key || key.startsWith(`${t.key}.`));
/// Whether `key` (a table's, a column's or a cell's: beam_table.2.ei) is a table's.
export const owns = (key) => Boolean(key && tableOf(key));
/// The column of a cell's or a column's key (beam_table.2.ei, beam_table.ei), or null.
export const columnOf = (key) => tableOf(key)?.columns.find((c) => c.name === key.split('.').pop()) ?? null;

const box = (key) => document.querySelector(`.table-edit[data-table="${key}"]`);
const body = (key) => box(key).querySelector('tbody');
const num = (text) => Number(text.replace('−', '-'));
const isNumber = (text) => text !== '' && Number.isFinite(num(text));

// A column's tooltip: what it is, its unit and range, and whether a row must give it.
const about = (c) => `${plain(c.meaning)} (${plain(c.unit)}); valid ${c.valid}; ` +
  (c.default == null ? 'required' : `default ${c.default}`);

/// Builds the editor of each table of `set` in #tables (index.html gives the known tables
/// a heading; any other table of the schema gets one of its key), the section closed:
/// the default configuration has no rows. Only the set shown (show) is on screen.
export function build(tables, set = 'table1') {
  const added = tables.map((t) => ({ ...t, set }));
  TABLES = [...TABLES.filter((t) => t.set !== set), ...added];
  const section = $('tables');
  for (const t of added) {
    let el = box(t.key);
    if (!el) {
      el = document.createElement('div');
      el.className = 'table-edit';
      el.dataset.table = t.key;
      el.innerHTML = '<h3></h3>';
      el.querySelector('h3').textContent = t.key;
      section.append(el);
    }
    el.dataset.set = set;
    el.hidden = set !== shown;
    const h = el.querySelector('h3');
    const limit = document.createElement('span');
    limit.className = 'range';
    limit.textContent = ` at most ${t.max_rows} rows`;
    h.append(limit);
    const grid = document.createElement('table');
    grid.className = 'grid';
    const head = grid.createTHead().insertRow();
    const n = document.createElement('th');
    n.className = 'n';
    n.textContent = 'row';
    n.title = `the row as errors and --set ${t.key}.N.column count it (from 0)`;
    head.append(n);
    for (const c of t.columns) {
      const th = document.createElement('th');
      th.dataset.col = c.name;
      th.title = `${c.name}: ${about(c)}`;
      th.innerHTML = `${symbol(c.symbol)}<span class="unit">${html(c.unit)}</span>`;
      head.append(th);
    }
    head.append(document.createElement('th'));
    grid.createTBody();
    const error = document.createElement('div');
    error.className = 'table-error';
    error.id = `${t.key}-error`;
    error.setAttribute('role', 'alert');
    error.hidden = true;
    const tools = document.createElement('div');
    tools.className = 'table-tools';
    const button = (text, title, click) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = text;
      b.title = title;
      b.dataset.action = text.split(' ')[0].toLowerCase();
      b.addEventListener('click', click);
      tools.append(b);
      return b;
    };
    button('Add row', 'a row of the columns\' defaults (blank where a row must give the value)', () => {
      setRows(t.key, [...texts(t.key), t.columns.map((c) => (c.default == null ? '' : String(c.default)))]);
      changed(t.key);
      body(t.key).lastElementChild.querySelector('input').focus();
    });
    button('Clear', 'no rows: the table is left out of the configuration', () => {
      setRows(t.key, []);
      changed(t.key);
    });
    const pasteButton = button('Paste CSV…', 'replace the table with rows copied from a spreadsheet', () => {
      paste.hidden = !paste.hidden;
      if (!paste.hidden) area.focus();
      else refused.textContent = '';
    });
    pasteButton.setAttribute('aria-expanded', 'false');
    // The paste panel: its text is not a field of the form (its input events stay here).
    const paste = document.createElement('div');
    paste.className = 'table-paste';
    paste.hidden = true;
    const area = document.createElement('textarea');
    area.rows = 4;
    area.spellcheck = false;
    area.setAttribute('aria-label', `rows for ${t.key}, tab- or comma-separated`);
    area.placeholder = exampleCsv(t);
    area.addEventListener('input', (e) => e.stopPropagation());
    const note = document.createElement('div');
    note.className = 'range';
    note.textContent = `tab- or comma-separated; an optional first row of the column names (${
      t.columns.map((c) => c.name).join(', ')}, any order); a missing column with a default takes it`;
    const apply = document.createElement('button');
    apply.type = 'button';
    apply.textContent = 'Replace the table';
    apply.dataset.action = 'replace';
    const refused = document.createElement('div');
    refused.className = 'table-error paste-error';
    refused.setAttribute('role', 'alert');
    apply.addEventListener('click', () => {
      if (pasteText(t.key, area.value)) paste.hidden = true;
    });
    paste.append(area, note, apply, refused);
    new MutationObserver(() => pasteButton.setAttribute('aria-expanded', String(!paste.hidden)))
      .observe(paste, { attributes: true, attributeFilter: ['hidden'] });
    // Rows pasted into a cell (a spreadsheet's copy has tabs or line breaks) replace the
    // table the same way; a single value is an ordinary paste into the cell.
    grid.addEventListener('paste', (e) => {
      const text = e.clipboardData?.getData('text/plain') ?? '';
      if (!/[\t\n\r]/.test(text.trim())) return;
      e.preventDefault();
      area.value = text;
      paste.hidden = !!pasteText(t.key, text);
    });
    el.append(grid, error, tools, paste);
  }
  summarise();
}

// A column's symbol for its narrow header: a ratio (EI/EI_{root}) as a stacked fraction.
function symbol(markup) {
  const i = markup.indexOf('/');
  if (i < 0) return `<span class="sym">${html(markup)}</span>`;
  return `<span class="sym frac"><span>${html(markup.slice(0, i))}</span><span>${html(markup.slice(i + 1))}</span></span>`;
}

// The schema's example table as the paste's placeholder: a header and its rows.
function exampleCsv(t) {
  const rows = JSON.parse(t.example);
  const cols = t.columns.filter((c) => rows.some((r) => c.name in r));
  return [cols.map((c) => c.name), ...rows.map((r) => cols.map((c) => r[c.name]))].map((r) => r.join(', ')).join('\n');
}

// A change the page validates and runs as it does a typed one (app.js: an input event
// named for the table).
function changed(key) {
  summarise();
  box(key).dispatchEvent(new Event('input', { bubbles: true }));
}

// The section's summary: how many rows each table on screen has.
function summarise() {
  const counts = list(shown).map((t) => {
    const n = body(t.key).rows.length;
    return `${field(t)}: ${n ? `${n} row${n > 1 ? 's' : ''}` : 'none'}`;
  });
  $('tables-count').textContent = counts.join(' · ') + (shown === 'si' ? ' (SI)' : '');
}

/// The tables of `set` on screen, the others' hidden (their rows kept).
export function show(set) {
  shown = set;
  for (const el of document.querySelectorAll('#tables .table-edit')) el.hidden = el.dataset.set !== set;
  summarise();
}

/// The cells' texts of table `key`, a row an array in the schema's column order.
export function texts(key) {
  return [...body(key).rows].map((tr) => [...tr.querySelectorAll('input')].map((c) => c.value.trim()));
}

// The grid of table `key` with these rows of texts: the cells live (a change re-runs the
// structure only), each with its column's tooltip, and a button to remove the row.
function setRows(key, rows) {
  const t = tableOf(key);
  const tb = body(key);
  tb.replaceChildren();
  rows.forEach((cells, i) => {
    const tr = tb.insertRow();
    const n = document.createElement('th');
    n.className = 'n';
    n.textContent = String(i);
    tr.append(n);
    t.columns.forEach((c, j) => {
      const td = tr.insertCell();
      const input = document.createElement('input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.spellcheck = false;
      input.name = `${key}.${i}.${c.name}`;
      input.value = cells[j] ?? '';
      input.setAttribute('aria-label', `${plain(c.symbol)}, row ${i}`);
      makeLive(input, false);
      input.title = `${c.name}: ${about(c)}; ${input.title}`;
      widens(input, j === 0);
      td.append(input);
    });
    const td = tr.insertCell();
    const x = document.createElement('button');
    x.type = 'button';
    x.className = 'remove';
    x.textContent = '×';
    x.title = `remove row ${i}`;
    x.setAttribute('aria-label', `remove row ${i}`);
    x.addEventListener('click', () => {
      setRows(key, texts(key).filter((_, k) => k !== i));
      changed(key);
    });
    td.append(x);
  });
  box(key).querySelector('[data-action="add"]').disabled = rows.length >= t.max_rows;
  summarise();
}

// A cell whose text is longer than it is (an SI stiffness to 12 digits: its ellipsis)
// widens over its neighbours while it is edited, leftward (the first column's rightward,
// within the grid).
function widens(input, first) {
  const fit = () => {
    if (!input.classList.contains('wide') && input.scrollWidth > input.clientWidth + 1) {
      input.classList.add('wide', first ? 'right' : 'left');
    }
  };
  input.addEventListener('focus', fit);
  input.addEventListener('input', fit);
  input.addEventListener('blur', () => input.classList.remove('wide', 'left', 'right'));
}

/// The tables the grids of `set` describe, each under its field (beam_table; a table
/// without rows left out: none), and the cells that are not numbers ([cell key,
/// message]; an empty cell of a column with a default takes it).
export function read(set = 'table1') {
  const config = {};
  const bad = [];
  for (const t of list(set)) {
    const rows = texts(t.key).map((cells, i) => {
      const row = {};
      t.columns.forEach((c, j) => {
        const text = cells[j];
        if (text === '' && c.default != null) row[c.name] = c.default;
        else if (isNumber(text)) row[c.name] = num(text);
        else bad.push([`${t.key}.${i}.${c.name}`, `row ${i}, ${plain(c.symbol)}: enter a number (valid ${c.valid})`]);
      });
      return row;
    });
    if (rows.length) config[field(t)] = rows;
  }
  return { config, bad };
}

/// The grids of `set` from the tables of `config` (or an SI form), each under its field
/// (a cell the row does not give: its column's default, or empty without one; a text kept
/// as it is, as a link may carry one;
/// a number to `digits` significant digits if given, as a conversion's are shown); the
/// section opens when a table has rows.
export function fill(config, set = 'table1', digits = 0) {
  let any = false;
  const text = (v) => (typeof v === 'number' && digits ? String(Number(v.toPrecision(digits))) : String(v));
  for (const t of list(set)) {
    const rows = config?.[field(t)] ?? [];
    any ||= rows.length > 0;
    const cell = (r, c) => r[c.name] ?? c.default;
    setRows(t.key, rows.map((r) => t.columns.map((c) => (cell(r, c) == null ? '' : text(cell(r, c))))));
  }
  if (any) $('tables').open = true;
}

/// Replaces table `key` with the rows of `text` (parse) and reports the change; a text
/// refused leaves the table as it was and says why at the paste. True if taken.
export function pasteText(key, text) {
  const el = box(key);
  const msg = el.querySelector('.paste-error');
  const out = parse(tableOf(key), text);
  if (out.error) {
    msg.textContent = `Not pasted (the table is as it was): ${out.error}.`;
    return false;
  }
  msg.textContent = '';
  setRows(key, out.rows);
  changed(key);
  return true;
}

/// The rows of a paste as the texts of the table's columns, or why it is refused. Lines
/// are tab-separated if any has a tab, else comma-separated; a first line that is not
/// all numbers is the header (the columns' names, any order, any case); without one the
/// columns are in the schema's order. A missing cell with a default takes it. The rows
/// in messages are the paste's lines counted from 1, the header's included, as a
/// spreadsheet shows them.
export function parse(t, text) {
  // A spreadsheet's empty rows (nothing but separators) are skipped, their numbers kept.
  const lines = text.split(/\r\n|\n|\r/).map((s, i) => ({ s, n: i + 1 })).filter((l) => l.s.replace(/[\t,]/g, '').trim() !== '');
  if (!lines.length) return { error: 'nothing to paste' };
  const sep = lines.some((l) => l.s.includes('\t')) ? '\t' : ',';
  const split = (s) => s.split(sep).map((c) => c.trim().replace(/^"(.*)"$/, '$1').trim());
  const names = t.columns.map((c) => c.name).join(', ');
  let order = t.columns;
  let data = lines;
  const first = split(lines[0].s);
  const header = first.some((c) => c !== '' && !isNumber(c));
  const at = (n) => `row ${n} of the paste (counted from 1${header ? ', the header included' : ''})`;
  if (header) {
    order = [];
    for (const name of first) {
      const c = t.columns.find((col) => col.name.toLowerCase() === name.toLowerCase());
      if (!c) return { error: `${at(lines[0].n)}, the header: "${name}" is not a column of ${t.key} (${names})` };
      if (order.includes(c)) return { error: `${at(lines[0].n)}, the header: the column ${c.name} twice` };
      order.push(c);
    }
    const missing = t.columns.find((c) => c.default == null && !order.includes(c));
    if (missing) {
      return { error: `${at(lines[0].n)}, the header: no column ${missing.name} (${plain(missing.symbol)}), which every row must give` };
    }
    data = lines.slice(1);
    if (!data.length) return { error: 'only a header, no rows' };
  }
  if (data.length > t.max_rows) {
    return { error: `${at(data[t.max_rows].n)}: ${data.length} rows, more than the ${t.max_rows} of ${t.key}` };
  }
  const rows = [];
  for (const { s, n } of data) {
    const cells = split(s);
    if (cells.length > order.length) return { error: `${at(n)}: ${cells.length} cells for ${order.length} columns` };
    const row = [];
    for (const c of t.columns) {
      const j = order.indexOf(c);
      const cell = j < 0 ? '' : cells[j] ?? '';
      if (cell === '' && c.default == null) {
        return { error: `${at(n)}, column ${c.name} (${plain(c.symbol)}): no value, which every row must give` };
      }
      if (cell !== '' && !isNumber(cell)) return { error: `${at(n)}, column ${c.name} (${plain(c.symbol)}): "${cell}" is not a number` };
      row.push(cell === '' ? String(c.default) : cell);
    }
    rows.push(row);
  }
  return { rows };
}

/// Marks an error of a table (`key`: a cell's, beam_table.2.ei, from read; a column's,
/// beam_table.station, or the table's, from validateConfig, the rows then read from the
/// message's "in row N" or "in rows N to M") beside it, and its cells.
export function mark(key, message) {
  const t = tableOf(key);
  const parts = key.slice(t.key.length + 1).split('.');
  const col = parts.length === 2 ? parts[1] : parts[0] || null;
  let rows = [];
  if (parts.length === 2) rows = [Number(parts[0])];
  else {
    const m = message.match(/\bin rows? (\d+)(?: to (\d+))?/);
    if (m) for (let i = Number(m[1]); i <= Number(m[2] ?? m[1]); i++) rows.push(i);
  }
  const trs = body(t.key).rows;
  const cells = [];
  for (const i of rows) {
    const tr = trs[i];
    if (!tr) continue;
    cells.push(...(col ? [tr.querySelector(`input[name="${t.key}.${i}.${col}"]`)] : tr.querySelectorAll('input')));
  }
  const el = box(t.key);
  const error = el.querySelector('.table-error');
  if (!cells.length && !rows.length) el.querySelector('.grid').classList.add('invalid');
  for (const c of cells) {
    if (!c) continue;
    c.classList.add('invalid');
    c.setAttribute('aria-invalid', 'true');
    c.setAttribute('aria-describedby', error.id);
  }
  // Which row and column, as the grid shows them, ahead of the core's message.
  const c = t.columns.find((q) => q.name === col);
  const where = parts.length === 2 ? '' : [c && plain(c.symbol), rows.length && `row ${rows.join(', ')}`].filter(Boolean).join(', ');
  const line = document.createElement('div');
  line.textContent = where ? `${where}: ${message}` : message;
  error.append(line);
  error.hidden = false;
  $('tables').open = true;
}

/// No table marked.
export function clear() {
  for (const c of document.querySelectorAll('.table-edit input.invalid')) {
    c.classList.remove('invalid');
    c.removeAttribute('aria-invalid');
    c.removeAttribute('aria-describedby');
  }
  for (const g of document.querySelectorAll('.table-edit .grid.invalid')) g.classList.remove('invalid');
  for (const e of document.querySelectorAll('.table-edit > .table-error')) {
    e.hidden = true;
    e.replaceChildren();
  }
}
