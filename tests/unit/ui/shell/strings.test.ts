import { readdirSync, readFileSync, statSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseSlideText } from '../../../../vite-plugins/slide-text';
import { parts, slides } from '../../../../src/slides/manifest';
import { STRINGS } from '../../../../src/ui/shell/strings';

const root = resolve(import.meta.dirname, '../../../..');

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

/** Every .ts file under a folder. */
function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = resolve(dir, name);
    if (statSync(path).isDirectory()) return sources(path);
    return name.endsWith('.ts') ? [path] : [];
  });
}

/** The text a reader sees in converted HTML: no tags, no code, no formula source. */
function visibleText(html: string): string {
  return html
    .replace(/<code>[\s\S]*?<\/code>/g, ' ')
    .replace(/<annotation[\s\S]*?<\/annotation>/g, ' ')
    .replace(/<[^>]*>/g, ' ')
    .replace(/&quot;/g, '"')
    .replace(/&#39;/g, "'");
}

/** The site's Portuguese spelled one way (the words at fault, each with what to write). */
const PORTUGUESE_RULES: readonly [RegExp, string][] = [
  [/(?<!\p{L})vetor(?:es)? (?:coluna|linha)(?!\p{L})/iu, 'vetores-coluna / vetores-linha'],
  [
    /(?<!\p{L})(?:o|os|do|dos|no|nos|ao|aos|pelo|pelos|um|uns|num|este|estes|esse|esses|primeiro|segundo|terceiro|quarto|último)\s+componentes?(?!\p{L})/iu,
    'a componente (feminine)',
  ],
  [/(?<!\p{L})sen(?!\p{L})/u, 'sin, as on the slides and in the lecture'],
];

/** A bilingual string literal in code, `pt: '…'` or `en: '…'` (its text in group 1). */
const PT_LITERAL = /\bpt: '((?:[^'\\\n]|\\.)*)'/g;
const EN_LITERAL = /\ben: '((?:[^'\\\n]|\\.)*)'/g;

describe('the site’s wording', () => {
  // Every piece of text a reader sees, by where it comes from, in each language.
  const texts: { where: string; pt: string; en: string }[] = [];
  const prose = [
    ...slides.map((slide) => resolve(root, 'src/slides', slide.slug, 'text.md')),
    resolve(root, 'src/playground/text.md'),
  ];
  for (const file of prose) {
    const text = parseSlideText(readFileSync(file, 'utf8'), file);
    texts.push({ where: file, pt: visibleText(text.pt), en: visibleText(text.en) });
  }
  for (const item of [...parts, ...slides]) {
    texts.push({ where: `manifest: ${item.title.en}`, pt: item.title.pt, en: item.title.en });
    texts.push({ where: `manifest: ${item.title.en}`, pt: item.summary.pt, en: item.summary.en });
  }
  for (const [key, text] of Object.entries(STRINGS)) texts.push({ where: key, ...text });
  for (const page of ['index.html']) {
    const html = readFileSync(resolve(root, page), 'utf8').replace(/<head>[\s\S]*?<\/head>/, '');
    // Each language's elements; the prose of both is checked for quotes, the Portuguese for words.
    const pt = [...html.matchAll(/<(\w+)[^>]*data-lang="pt"[^>]*>([\s\S]*?)<\/\1>/g)];
    const en = [...html.matchAll(/<(\w+)[^>]*data-lang="en"[^>]*>([\s\S]*?)<\/\1>/g)];
    texts.push({
      where: page,
      pt: pt.map((m) => visibleText(m[2] ?? '')).join(' '),
      en: en.map((m) => visibleText(m[2] ?? '')).join(' '),
    });
  }
  // The pages generated besides the slides (the playground) have their words in vite.config.ts.
  for (const file of [...sources(resolve(root, 'src')), resolve(root, 'vite.config.ts')]) {
    const source = readFileSync(file, 'utf8');
    const literals = (pattern: RegExp) =>
      [...source.matchAll(pattern)].map((m) => m[1]).join(' | ');
    texts.push({ where: file, pt: literals(PT_LITERAL), en: literals(EN_LITERAL) });
  }

  it('spells the Portuguese one way: vetores-coluna, a componente, sin', () => {
    for (const { where, pt } of texts) {
      for (const [rule, write] of PORTUGUESE_RULES) {
        expect(rule.exec(pt)?.[0], `${where}: write ${write}`).toBeUndefined();
      }
    }
  });

  it('writes curly quotes in prose, in both languages', () => {
    for (const { where, pt, en } of texts) {
      for (const text of [pt, en]) {
        expect(/.{0,30}["'].{0,30}/.exec(text.replace(/\\'/g, "'"))?.[0], where).toBeUndefined();
      }
    }
  });
});
