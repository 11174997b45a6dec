import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseSlideText } from '../../../../vite-plugins/slide-text';

const root = resolve(import.meta.dirname, '../../../..');
const titlePage = readFileSync(resolve(root, 'index.html'), 'utf8');

/** The items of the title page's list of corrections in one language, as HTML. */
function errata(lang: 'pt' | 'en'): string[] {
  const list = new RegExp(`<ol class="errata" data-lang="${lang}"[^>]*>([\\s\\S]*?)</ol>`).exec(
    titlePage,
  );
  return [...(list?.[1] ?? '').matchAll(/<li>([\s\S]*?)<\/li>/g)].map((m) => m[1] ?? '');
}

describe('the title page’s list of corrections', () => {
  it('has the same corrections in both languages, each linked to the slides it concerns', () => {
    const links = (item: string) => [...item.matchAll(/href="\.\/slides\/([^/"]+)\/"/g)];
    const pt = errata('pt').map((item) => links(item).map((m) => m[1]));
    const en = errata('en').map((item) => links(item).map((m) => m[1]));
    expect(pt.length).toBeGreaterThanOrEqual(7);
    expect(en).toEqual(pt);
    for (const slugs of pt) expect(slugs.length).toBeGreaterThan(0);
  });

  it('each slide it links to points the lecture’s mistake out, in both languages', () => {
    const slugs = new Set(
      errata('pt').flatMap((item) =>
        [...item.matchAll(/href="\.\/slides\/([^/"]+)\/"/g)].map((m) => m[1] ?? ''),
      ),
    );
    for (const slug of slugs) {
      const file = resolve(root, 'src/slides', slug, 'text.md');
      const text = parseSlideText(readFileSync(file, 'utf8'), file);
      expect(text.pt, `${slug} (pt)`).toMatch(/\baula\b/);
      expect(text.en, `${slug} (en)`).toMatch(/\blecture\b/);
    }
  });
});
