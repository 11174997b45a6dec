import type { Locator, Page } from '@playwright/test';

/**
 * Reads a screenshot of an element in the page: the number of distinct colours it shows
 * (coarsely, 4 bits a channel), or the colours at some CSS-pixel points, one after another. The PNG is decoded from its
 * bytes, not fetched as a data: URL, which the site's policy (connect-src) forbids.
 */
async function readScreenshot(
  page: Page,
  target: Locator,
  at?: readonly (readonly [number, number])[],
): Promise<number[]> {
  const png = await target.screenshot();
  return page.evaluate(
    async ([base64, points]) => {
      const bytes = Uint8Array.from(atob(base64), (char) => char.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const context = canvas.getContext('2d');
      if (!context) return [];
      context.drawImage(bitmap, 0, 0);
      // One read of the whole image (a read per point makes Chromium warn on the console).
      const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
      if (points)
        return points.flatMap(([x, y]) => {
          const [column, row] = [Math.round(x), Math.round(y)];
          if (column < 0 || row < 0 || column >= bitmap.width || row >= bitmap.height)
            return [0, 0, 0];
          const i = 4 * (row * bitmap.width + column);
          return [data[i]!, data[i + 1]!, data[i + 2]!];
        });
      const colours = new Set<number>();
      for (let i = 0; i < data.length; i += 4) {
        colours.add(((data[i]! >> 4) << 8) | ((data[i + 1]! >> 4) << 4) | (data[i + 2]! >> 4));
      }
      return [colours.size];
    },
    [png.toString('base64'), at ?? null] as const,
  );
}

/** How many distinct colours an element shows on screen: a blank canvas gives 1 or 2, a scene many. */
export async function distinctColours(page: Page, target: Locator): Promise<number> {
  return (await readScreenshot(page, target))[0] ?? 0;
}

/** The colour [r, g, b] at a CSS-pixel point of an element, read from a screenshot of it. */
export function colourAt(page: Page, target: Locator, x: number, y: number): Promise<number[]> {
  return readScreenshot(page, target, [[x, y]]);
}

/** The colours [r, g, b] at several CSS-pixel points of an element, from one screenshot. */
export async function coloursAt(
  page: Page,
  target: Locator,
  points: readonly (readonly [number, number])[],
): Promise<number[][]> {
  const flat = await readScreenshot(page, target, points);
  return points.map((_, i) => flat.slice(3 * i, 3 * i + 3));
}
