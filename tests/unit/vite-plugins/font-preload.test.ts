import { describe, expect, it } from 'vitest';
import { katexFontPreload, katexFontsOf } from '../../../vite-plugins/font-preload';
import { renderMath } from '../../../vite-plugins/slide-text';

type Handler = (
  html: string,
  context: { path: string; bundle?: Record<string, unknown> },
) => string;

function handler(base = '/'): Handler {
  const plugin = katexFontPreload();
  (plugin.configResolved as (config: { base: string }) => void)({ base });
  return (plugin.transformIndexHtml as { handler: Handler }).handler;
}

const BUNDLE = Object.fromEntries(
  [
    'assets/KaTeX_Main-Regular-B22Nviop.woff2',
    'assets/KaTeX_Main-Bold-Cx986IdX.woff2',
    'assets/KaTeX_Main-BoldItalic-DxDJ3AOS.woff2',
    'assets/KaTeX_Math-Italic-t53AETM-.woff2',
    'assets/KaTeX_Size1-Regular-mCD8mA8B.woff2',
    'assets/core-CQMjMe2m.js',
  ].map((file) => [file, {}]),
);

const PAGE = (body: string) =>
  `<head><meta charset="utf-8" /><link rel="stylesheet" crossorigin href="/assets/site.css"></head><body>${body}</body>`;

describe('the KaTeX fonts a page preloads', () => {
  it('reads them from the classes KaTeX writes', () => {
    expect(katexFontsOf(renderMath('1 + 2', false))).toEqual(['Main-Regular']);
    expect(katexFontsOf(renderMath('x + y', false))).toEqual(['Main-Regular', 'Math-Italic']);
    expect(katexFontsOf(renderMath('\\mathbf{v}', false))).toEqual(['Main-Regular', 'Main-Bold']);
    expect(katexFontsOf(renderMath('\\mathit{q}', false))).toContain('Main-Italic');
    expect(katexFontsOf(renderMath('\\boldsymbol{q}', false))).toContain('Math-BoldItalic');
    expect(katexFontsOf(renderMath('\\mathbb{R}', false))).toContain('AMS-Regular');
    // Delimiters a size up are set in the Size fonts (taller ones are drawn as SVG).
    expect(katexFontsOf(renderMath('\\bigl( x \\bigr)', false))).toContain('Size1-Regular');
    expect(katexFontsOf(renderMath('\\begin{pmatrix}a&b\\\\c&d\\end{pmatrix}', true))).toContain(
      'Size3-Regular',
    );
    expect(katexFontsOf(renderMath('\\Bigg( x \\Bigg)', false))).toContain('Size4-Regular');
    expect(katexFontsOf(renderMath('\\sum_i x_i', true))).toContain('Size2-Regular');
  });

  it('asks for nothing on a page without formulas', () => {
    expect(katexFontsOf('<p class="size1 delimsizing mathnormal">text</p>')).toEqual([]);
  });

  it('adds one preload per font file before the first style sheet, under the base', () => {
    const html = PAGE(renderMath('\\mathbf{v} = x', false));
    const out = handler('/aula/')(html, { path: '/slides/a/index.html', bundle: BUNDLE });
    const links = [...out.matchAll(/<link rel="preload" href="([^"]+)" as="font"[^>]*>/g)];
    expect(links.map((m) => m[1])).toEqual([
      '/aula/assets/KaTeX_Main-Regular-B22Nviop.woff2',
      '/aula/assets/KaTeX_Main-Bold-Cx986IdX.woff2',
      '/aula/assets/KaTeX_Math-Italic-t53AETM-.woff2',
    ]);
    expect(links.every((m) => m[0].includes('type="font/woff2" crossorigin'))).toBe(true);
    expect(out.indexOf('rel="preload"')).toBeLessThan(out.indexOf('rel="stylesheet"'));
  });

  it('skips fonts with no file (inlined into the style sheet) and pages with none', () => {
    // Vite inlines KaTeX_Size3 (under 4 KB) into the style sheet: no file in the bundle.
    const matrix = PAGE(renderMath('\\begin{pmatrix}a&b\\\\c&d\\end{pmatrix}', true));
    const out = handler()(matrix, { path: '/slides/a/index.html', bundle: BUNDLE });
    expect(out).toContain('KaTeX_Main-Regular');
    expect(out).not.toContain('Size3');
    const plain = PAGE('<p>no formula</p>');
    expect(handler()(plain, { path: '/index.html', bundle: BUNDLE })).toBe(plain);
    // The dev server has no bundle: the page is left as it is.
    expect(handler()(matrix, { path: '/slides/a/index.html' })).toBe(matrix);
  });
});
