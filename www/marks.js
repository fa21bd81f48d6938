// Messages at the fields: an error at the field it is about (the Table 1 form's or the
// SI form's; a table's beside its grid, tables.js), or in the form-level box when it is
// about no one field, and the coarse-mesh warning at the mesh field.
import { $ } from './dom.js';
import { paramOf } from './form.js';
import { plain } from './markup.js';
import * as tables from './tables.js';
import * as units from './units.js';

// The row an error is put at: its parameter's (a mesh.* parameter without a row of its
// own goes to the mesh select), or null (the form-level box) for an error about no one
// field.
function fieldOf(parameter) {
  if (!parameter) return null;
  if (units.current() === 'si') {
    // The SI wing's: a Table 1 table's error is the SI table's (row for row), and with a
    // beam table the root's field is its row 0 (structure.centre_of_gravity: the file's
    // name of the c.g., siConfig's for the table's root).
    if (tables.setOf(parameter) === 'table1' && tables.owns(`structure.${parameter}`)) return `structure.${parameter}`;
    const root = units.hasBeamTable() && units.rootCell(parameter.replace(/^structure\./, ''));
    if (root) return root;
  }
  if (paramOf(parameter) || tables.owns(parameter)) return parameter;
  if (units.current() === 'si' && units.fieldOf(parameter)) return `si.${parameter}`;
  if (parameter.startsWith('mesh')) return 'mesh';
  return null;
}

// Every error an Error (or the worker's plain copy of one) carries: its `errors` list,
// or the error itself.
const errorsOf = (e) =>
  Array.isArray(e?.errors) && e.errors.length
    ? e.errors
    : [{ parameter: e?.parameter ?? null, message: String(e?.message ?? e) }];

export function clear() {
  for (const row of document.querySelectorAll('.field.invalid')) {
    row.classList.remove('invalid');
    row.querySelector('.error')?.remove();
    const c = row.querySelector(':is(input, select)');
    c.removeAttribute('aria-invalid');
    c.removeAttribute('aria-describedby');
  }
  $('form-error').hidden = true;
  $('form-error').replaceChildren();
  tables.clear();
}

/// Marks a field (`key`: a Table 1 key, si.<key>, a table's, or null for the form); a
/// second message for the same place is added on a line of its own.
export function mark(key, message) {
  if (tables.owns(key)) {
    tables.mark(key, message);
    return;
  }
  const line = document.createElement('div');
  line.textContent = message;
  if (!key) {
    $('form-error').hidden = false;
    $('form-error').append(line);
    return;
  }
  const row = key.startsWith('si.')
    ? document.querySelector(`.field[data-si-key="${key.slice(3)}"]`)
    : document.querySelector(`.field[data-key="${key}"]`);
  const c = row.querySelector(':is(input, select)');
  // In SI mode a Table 1 field is the SI wing's: say so.
  if (units.current() === 'si' && units.replaces(key)) line.textContent = `from the SI wing: ${message}`;
  let msg = row.querySelector('.error');
  if (!msg) {
    row.classList.add('invalid');
    c.setAttribute('aria-invalid', 'true');
    msg = document.createElement('div');
    msg.className = 'error';
    msg.id = `${c.id}-error`;
    msg.setAttribute('role', 'alert');
    c.setAttribute('aria-describedby', msg.id);
    row.append(msg);
  }
  msg.append(line);
}

/// Every error of `e` (an Error of the core, or the worker's plain copy) at its field.
export function markAll(e) {
  for (const { parameter, message } of errorsOf(e)) {
    const key = fieldOf(parameter);
    if (key === parameter || !tables.owns(key)) mark(key, message);
    else if (tables.setOf(parameter) === 'table1') mark(key, `from the SI wing: ${message}`);
    else mark(key, `row 0 (the root), ${plain(tables.columnOf(key).symbol)}: ${message}`);
  }
}

/// The coarse-mesh warning at the mesh field (meshWarning: a mesh coarser than the auto
/// mesh for this wing), or none. A warning, not an error: the run stays allowed.
export function warn(text) {
  const row = document.querySelector('.field[data-key="mesh"]');
  let box = row.querySelector('.warning');
  if (!text) {
    if (box) box.hidden = true;
    return;
  }
  if (!box) {
    box = document.createElement('div');
    box.className = 'warning';
    box.id = 'mesh-warning';
    box.setAttribute('role', 'status');
    row.append(box);
  }
  box.textContent = text;
  box.hidden = false;
}
