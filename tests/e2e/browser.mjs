// Headless Debian Chromium for the end-to-end scripts, driven by playwright-core (a test
// tool's own browser download is not reachable here: scripts/setup.sh installs
// Debian's). $CHROMIUM overrides the path. Every e2e script launches it this one way.
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

const chromiumPath = process.env.CHROMIUM ?? '/usr/bin/chromium';

export async function launch() {
  if (!existsSync(chromiumPath)) throw new Error(`no Chromium at ${chromiumPath} (bash scripts/setup.sh installs it)`);
  return chromium.launch({
    executablePath: chromiumPath,
    // As root in a sandbox without a GPU; no background traffic (the network is closed).
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}
