/**
 * The browser the page benches run in: the end-to-end tests' own (tests/e2e/browser.mjs), with the
 * same flags, so WebGL runs on SwiftShader as in the tests.
 */
import { chromium } from '@playwright/test';
import { CHROMIUM_FLAGS, findChromium } from '../tests/e2e/browser.mjs';

export { CHROMIUM_FLAGS };

/** The executable's path; undefined means Playwright's own browser (Playwright finds it). */
export function chromiumPath() {
  return findChromium().executablePath;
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
