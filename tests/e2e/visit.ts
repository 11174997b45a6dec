/**
 * A new visitor's tab without a new browser context: the slide walks and the drills load pages
 * hundreds of times, and a context of its own for each test costs a context (about 0.5 s on this
 * machine) and a cold cache for the site's scripts, styles and fonts (another 0.5–1 s).
 */
import { test as base, type BrowserContext, type Page } from '@playwright/test';

/**
 * Makes the next page load a new visitor's, as a new browser context would: no permission granted,
 * the site's localStorage and the tab's sessionStorage empty (language, present mode, saved work).
 * Run where a check or a test ends, on a page of the site (the lesson writes its storage on a
 * reader's actions, not as a page is left); from elsewhere it first opens a plain file of the site.
 */
export async function newVisit(page: Page): Promise<void> {
  await page.context().clearPermissions();
  if (!page.url().startsWith('http')) await page.goto('./robots.txt');
  await page.evaluate(() => {
    localStorage.clear();
    sessionStorage.clear();
  });
}

/**
 * Playwright's `test`, with one browser context per worker: each test gets a new tab in it, a new
 * visit's (above, run as the test before it ended). Only the HTTP cache carries from test to test.
 * The context takes the config's baseURL, viewport and service-worker rule (a `test.use` of other
 * context options has no effect).
 */
export const test = base.extend<object, { sharedContext: BrowserContext }>({
  sharedContext: [
    async ({ browser }, use, workerInfo) => {
      const { baseURL, viewport, serviceWorkers } = workerInfo.project.use;
      const context = await browser.newContext({ baseURL, viewport, serviceWorkers });
      await use(context);
      await context.close();
    },
    { scope: 'worker' },
  ],
  context: async ({ sharedContext }, use) => {
    await use(sharedContext);
  },
  page: async ({ sharedContext }, use) => {
    const page = await sharedContext.newPage();
    await use(page);
    // The next test's tab starts with a new sessionStorage; the site's storage is emptied here.
    await newVisit(page);
    await page.close();
  },
});
