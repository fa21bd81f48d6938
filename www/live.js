// Live fields: the arrow keys step a field's value (Shift: ten steps) and dragging across
// it changes it, a step every 4 px; each change is an input event of the field, as if
// typed. The page makes the fields whose change keeps the aerodynamic ROM live (the
// Table 1 structure, γ, n_q, n_e, the SI wing's structure): the worker's kept model then
// redoes only the structure, the coupling and the sweep.

// The step of a value: a tenth of its leading decade (0.01 for 0.4, 1 for 20).
const stepOf = (v) => (v === 0 || !Number.isFinite(v) ? 0.01 : 10 ** (Math.floor(Math.log10(Math.abs(v))) - 1));

/// Arrow keys and dragging step `input` (`integer`: by 1).
export function makeLive(input, integer) {
  input.classList.add('live');
  input.title = 'changes re-run at once (arrow keys step it, or drag across it)';
  const set = (v) => {
    input.value = integer ? String(Math.round(v)) : String(Number(v.toPrecision(10)));
    input.dispatchEvent(new Event('input', { bubbles: true }));
  };
  input.addEventListener('keydown', (e) => {
    // An empty optional field (an SI tip value) stays empty.
    if ((e.key !== 'ArrowUp' && e.key !== 'ArrowDown') || input.value.trim() === '') return;
    const v = Number(input.value);
    if (!Number.isFinite(v)) return;
    e.preventDefault();
    const step = (integer ? 1 : stepOf(v)) * (e.shiftKey ? 10 : 1);
    set(v + (e.key === 'ArrowUp' ? step : -step));
  });
  let drag = null;
  input.addEventListener('pointerdown', (e) => {
    const v = Number(input.value);
    if (Number.isFinite(v) && input.value.trim() !== '') drag = { x: e.clientX, v, step: integer ? 1 : stepOf(v), moved: false };
  });
  input.addEventListener('pointermove', (e) => {
    if (!drag || !(e.buttons & 1)) return;
    const dx = e.clientX - drag.x;
    if (!drag.moved && Math.abs(dx) < 4) return;
    if (!drag.moved) input.setPointerCapture(e.pointerId);
    drag.moved = true;
    e.preventDefault();
    const v = drag.v + Math.round(dx / 4) * drag.step;
    if (String(v) !== input.value) set(v);
  });
  const end = () => (drag = null);
  input.addEventListener('pointerup', end);
  input.addEventListener('pointercancel', end);
}
