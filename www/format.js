// The page's one number formatter, and the schema's HTML as plain text. Every module of
// the page (and the example page's table, embed.js) formats its numbers here.

/// `v` with `digits` decimals, or '–' for a missing or non-finite value.
export const fmt = (v, digits = 4) => (v == null || !Number.isFinite(v) ? '–' : v.toFixed(digits));

/// The text of the schema's HTML (symbols with <sub>), for messages and menus.
export function plain(html) {
  const t = document.createElement('template');
  t.innerHTML = html;
  return t.content.textContent;
}
