/**
 * KaTeX's style sheet, which every slide loads, cut down to what the lesson's formulas use. Every
 * formula is typeset at build time (vite-plugins/slide-text.ts), so the classes KaTeX wrote are all known
 * before the sheet is bundled:
 *
 * - each font only as woff2 (every browser the site supports reads it; the woff and ttf copies
 *   cost about 0.5 KB gzip once their URLs are hashed);
 * - no @font-face for the families of UNUSED_KATEX_FONTS (about 1 KB more);
 * - in the build, no rule whose selectors all name a class that no formula has (`\cancel`,
 *   `\overbrace`, most of the 121 size-change pairs…): the sheet goes from 7.2 to about 5 KB gzip.
 *
 * The cut happens before Vite resolves the URLs, so the dropped font files are not built either,
 * and before the file is hashed, so a formula that brings a new class changes the file's name.
 */
import { existsSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { transform, type Selector } from 'lightningcss';
import type { Plugin } from 'vite';
import { readSlideText } from './slide-text.ts';

/** KaTeX font families no formula of the lesson uses, and the classes that would ask for them. */
export const UNUSED_KATEX_FONTS: Readonly<Record<string, string>> = {
  KaTeX_Caligraphic: 'mathcal',
  KaTeX_Fraktur: 'mathfrak',
  KaTeX_SansSerif: 'mathsf',
  KaTeX_Script: 'mathscr',
  KaTeX_Typewriter: 'mathtt',
};

const KATEX_CSS = /[\\/]katex[\\/]dist[\\/]katex(\.min)?\.css$/;

/** Every class named in the `class` attributes of some HTML. */
export function classesIn(html: string, into = new Set<string>()): Set<string> {
  for (const match of html.matchAll(/class="([^"]*)"/g)) {
    for (const name of (match[1] ?? '').split(/\s+/)) if (name) into.add(name);
  }
  return into;
}

/** The classes of every slide's text, both languages (`src/slides/<slug>/text.md`). */
export function slideTextClasses(root: string): Set<string> {
  const folder = resolve(root, 'src/slides');
  const classes = new Set<string>();
  for (const entry of readdirSync(folder, { withFileTypes: true })) {
    if (!entry.isDirectory()) continue;
    const file = resolve(folder, entry.name, 'text.md');
    if (!existsSync(file)) continue;
    const text = readSlideText(file);
    classesIn(text.pt, classes);
    classesIn(text.en, classes);
  }
  return classes;
}

/**
 * `css` without the style rules none of whose selectors can match: a selector is kept when every
 * class in it (outside `:not()` and the like, which are kept as they are) is in `used`. Other
 * rules (@font-face, @keyframes…) are left alone.
 */
export function withoutUnusedRules(css: string, used: ReadonlySet<string>): string {
  const matchable = (selector: Selector) =>
    selector.every((part) => part.type !== 'class' || used.has(part.name));
  return transform({
    filename: 'katex.css',
    code: Buffer.from(css),
    minify: true,
    visitor: {
      Rule: {
        style(rule) {
          const selectors = rule.value.selectors.filter(matchable);
          if (selectors.length === 0) return [];
          rule.value.selectors = selectors;
          return rule;
        },
      },
    },
  }).code.toString();
}

/**
 * The plugin. `classesInUse` gives the classes the build's formulas have (read once per build);
 * the dev server serves the sheet with only the font cuts, so a formula added while it runs finds
 * its rules. If a formula starts using a family of UNUSED_KATEX_FONTS, the build fails and says
 * which.
 */
export function katexTrimmed(classesInUse: () => Set<string>): Plugin {
  const dropped = Object.keys(UNUSED_KATEX_FONTS).join('|');
  let build = false;
  return {
    name: 'katex-trimmed',
    enforce: 'pre',
    configResolved(config) {
      build = config.command === 'build';
    },
    transform(code, id) {
      if (!KATEX_CSS.test(id.split('?')[0] ?? '')) return null;
      const fonts = code
        .replace(
          new RegExp(`@font-face\\{[^}]*font-family:\\s*"?(?:${dropped})"?[;}][^}]*\\}?`, 'g'),
          '',
        )
        .replace(/,\s*url\([^)]*\.(?:woff|ttf)\)\s*format\("(?:woff|truetype)"\)/g, '');
      return build ? withoutUnusedRules(fonts, classesInUse()) : fonts;
    },
    writeBundle(_options, bundle) {
      for (const file of Object.values(bundle)) {
        if (file.type !== 'asset' || !file.fileName.endsWith('.html')) continue;
        const html = String(file.source);
        for (const [family, className] of Object.entries(UNUSED_KATEX_FONTS)) {
          if (new RegExp(`class="[^"]*\\b${className}\\b`).test(html)) {
            this.error(
              `${file.fileName} uses \\${className} (${family}): remove it from UNUSED_KATEX_FONTS in vite-plugins/katex-css.ts`,
            );
          }
        }
      }
    },
  };
}
