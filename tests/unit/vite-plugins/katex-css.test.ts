import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  classesIn,
  katexTrimmed,
  slideTextClasses,
  withoutUnusedRules,
} from '../../../vite-plugins/katex-css';
import { renderMath } from '../../../vite-plugins/slide-text';

const root = resolve(import.meta.dirname, '../../..');
const KATEX_CSS = resolve(root, 'node_modules/katex/dist/katex.min.css');

type Transform = (code: string, id: string) => string | null;

function plugin(command: 'build' | 'serve', classes = new Set(['katex'])) {
  const p = katexTrimmed(() => classes);
  (p.configResolved as (config: { command: string }) => void)({ command });
  return p.transform as unknown as Transform;
}

describe('withoutUnusedRules', () => {
  it('drops a rule only when none of its selectors can match, and keeps what is not a style rule', () => {
    const css =
      '@font-face{font-family:A;src:url(a.woff2)}' +
      '.katex .used{color:red}' +
      '.katex .unused{color:blue}' +
      '.katex .used,.katex .unused.used{margin:0}' +
      '.katex .a.b{top:0}' +
      'body{counter-reset:x}' +
      '.katex .used:not(.unused){left:0}';
    const out = withoutUnusedRules(css, new Set(['katex', 'used', 'a']));
    expect(out).toContain('@font-face');
    expect(out).toContain('.katex .used{color:red}');
    expect(out).not.toContain('color:#00f');
    expect(out).not.toContain('blue');
    // The list keeps the selector that can match, and only it.
    expect(out).toMatch(/\.katex \.used\{margin:0\}/);
    // A compound needs all its classes: b is unused.
    expect(out).not.toContain('top:0');
    expect(out).toContain('counter-reset');
    // Inside :not() an unused class does not stop a match.
    expect(out).toContain(':not(.unused)');
  });

  it('keeps the rules a formula needs and drops those of constructions the lesson never writes', () => {
    const css = readFileSync(KATEX_CSS, 'utf8');
    const used = classesIn(renderMath('\\frac{a}{b} + x^2', true));
    const out = withoutUnusedRules(css, used);
    expect(out).toContain('.katex .mfrac .frac-line');
    expect(out).toContain('.katex .msupsub');
    expect(out).toContain('.katex-display');
    expect(out).not.toContain('.cancel-pad');
    expect(out).not.toContain('.overbrace');
    expect(out.length).toBeLessThan(css.length / 2);
  });
});

describe('slideTextClasses', () => {
  it("reads the classes of every slide's formulas, in both languages", () => {
    const classes = slideTextClasses(root);
    for (const name of ['katex', 'katex-display', 'mathnormal', 'mfrac', 'mtable', 'delimsizing'])
      expect(classes).toContain(name);
    expect(classes).not.toContain('cancel-pad');
  });
});

describe('the katex-trimmed plugin', () => {
  const css = readFileSync(KATEX_CSS, 'utf8');
  const id = '/x/node_modules/katex/dist/katex.min.css';

  it('leaves other files alone', () => {
    expect(plugin('build')('.a{color:red}', '/x/src/ui/site.css')).toBeNull();
  });

  it('keeps woff2 only and no unused family, in the dev server and the build', () => {
    for (const command of ['serve', 'build'] as const) {
      const out = plugin(command)(css, id) ?? '';
      expect(out).toContain('KaTeX_Main-Regular.woff2');
      expect(out).not.toMatch(/\.woff\)|\.ttf\)/);
      expect(out).toMatch(/@font-face\{[^}]*KaTeX_Main/);
      expect(out).not.toMatch(/@font-face\{[^}]*KaTeX_(Caligraphic|Typewriter)/);
    }
  });

  it('drops unused rules in the build only', () => {
    expect(plugin('serve')(css, id)).toContain('.cancel-pad');
    const built = plugin('build', new Set(['katex', 'mfrac']))(css, id) ?? '';
    expect(built).not.toContain('.cancel-pad');
    expect(built).toContain('.katex .mfrac');
  });
});
