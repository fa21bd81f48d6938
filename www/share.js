// The shareable link: the inputs in the hash, e.g. #sigma=0.4&speeds.max=5 (the keys are
// the schema's; the counts are read only for a custom mesh; units=si with the SI form's
// texts as si.<key>; estimate=1 ticks the error-estimate box). The page writes it into
// the address bar as the inputs change and reads it when opened from it (the study's
// additions to it are studyview.js's).
import { $ } from './dom.js';
import { control, isCount, params, setField } from './form.js';
import * as units from './units.js';

// A live step's link follows once the input has been still for URL_MS: Chromium commits
// every history.replaceState through the browser process, on the cores the worker and the
// page share, and it throttles a page that calls it more than about 100 times in 10 s,
// as a long drag would.
const URL_MS = 250;
let timer = 0;

export const hashParams = () => new URLSearchParams(location.hash.slice(1));

/// `config` with the hash's fields set (and the SI form's texts and the units shown,
/// once the SI form is built).
export function fromHash(config) {
  const hash = hashParams();
  const SI = units.table();
  if (SI) {
    const si = hash.get('units') === 'si';
    if (si) {
      for (const f of SI.fields) if (hash.has(`si.${f.key}`)) units.siControl(f.key).value = hash.get(`si.${f.key}`);
      units.showChosen();
    }
    units.setView(si ? 'si' : 'table1');
  }
  const custom = hash.get('mesh') === 'custom';
  for (const p of params()) {
    if (!hash.has(p.key) || (isCount(p.key) && !custom)) continue;
    setField(config, p.key, hash.get(p.key));
  }
  return config;
}

/// The link to the form's inputs.
export function shareUrl() {
  const out = new URLSearchParams();
  for (const p of params()) out.set(p.key, control(p.key).value.trim());
  if (units.current() === 'si') {
    out.set('units', 'si');
    for (const f of units.table().fields) out.set(`si.${f.key}`, units.siControl(f.key).value.trim());
  }
  if ($('estimate').checked) out.set('estimate', '1');
  return `${location.origin}${location.pathname}#${out.toString()}`;
}

/// The address bar shows the form's link now (or `url`).
export function now(url = shareUrl()) {
  clearTimeout(timer);
  history.replaceState(null, '', url);
}

/// The address bar follows once the input has been still for URL_MS.
export function later() {
  clearTimeout(timer);
  timer = setTimeout(() => history.replaceState(null, '', shareUrl()), URL_MS);
}
