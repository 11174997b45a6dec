/**
 * axe-core on a page, in the time a test can afford. KaTeX's visual layer (`.katex-html`, hidden
 * from assistive technology, which reads the MathML beside it) is thousands of nested spans, and
 * axe's colour-contrast rule took 25 s on the largest slide because of it (7.9 s without). So that
 * layer is left out of axe, and what contrast it could fail on instead is checked directly: every
 * formula has its surrounding text's colour and no background of its own, so axe's verdict on the
 * surrounding text holds for the formula too.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';

export async function accessibilityViolations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).exclude('.katex-html').analyze();
  const found = results.violations.map((v) => `${v.id}: ${v.help} (${v.nodes.length})`);
  const recoloured = await page.evaluate(() => {
    const odd: string[] = [];
    for (const formula of document.querySelectorAll('.katex-html')) {
      const host = formula.closest('.katex')?.parentElement;
      if (!host) continue;
      const expected = getComputedStyle(host).color;
      for (const element of [formula, ...formula.querySelectorAll('*')]) {
        const style = getComputedStyle(element);
        const background = style.backgroundColor;
        if (
          style.color !== expected ||
          (background !== 'rgba(0, 0, 0, 0)' && background !== 'transparent')
        )
          odd.push(`${element.className}: ${style.color} on ${background} (text ${expected})`);
      }
    }
    return odd.slice(0, 5);
  });
  return [...found, ...recoloured.map((r) => `katex colour: ${r}`)];
}
