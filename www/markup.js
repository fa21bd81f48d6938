// The parameter tables' markup (configSchema(), siSchema(): symbols, meanings, units and
// what is valid): `_` starts a subscript that runs to the next character that is not a
// letter or digit (`ω_θ`, `x_LE`), `_{…}` a longer one (`x_{ea}`). The core gives the
// markup; the page renders it here (the README's table is the core's markdown_table).

const ESCAPES = { '<': '&lt;', '>': '&gt;', '&': '&amp;' };

/// The markup as HTML: `x_α` → `x<sub>α</sub>`, `_{LE}` → `<sub>LE</sub>`; `<`, `>` and
/// `&` escaped.
export const html = (markup) => markup
  .replace(/[<>&]/g, (c) => ESCAPES[c])
  .replace(/_\{([^}]*)\}?|_([\p{Alphabetic}\p{N}]+)/gu, (_, long, short) => `<sub>${long ?? short}</sub>`);

/// The markup as plain text, for messages and menus (`x_{LE}` → `xLE`).
export function plain(markup) {
  const t = document.createElement('template');
  t.innerHTML = html(markup);
  return t.content.textContent;
}
