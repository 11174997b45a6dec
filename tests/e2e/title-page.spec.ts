import { expect, test } from '@playwright/test';
import { parts, slides } from '../../src/slides/manifest';
import { watchConsole } from './console';

test.describe('title page', () => {
  test('renders the lesson in pt-BR with no console error or warning', async ({ page }) => {
    const problems = watchConsole(page);
    await page.goto('./');
    await expect(page.locator('html')).toHaveAttribute('lang', 'pt-BR');
    await expect(page.locator('h1 [data-lang="pt"]')).toHaveText('Rotações e quatérnios');
    await expect(page.locator('h1 [data-lang="en"]')).toBeHidden();
    await expect(page.locator('.toc-part')).toHaveCount(parts.length);
    for (const part of parts) {
      await expect(page.getByRole('heading', { name: part.title.pt })).toBeVisible();
    }
    await expect(page.locator('.toc-slides a')).toHaveCount(slides.length);
    for (const slide of slides) {
      await expect(page.getByRole('link', { name: slide.title.pt, exact: true })).toBeVisible();
    }
    await expect(page.locator('.credits')).toContainText('Marcel P. Jackowski');
    // The stylesheet really applied (a broken asset path would leave the browser's defaults).
    const cardBorder = await page
      .locator('.toc-part')
      .first()
      .evaluate((el) => getComputedStyle(el).borderTopStyle);
    expect(cardBorder).toBe('solid');
    expect(problems).toEqual([]);
  });

  test('switches to English, and is remembered', async ({ page }) => {
    const problems = watchConsole(page);
    await page.goto('./?lang=en');
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(page.locator('h1 [data-lang="en"]')).toHaveText('Rotations and quaternions');
    await expect(page).toHaveTitle('Rotations and quaternions — an interactive lesson');
    expect(await page.locator('main').innerText()).not.toContain('Conteúdo');
    for (const part of parts) {
      await expect(page.getByRole('heading', { name: part.title.en })).toBeVisible();
    }
    await page.getByRole('button', { name: 'PT', exact: true }).click();
    await expect(page.locator('h1 [data-lang="pt"]')).toBeVisible();
    await page.goto('./');
    await expect(page.locator('html')).toHaveAttribute('lang', 'pt-BR');
    expect(problems).toEqual([]);
  });

  test('every link resolves', async ({ page, request }) => {
    await page.goto('./');
    const hrefs = await page
      .locator('a[href]')
      .evaluateAll((links) => links.map((a) => (a as HTMLAnchorElement).href));
    for (const href of hrefs) {
      const url = new URL(href);
      if (url.origin !== new URL(page.url()).origin) {
        expect(url.protocol, href).toBe('https:');
        continue;
      }
      const response = await request.get(href);
      expect(response.status(), href).toBe(200);
      if (url.hash) {
        await page.goto(href);
        await expect(page.locator(`[id="${decodeURIComponent(url.hash.slice(1))}"]`)).toHaveCount(
          1,
        );
      }
    }
  });

  test('is readable on a phone', async ({ page }) => {
    await page.setViewportSize({ width: 360, height: 740 });
    await page.goto('./');
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
  });
});
