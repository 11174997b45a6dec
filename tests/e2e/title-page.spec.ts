import { expect, test, type Page } from '@playwright/test';
import { parts, slidePath, slides } from '../../src/slides/manifest';
import { openWatched } from './console';

/** The lecture's errata (CURRICULUM.md) in order, each with the slides it concerns. */
const ERRATA_SLIDES = [
  ['euler-sequences'],
  ['commutativity'],
  ['euler-matrices', 'quaternion-to-matrix', 'equivalences'],
  ['quaternion-product'],
  ['quaternion-to-axis-angle'],
  ['hyperspheres'],
  ['unit-quaternions'],
];

/** The list of corrections in the page's language links each one to its slides, by their titles. */
async function expectErrataLinked(page: Page, lang: 'pt' | 'en') {
  const items = page.locator(`ol.errata[data-lang="${lang}"] > li`);
  await expect(items).toHaveCount(ERRATA_SLIDES.length);
  for (const [i, slugs] of ERRATA_SLIDES.entries()) {
    const links = items.nth(i).locator('a');
    await expect(links).toHaveText(
      slugs.map((slug) => slides.find((s) => s.slug === slug)?.title[lang] ?? slug),
    );
    for (const [k, slug] of slugs.entries()) {
      await expect(links.nth(k)).toHaveAttribute('href', `./slides/${slug}/`);
    }
  }
}

test.describe('title page', () => {
  test('renders the lesson in pt-BR with no console error or warning', async ({ page }) => {
    const problems = await openWatched(page, './');
    await expect(page.locator('html')).toHaveAttribute('lang', 'pt-BR');
    await expect(page.locator('h1 [data-lang="pt"]')).toHaveText('Rotações e quatérnios');
    await expect(page.locator('h1 [data-lang="en"]')).toBeHidden();
    await expect(page.locator('.toc-part')).toHaveCount(parts.length);
    for (const part of parts) {
      await expect(page.getByRole('heading', { name: part.title.pt })).toBeVisible();
    }
    await expect(page.locator('.toc-slides a')).toHaveCount(slides.length);
    for (const slide of slides) {
      const link = page
        .locator('.toc-slides')
        .getByRole('link', { name: slide.title.pt, exact: true });
      await expect(link).toBeVisible();
    }
    await expect(page.locator('.credits')).toContainText('Marcel P. Jackowski');
    await expectErrataLinked(page, 'pt');
    // The stylesheet really applied (a broken asset path would leave the browser's defaults).
    const cardBorder = await page
      .locator('.toc-part')
      .first()
      .evaluate((el) => getComputedStyle(el).borderTopStyle);
    expect(cardBorder).toBe('solid');
    expect(problems).toEqual([]);
  });

  test('switches to English, and is remembered', async ({ page }) => {
    const problems = await openWatched(page, './?lang=en');
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(page.locator('h1 [data-lang="en"]')).toHaveText('Rotations and quaternions');
    await expect(page).toHaveTitle('Rotations and quaternions — an interactive lesson');
    expect(await page.locator('main').innerText()).not.toContain('Conteúdo');
    for (const part of parts) {
      await expect(page.getByRole('heading', { name: part.title.en })).toBeVisible();
    }
    await expectErrataLinked(page, 'en');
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

  test('every slide and the playground link to the conventions, and the link lands on them', async ({
    page,
    request,
    baseURL,
  }) => {
    const home = new URL('./', baseURL);
    for (const path of [...slides.map((s) => slidePath(s.slug)), 'playground/']) {
      const url = new URL(path, home);
      const html = await (await request.get(url.href)).text();
      const href = /<a class="conventions-link" href="([^"]+)"/.exec(html)?.[1];
      expect(href, path).toBeDefined();
      expect(new URL(href ?? '', url).href, path).toBe(new URL('#convencoes', home).href);
    }
    await page.goto(`./${slidePath('hyperspheres')}?lang=en`);
    await page.locator('.slide-header').getByRole('link', { name: 'Conventions' }).click();
    await expect(page).toHaveURL(/\/#convencoes$/);
    await expect(page.locator('#convencoes')).toBeInViewport();
    const heading = page.locator('#conventions-heading [data-lang="en"]');
    await expect(heading).toHaveText('Conventions used throughout the site');
    await expect(heading).toBeVisible();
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
