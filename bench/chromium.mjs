/**
 * The browser the page benches run in, found as the end-to-end tests find it
 * (tests/e2e/browser.ts, which plain Node cannot import): `$CHROME_PATH`, then Debian's
 * `/usr/bin/chromium`, then Playwright's own. WebGL runs on SwiftShader, as in the tests.
 */
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

export const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
];

/** The executable's path; undefined means Playwright's own browser (Playwright finds it). */
export function chromiumPath() {
  const fromEnv = process.env.CHROME_PATH;
  if (fromEnv) {
    if (!existsSync(fromEnv))
      throw new Error(`CHROME_PATH is set to ${fromEnv}, but no file is there.`);
    return fromEnv;
  }
  if (existsSync('/usr/bin/chromium')) return '/usr/bin/chromium';
  let bundled = '';
  try {
    bundled = chromium.executablePath();
  } catch {
    // No browser downloaded.
  }
  if (bundled && existsSync(bundled)) return undefined;
  throw new Error(
    'No Chromium found: set CHROME_PATH, install chromium, or run `npx playwright install chromium`.',
  );
}

/** An executable path for tools that need one (Lighthouse): Playwright's own when none is set. */
export function chromiumExecutable() {
  return chromiumPath() ?? chromium.executablePath();
}

export function launchChromium(extraArgs = []) {
  const executablePath = chromiumPath();
  return chromium.launch({
    ...(executablePath ? { executablePath } : {}),
    args: [...CHROMIUM_FLAGS, ...extraArgs],
  });
}
