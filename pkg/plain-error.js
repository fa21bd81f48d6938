// An error as plain data, for postMessage: a structured clone of an Error keeps its
// message but drops the `parameter` (the configuration field at fault) and `errors`
// (every invalid field, from a validation) that the module's errors carry (src/wasm/mod.rs,
// js_errors) and that a page needs to mark its fields. One definition for
// the element's worker (element-worker.js) and the calculator page's (www/worker.js).
export const plainError = (e) => ({
  message: String(e?.message ?? e),
  parameter: e?.parameter ?? null,
  errors: Array.isArray(e?.errors)
    ? e.errors.map((x) => ({ parameter: x?.parameter ?? null, message: String(x?.message ?? x) }))
    : null,
});
