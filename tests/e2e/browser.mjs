/**
 * Finds the Chromium the end-to-end tests and the page benches run in: `$CHROME_PATH`, then
 * Debian's `/usr/bin/chromium`, then the browser of a normal Playwright install. Stops with
 * instructions when there is none. Plain JavaScript (types in browser.d.mts), so that the plain
 * Node scripts of bench/ launch the same browser as playwright.config.ts, with the same flags but
 * the graphics mode they choose (`--gpu`, bench/chromium.mjs).
 */
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

export const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
  // This machine's network is closed: keep Chromium from calling home at start-up.
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
];

export function findChromium(env = process.env) {
  const fromEnv = env.CHROME_PATH;
  if (fromEnv) {
    if (!existsSync(fromEnv)) {
      throw new Error(`CHROME_PATH is set to ${fromEnv}, but no file is there.`);
    }
    return { executablePath: fromEnv, source: '$CHROME_PATH' };
  }
  if (existsSync('/usr/bin/chromium')) {
    return { executablePath: '/usr/bin/chromium', source: '/usr/bin/chromium' };
  }
  let bundled;
  try {
    bundled = chromium.executablePath();
  } catch {
    bundled = '';
  }
  if (bundled && existsSync(bundled)) return { executablePath: undefined, source: bundled };
  throw new Error(
    [
      'No Chromium found for the end-to-end tests. Looked at $CHROME_PATH, /usr/bin/chromium and',
      "Playwright's own browser. Get one of them:",
      '  Debian/Ubuntu:       sudo apt-get install chromium',
      '  any system:          npx playwright install chromium',
      '  a browser you have:  CHROME_PATH=/path/to/chrome npm test',
    ].join('\n'),
  );
}
