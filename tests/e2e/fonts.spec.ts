/**
 * The KaTeX fonts each page preloads (build/font-preload.ts) are the ones its formulas use: read
 * from the fonts the browser loads for the page's own HTML and style sheets, in each language.
 */
import { expect, test } from '@playwright/test';
import { slides, slidePath } from '../../src/slides/manifest';

const PAGES = ['./', './playground/', ...slides.map((slide) => `./${slidePath(slide.slug)}`)];

test('preloads exactly the KaTeX fonts the formulas of each page use, in both languages', async ({
  page,
}) => {
  test.setTimeout(120_000);
  // The page's modules are kept out: what they build (a demo's labels) may ask for more fonts,
  // later; the preloads are for the text the HTML brings. boot.js still picks the language.
  await page.route(/\/assets\/.*\.js$/, (route) => route.abort());
  for (const path of PAGES) {
    for (const lang of ['pt', 'en']) {
      await page.goto(`${path}?lang=${lang}`);
      const { preloaded, used } = await page.evaluate(async () => {
        await new Promise(requestAnimationFrame);
        await document.fonts.ready;
        const weight = (w: string) => ({ normal: '400', bold: '700' })[w] ?? w;
        const key = (family: string, w: string, style: string) =>
          `${family.replace(/["']/g, '')}/${weight(w)}/${style}`;
        // Each @font-face of the style sheets, by family, weight and style, to its file.
        const files = new Map<string, string>();
        for (const sheet of document.styleSheets) {
          for (const rule of sheet.cssRules) {
            if (!(rule instanceof CSSFontFaceRule)) continue;
            const style = rule.style;
            const url = /url\("?([^")]+)"?\)/.exec(style.getPropertyValue('src'))?.[1];
            const k = key(
              style.getPropertyValue('font-family'),
              style.getPropertyValue('font-weight') || '400',
              style.getPropertyValue('font-style') || 'normal',
            );
            if (url) files.set(k, url);
          }
        }
        const used = [...document.fonts]
          .filter((face) => face.status === 'loaded')
          .map((face) => files.get(key(face.family, face.weight, face.style)))
          // Fonts inlined into the style sheet (data: URLs) have no file to preload.
          .filter((url): url is string => url !== undefined && !url.startsWith('data:'))
          .map((url) => new URL(url, document.baseURI).pathname);
        const preloaded = [
          ...document.querySelectorAll<HTMLLinkElement>('link[rel="preload"][as="font"]'),
        ].map((link) => new URL(link.href).pathname);
        return { preloaded: preloaded.sort(), used: [...new Set(used)].sort() };
      });
      expect(preloaded, `${path} in ${lang}`).toEqual(used);
    }
  }
});
