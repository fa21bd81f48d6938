// The Content-Security-Policy probe of the end-to-end test (tests/e2e/page.test.mjs),
// run in the page's own script context (app.js: bemromPage.cspProbe) and in the
// analysis worker (worker.js, its policy from its own response header): an eval and a
// fetch of `url`, an address of another origin, both of which the policy must refuse.
// It never runs unless called. Code that the test runs through Playwright's
// page.evaluate is exempt from the page's policy, so the probe must run here, in a task
// of its own, and report what happened: 'ran' or 'refused (<error>)' for each, and the
// securitypolicyviolation events `scope` (the document, or the worker) received.
export async function cspProbe(scope, url) {
  const violations = [];
  const record = (e) => violations.push({ directive: e.effectiveDirective || e.violatedDirective, blocked: e.blockedURI });
  scope.addEventListener('securitypolicyviolation', record);
  await new Promise((ok) => setTimeout(ok, 0));
  let evaluated;
  try {
    evaluated = (0, eval)('1 + 1') === 2 ? 'ran' : 'ran (wrong value)';
  } catch (e) {
    evaluated = `refused (${e.name})`;
  }
  let fetched;
  try {
    // no-cors: without a policy the request is made and answers (opaque), whatever the
    // other origin's CORS headers.
    const r = await fetch(url, { mode: 'no-cors', cache: 'no-store' });
    fetched = `ran (${r.type})`;
  } catch (e) {
    fetched = `refused (${e.name})`;
  }
  // The violation events are queued as tasks of their own.
  await new Promise((ok) => setTimeout(ok, 200));
  scope.removeEventListener('securitypolicyviolation', record);
  return { eval: evaluated, fetch: fetched, violations };
}
