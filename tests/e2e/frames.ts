import type { Page } from '@playwright/test';

/**
 * Waits until the page has drawn two more animation frames. A demo renders once per frame after a
 * change, so readouts read after this show the change just made.
 */
export async function afterRender(page: Page): Promise<void> {
  await page.evaluate(
    () => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))),
  );
}
