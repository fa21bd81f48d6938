// What the page's end-to-end tests share: a number shown against the CLI's, and the table
// editor's selectors (www/tables.js).
import assert from 'node:assert/strict';

/// A number shown on the page against the CLI's: equal to the digits shown.
export function shown(text, value, what) {
  assert.match(text, /^-?\d+(\.\d+)?$/, `${what}: a number is shown (${text})`);
  const digits = (text.split('.')[1] ?? '').length;
  assert.ok(Math.abs(Number(text) - value) <= 0.5 * 10 ** -digits + 1e-12, `${what}: shown ${text}, the CLI's ${value}`);
}

/// Cell (`row`, `col`) of table `key`'s grid, and the grid's box.
export const cell = (key, row, col) => `input[name="${key}.${row}.${col}"]`;
export const box = (key) => `.table-edit[data-table="${key}"]`;
/// A grid's texts, a row an array in the schema's column order.
export const texts = (page, key) =>
  page.$$eval(`${box(key)} tbody tr`, (trs) => trs.map((tr) => [...tr.querySelectorAll('input')].map((c) => c.value)));
