import { expect, type Page } from '@playwright/test';

const PLAYWRIGHT_BLOCKED_WORKER = 'Service Worker registration blocked by Playwright';

/** Collects console errors and warnings and uncaught page errors, for a test to assert none. */
export function watchConsole(page: Page): string[] {
  const problems: string[] = [];
  page.on('console', (message) => {
    // Playwright's own note that the config keeps the site's service worker out of the tests.
    if (message.text() === PLAYWRIGHT_BLOCKED_WORKER) return;
    if (message.type() === 'error' || message.type() === 'warning') {
      problems.push(`console.${message.type()}: ${message.text()}`);
    }
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  return problems;
}

/**
 * Makes every Content-Security-Policy violation of the page a console error (so `watchConsole`
 * sees it): Chromium reports them to the inspector, not always to the console. Await it before
 * the page is opened.
 */
export async function reportCspViolations(page: Page): Promise<void> {
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (event) => {
      console.error(
        `CSP violation: ${event.effectiveDirective} blocked ${event.blockedURI || 'inline'}` +
          ` at ${event.sourceFile}:${event.lineNumber}`,
      );
    });
  });
}

/** Opens `path` with the page's console watched from before the load: the problems it collects. */
export async function openWatched(page: Page, path: string): Promise<string[]> {
  const problems = watchConsole(page);
  await page.goto(path);
  return problems;
}

/** Opens a slide as openWatched does, and waits for its demo's canvas. */
export async function openSlide(page: Page, slug: string, query = ''): Promise<string[]> {
  const problems = await openWatched(page, `./slides/${slug}/${query}`);
  await expect(page.locator('.stage-canvas')).toBeVisible();
  return problems;
}
