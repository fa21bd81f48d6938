// The page's one number formatter. Every module of the page (and the example page's
// table, embed.js) formats its numbers here; the parameter tables' markup is markup.js's.

/// `v` with `digits` decimals, or '–' for a missing or non-finite value.
export const fmt = (v, digits = 4) => (v == null || !Number.isFinite(v) ? '–' : v.toFixed(digits));

/// `v` to `digits` significant digits (shortest form), or '–'.
export const sig = (v, digits = 5) => (v == null || !Number.isFinite(v) ? '–' : String(Number(v.toPrecision(digits))));
