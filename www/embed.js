// The example page's table: each of the three elements' flutter point as its `result`
// event brings it, and the change of U_F against the c.g. on the elastic axis.
import { fmt } from './format.js';

const rows = ['cg-0', 'cg-1', 'cg-2'];
const body = document.querySelector('#summary tbody');

function render() {
  const results = rows.map((id) => document.getElementById(id)?.result ?? null);
  const base = results[0]?.flutter?.speed;
  body.replaceChildren(...results.map((r, i) => {
    const tr = document.createElement('tr');
    const f = r?.flutter;
    const x = document.getElementById(rows[i]).getAttribute('x-alpha');
    const change = f && base ? `${((f.speed / base - 1) * 100).toFixed(1).replace('-', '−')} %` : '–';
    for (const t of [x, fmt(f?.speed, 3), fmt(f?.frequency, 3), i === 0 ? 'reference' : change]) {
      const td = document.createElement('td');
      td.textContent = t;
      tr.append(td);
    }
    return tr;
  }));
}

for (const id of rows) document.getElementById(id).addEventListener('result', render);
render();
