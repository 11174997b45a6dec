/**
 * `<link rel="preload">` for the KaTeX fonts a page's formulas use, so they download beside the
 * style sheets. Without it the browser finds a font only when its first layout meets a formula,
 * after KaTeX's style sheet has arrived; the fonts then land while the page's module runs, and the
 * whole page (thousands of KaTeX boxes) is laid out again. KaTeX's fonts are `font-display: block`,
 * so the formulas also stay invisible one round trip longer on a real network.
 *
 * Which fonts a page uses is read from the classes KaTeX wrote, by the rules of its style sheet
 * (`katex.css`). The end-to-end test `preloads exactly the KaTeX fonts…` (tests/e2e/fonts.spec.ts)
 * checks the result against the fonts the browser loads, on every page in both languages: a font
 * preloaded and not used makes the browser warn, one used and not preloaded is the late layout.
 */
import type { Plugin } from 'vite';

/**
 * KaTeX's font files (`KaTeX_<name>-<hash>.woff2`), each with the class sets that ask for it: one
 * element carrying every class of a set. The first has the empty set: `.katex` itself is set in
 * KaTeX_Main, so every formula asks for it.
 */
const FONT_CLASSES: readonly (readonly [
  font: string,
  classSets: readonly (readonly string[])[],
])[] = [
  ['Main-Regular', [[]]],
  ['Main-Bold', [['mathbf'], ['textbf']]],
  ['Main-Italic', [['mathit'], ['textit']]],
  ['Math-Italic', [['mathnormal']]],
  ['Math-BoldItalic', [['boldsymbol']]],
  ['AMS-Regular', [['amsrm'], ['mathbb'], ['textbb']]],
  ['Size1-Regular', [['delimsizing', 'size1'], ['delim-size1'], ['small-op']]],
  ['Size2-Regular', [['delimsizing', 'size2'], ['large-op']]],
  ['Size3-Regular', [['delimsizing', 'size3']]],
  ['Size4-Regular', [['delimsizing', 'size4'], ['delim-size4']]],
];

/** The KaTeX fonts (`Main-Regular`, `Size1-Regular`…) the formulas of a page's HTML ask for. */
export function katexFontsOf(html: string): string[] {
  if (!/class="katex"/.test(html)) return [];
  const classLists = new Set<string>();
  for (const match of html.matchAll(/class="([^"]*)"/g)) classLists.add(match[1] ?? '');
  const elements = [...classLists].map((list) => new Set(list.split(/\s+/)));
  return FONT_CLASSES.filter(([, sets]) =>
    sets.some((set) => elements.some((classes) => set.every((c) => classes.has(c)))),
  ).map(([font]) => font);
}

/**
 * Adds the preloads to every built page, before its style sheets. Fonts Vite inlined into the
 * style sheet (under 4 KB: Size3) have no file and need none. The dev server is left alone.
 */
export function katexFontPreload(): Plugin {
  let base = '/';
  return {
    name: 'katex-font-preload',
    apply: 'build',
    configResolved(config) {
      base = config.base;
    },
    transformIndexHtml: {
      order: 'post',
      handler(html, context) {
        const files = Object.keys(context.bundle ?? {});
        const links = katexFontsOf(html).flatMap((font) => {
          const file = files.find((name) =>
            new RegExp(`(^|/)KaTeX_${font}-[\\w-]+\\.woff2$`).test(name),
          );
          return file
            ? [`<link rel="preload" href="${base}${file}" as="font" type="font/woff2" crossorigin>`]
            : [];
        });
        const sheet = html.search(/<link rel="stylesheet"/);
        if (links.length === 0 || sheet < 0) return html;
        return `${html.slice(0, sheet)}${links.join('\n    ')}\n    ${html.slice(sheet)}`;
      },
    },
  };
}
