import type { Locator, Page } from '@playwright/test';

/**
 * How many distinct colours an element shows on screen: its screenshot is decoded in the page and
 * counted (coarsely, 4 bits a channel). A blank canvas gives 1 or 2; a drawn scene, many.
 */
export async function distinctColours(page: Page, target: Locator): Promise<number> {
  const png = await target.screenshot();
  return page.evaluate(async (base64) => {
    // Decoded from the bytes, not fetched as a data: URL, which the site's policy (connect-src) forbids.
    const bytes = Uint8Array.from(atob(base64), (char) => char.charCodeAt(0));
    const blob = new Blob([bytes], { type: 'image/png' });
    const bitmap = await createImageBitmap(blob);
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d');
    if (!context) return 0;
    context.drawImage(bitmap, 0, 0);
    const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    const colours = new Set<number>();
    for (let i = 0; i < data.length; i += 4) {
      colours.add(((data[i]! >> 4) << 8) | ((data[i + 1]! >> 4) << 4) | (data[i + 2]! >> 4));
    }
    return colours.size;
  }, png.toString('base64'));
}
