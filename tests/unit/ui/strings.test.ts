import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseSlideText } from '../../../build/slide-text';
import { parts, slides } from '../../../src/slides/manifest';
import { STRINGS } from '../../../src/ui/strings';

const root = resolve(import.meta.dirname, '../../..');

describe('translations', () => {
  it('every interface string exists, non-empty, in pt-BR and English', () => {
    for (const [key, text] of Object.entries(STRINGS)) {
      expect(text.pt.trim(), `${key} (pt)`).not.toBe('');
      expect(text.en.trim(), `${key} (en)`).not.toBe('');
    }
  });

  it('every part and slide has its title and summary in both languages', () => {
    for (const item of [...parts, ...slides]) {
      expect(item.title.pt.trim()).not.toBe('');
      expect(item.title.en.trim()).not.toBe('');
      expect(item.summary.pt.trim()).not.toBe('');
      expect(item.summary.en.trim()).not.toBe('');
      expect(item.title.pt).not.toBe(item.title.en);
    }
  });

  it('every slide has its prose in both languages (text.md), and a folder per manifest row', () => {
    const folders = readdirSync(resolve(root, 'src/slides'), { withFileTypes: true })
      .filter((entry) => entry.isDirectory())
      .map((entry) => entry.name);
    expect(folders.sort()).toEqual(slides.map((s) => s.slug).sort());
    for (const slide of slides) {
      const file = resolve(root, 'src/slides', slide.slug, 'text.md');
      const text = parseSlideText(readFileSync(file, 'utf8'), file);
      expect(text.pt.length).toBeGreaterThan(200);
      expect(text.en.length).toBeGreaterThan(200);
    }
  });

  it('strings written in code for both languages are not left in one language', () => {
    // Bilingual literals in the slides: { pt: '…', en: '…' } pairs must differ (a copy-paste left
    // untranslated is the commonest miss).
    for (const slide of slides) {
      const source = readFileSync(resolve(root, 'src/slides', slide.slug, 'main.ts'), 'utf8');
      for (const match of source.matchAll(/pt: '([^']{12,})',\s*en: '([^']+)'/g)) {
        expect(match[1], `untranslated in ${slide.slug}`).not.toBe(match[2]);
      }
    }
  });
});
