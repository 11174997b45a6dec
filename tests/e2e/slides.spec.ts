/**
 * Every slide of the manifest, through the shell: it renders and draws, navigates by keys and
 * swipes, speaks both languages, embeds, keeps its state in the URL, survives bad URLs, and passes
 * axe-core.
 */
import { expect, type Page } from '@playwright/test';
import { slides } from '../../src/slides/manifest';
import { openWatched, reportCspViolations, watchConsole } from './console';
import { distinctColours } from './pixels';
import { accessibilityViolations } from './a11y';
import { newVisit, test } from './visit';

const path = (slug: string, query = '') => `./slides/${slug}/${query}`;

/** Pages whose CSP violations already reach the console (the init script is added once a page). */
const reportingCsp = new WeakSet<Page>();

async function openSlide(page: Page, slug: string, query = ''): Promise<string[]> {
  const problems = watchConsole(page);
  if (!reportingCsp.has(page)) {
    reportingCsp.add(page);
    await reportCspViolations(page);
  }
  await page.goto(path(slug, query));
  await expect(page.locator('.stage-canvas')).toBeVisible();
  return problems;
}

/**
 * The demo's text still in Portuguese once the page speaks English: accented letters or common
 * Portuguese words in what is shown, outside the bilingual spans, formulas and code.
 */
const portugueseLeft = (page: Page) =>
  page.evaluate(() => {
    const left: string[] = [];
    const demo = document.querySelector('#demo');
    if (!demo) return left;
    const walker = document.createTreeWalker(demo, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const element = node.parentElement;
      if (!element?.offsetParent) continue;
      if (element.closest('[data-lang], [hidden], .katex, textarea, pre, code, .cm-editor'))
        continue;
      const text = node.textContent ?? '';
      if (/[ãõçêáíóú]|\b(para|não|com|uma|dos|das)\b/i.test(text)) left.push(text.trim());
    }
    return left;
  });

/** The checks of a slide's walk. */
const CHECKS = 9;

for (const [index, slide] of slides.entries()) {
  test.describe(`slide ${index + 1}: ${slide.slug}`, () => {
    // One walk per slide: each check starts from a new visit (no permission, storage emptied, the
    // page loaded again) as its own test would, without paying a new test, context and cold cache
    // for each. A failure names the check (the step) that failed.
    test('renders, navigates, speaks both languages, embeds, keeps its state in the URL, survives bad URLs, presents and passes axe-core', async ({
      page,
      context,
    }) => {
      // Each check keeps the time it had as a test of its own.
      const perCheck = test.info().project.timeout;
      test.setTimeout(CHECKS * perCheck);
      /** A check of the walk, from a new visit's start (the test's page is one at first). */
      const check = (name: string, body: () => Promise<void>) =>
        test.step(
          name,
          async () => {
            await body();
            await newVisit(page);
          },
          { timeout: perCheck },
        );
      await check(
        'renders its title, text and a drawn canvas, with no console error or warning',
        async () => {
          const problems = await openSlide(page, slide.slug);
          await expect(page.locator('h1 [data-lang="pt"]')).toHaveText(slide.title.pt);
          await expect(page.locator('.slide-text [data-lang="pt"]')).toBeVisible();
          await expect(page.locator('.slide-text [data-lang="en"]')).toBeHidden();
          await expect(page.locator('.slide-text .katex').first()).toBeVisible();
          await expect
            .poll(() => distinctColours(page, page.locator('.stage-canvas')))
            .toBeGreaterThan(12);
          await expect(page.locator('body')).not.toContainText('NaN');
          expect(problems).toEqual([]);
        },
      );

      await check(
        'goes to the next and previous slide with the keys, but not from a field',
        async () => {
          await openSlide(page, slide.slug);
          const next = slides[index + 1];
          const previous = slides[index - 1];
          // A key typed into a field is the field's.
          await page.locator('.demo-controls input[type="text"]').first().press('ArrowRight');
          expect(new URL(page.url()).pathname).toContain(`/slides/${slide.slug}/`);
          if (next) {
            await page.locator('h1').click();
            await page.keyboard.press('ArrowRight');
            await page.waitForURL(`**/slides/${next.slug}/**`);
            await page.keyboard.press('PageUp');
            await page.waitForURL(`**/slides/${slide.slug}/**`);
          }
          if (previous) {
            await page.locator('h1').click();
            await page.keyboard.press('PageUp');
            await page.waitForURL(`**/slides/${previous.slug}/**`);
          }
        },
      );

      await check('a swipe goes to the neighbouring slide', async () => {
        await openSlide(page, slide.slug);
        const target = slides[index + 1] ?? slides[index - 1];
        if (!target) return;
        const direction = slides[index + 1] ? -1 : 1;
        await page.evaluate((dx) => {
          const at = (type: string, x: number) =>
            document.querySelector('.slide-text')?.dispatchEvent(
              new PointerEvent(type, {
                bubbles: true,
                pointerType: 'touch',
                clientX: x,
                clientY: 300,
              }),
            );
          at('pointerdown', 400);
          at('pointerup', 400 + dx * 200);
        }, direction);
        await page.waitForURL(`**/slides/${target.slug}/**`);
      });

      await check('speaks English with ?lang=en, and the switch is remembered', async () => {
        await openSlide(page, slide.slug, '?lang=en');
        await expect(page.locator('html')).toHaveAttribute('lang', 'en');
        await expect(page.locator('h1 [data-lang="en"]')).toHaveText(slide.title.en);
        await expect(page.locator('h1 [data-lang="pt"]')).toBeHidden();
        await expect(page).toHaveTitle(new RegExp(`^${slide.title.en}`));
        await expect(page.locator('.demo-controls')).not.toContainText(/[ãõçê]/);
        // A plain link to another slide keeps the language a link asked for.
        await page.locator('.slide-nav a').first().click();
        await expect(page.locator('html')).toHaveAttribute('lang', 'en');
        await page.goBack();
        await page.getByRole('button', { name: 'PT', exact: true }).click();
        await expect(page.locator('html')).toHaveAttribute('lang', 'pt-BR');
        await page.goto(path(slide.slug));
        await expect(page.locator('html')).toHaveAttribute('lang', 'pt-BR');
        // Switched while the demo runs, every line it wrote follows.
        await page.getByRole('button', { name: 'EN', exact: true }).click();
        await expect(page.locator('html')).toHaveAttribute('lang', 'en');
        await expect.poll(() => portugueseLeft(page)).toEqual([]);
        await page.goto(path(slide.slug));
        await expect(page.locator('html')).toHaveAttribute('lang', 'en');
      });

      await check('?embed=1 shows the demo alone', async () => {
        await openSlide(page, slide.slug, '?embed=1');
        for (const hidden of [
          '.slide-header',
          '.slide-text',
          '.slide-nav',
          '.slide-footer',
          'h1',
        ]) {
          await expect(page.locator(hidden)).toBeHidden();
        }
        await expect(page.locator('.demo-controls')).toBeVisible();
        await expect(page.locator('.open-lesson')).toBeVisible();
        await expect
          .poll(() => distinctColours(page, page.locator('.stage-canvas')))
          .toBeGreaterThan(12);
      });

      await check('a copied link reopens to the same readout', async () => {
        await context.grantPermissions(['clipboard-read', 'clipboard-write']);
        await openSlide(page, slide.slug);
        const field = page.locator('.demo-controls input[type="text"]').first();
        await field.fill('12,5');
        await field.press('Enter');
        await expect.poll(() => new URL(page.url()).search).not.toBe('');
        const readout = await page.locator('.demo-side').innerText();
        await page.getByRole('button', { name: 'Copiar link' }).click();
        await expect(page.locator('.action-status')).toHaveText('Link copiado');
        const copied = await page.evaluate(() => navigator.clipboard.readText());
        const other = await context.newPage();
        await other.goto(copied);
        await expect(other.locator('.stage-canvas')).toBeVisible();
        await expect.poll(() => other.locator('.demo-side').innerText()).toBe(readout);
        await other.close();
      });

      await check('malformed URL values show a notice and a sane state', async () => {
        const problems = await openSlide(
          page,
          slide.slug,
          '?zzz=1&j1=abc&q=0,0,0,0&seq=QQQ&el=1e999&frames=maybe',
        );
        await expect(page.locator('.url-notice')).toBeVisible();
        await expect(page.locator('.url-notice li').first()).toBeVisible();
        await expect(page.locator('body')).not.toContainText(/NaN|Infinity|undefined/);
        await expect
          .poll(() => distinctColours(page, page.locator('.stage-canvas')))
          .toBeGreaterThan(12);
        expect(problems).toEqual([]);
      });

      await check('present mode: f fills the screen with the slide, Esc leaves', async () => {
        await openSlide(page, slide.slug);
        await page.locator('h1').click();
        await page.keyboard.press('f');
        await expect(page.locator('html')).toHaveClass(/presenting/);
        await expect(page.locator('.slide-text')).toBeHidden();
        await page.keyboard.press('Escape');
        await expect(page.locator('html')).not.toHaveClass(/presenting/);
        // A visible way out too (tablets have no Esc key).
        await page.keyboard.press('f');
        await expect(page.locator('html')).toHaveClass(/presenting/);
        await page.getByRole('button', { name: 'Sair da apresentação (Esc)' }).click();
        await expect(page.locator('html')).not.toHaveClass(/presenting/);
      });

      await check('has no accessibility violations (axe-core), in both languages', async () => {
        for (const lang of ['pt', 'en']) {
          await openSlide(page, slide.slug, `?lang=${lang}`);
          expect(await accessibilityViolations(page)).toEqual([]);
        }
      });
    });
  });
}

test('present mode carries to the next slide, which paints in it from the start', async ({
  page,
}) => {
  await openSlide(page, 'rotations');
  await page.locator('h1').click();
  await page.keyboard.press('f');
  await expect(page.locator('html')).toHaveClass(/presenting/);
  // Read when the HTML is parsed, before any module runs: boot.js alone has decided by then.
  await page.addInitScript(() => {
    document.addEventListener('readystatechange', () => {
      if (document.readyState !== 'interactive') return;
      const presenting = document.documentElement.classList.contains('presenting');
      (window as { presentingAtParse?: boolean }).presentingAtParse = presenting;
    });
  });
  const atParse = () => (window as { presentingAtParse?: boolean }).presentingAtParse;
  const problems = await openSlide(page, 'representations');
  expect(await page.evaluate(atParse)).toBe(true);
  await expect(page.locator('html')).toHaveClass(/presenting/);
  await expect(page.locator('.slide-text')).toBeHidden();
  // An embedded demo never presents, even in a tab that does.
  await openSlide(page, 'representations', '?embed=1');
  expect(await page.evaluate(atParse)).toBe(false);
  await expect(page.locator('html')).not.toHaveClass(/presenting/);
  // Leaving present mode on one slide leaves it for the next.
  await openSlide(page, 'representations');
  await page.keyboard.press('Escape');
  await expect(page.locator('html')).not.toHaveClass(/presenting/);
  await openSlide(page, 'rotation-matrices');
  expect(await page.evaluate(atParse)).toBe(false);
  expect(problems).toEqual([]);
});

test.describe('representations: every field edits the one orientation', () => {
  const fields = (page: Page, group: string) => page.locator(`.${group} input`);

  test('an axis–angle typed with Enter is applied once, and every view follows', async ({
    page,
  }) => {
    await openSlide(page, 'representations');
    const axis = fields(page, 'axis-fields');
    for (const [i, value] of ['1', '0', '0'].entries()) await axis.nth(i).fill(value);
    const theta = fields(page, 'angle-field').first();
    await theta.fill('-30');
    await theta.press('Enter');
    // −30° about +x is +30° about −x: the canonical axis–angle, the quaternion and the matrix agree.
    await expect(theta).toHaveValue('30,00');
    await expect(axis.first()).toHaveValue('−1,0000');
    const q = fields(page, 'quaternion-fields');
    await expect(q.nth(0)).toHaveValue('0,9659');
    await expect(q.nth(1)).toHaveValue('−0,2588');
    const m = fields(page, 'matrix-fields');
    await expect(m.nth(4)).toHaveValue('0,8660');
    await expect(m.nth(5)).toHaveValue('0,5000');
    // The units switch changes every angle shown and typed.
    await expect(page.locator('.units-note')).toHaveText('Ângulos em graus.');
    await page.getByRole('button', { name: 'rad', exact: true }).click();
    await expect(page.locator('.units-note')).toHaveText('Ângulos em radianos.');
    await expect(theta).toHaveValue('0,5236');
    await expect(page.locator('.angle-field, .euler-fields').first()).toBeVisible();
  });

  test('a matrix that is not a rotation is refused at the field, with the nearest rotation offered', async ({
    page,
  }) => {
    await openSlide(page, 'representations');
    const m = fields(page, 'matrix-fields');
    await m.first().fill('2');
    await m.first().press('Enter');
    await expect(m.first()).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.matrix-fields .field-error')).toContainText('Não é uma rotação');
    await expect(page.locator('.matrix-readout .verdict')).toContainText('não é uma rotação');
    await page.getByRole('button', { name: 'Usar a rotação mais próxima' }).click();
    await expect(page.locator('.matrix-readout .verdict')).toContainText('é uma rotação');
    await expect(m.first()).not.toHaveAttribute('aria-invalid', 'true');
  });

  test('the paste box reads a matrix, a labelled quaternion and refuses garbage', async ({
    page,
  }) => {
    await openSlide(page, 'representations');
    const box = page.locator('.paste-box');
    const read = page.getByRole('button', { name: 'Ler' });
    await box.fill('[[0, -1, 0], [1, 0, 0], [0, 0, 1]]');
    await read.click();
    await expect(page.locator('.paste-result')).toContainText('matriz 3×3');
    await expect(fields(page, 'angle-field').first()).toHaveValue('90,00');
    await box.fill('w=0 x=1 y=0 z=0');
    await read.click();
    await expect(fields(page, 'angle-field').first()).toHaveValue('180,00');
    await box.fill('um dois três');
    await read.click();
    await expect(box).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.paste-result')).not.toBeEmpty();
    // Numbers copied from the lesson's pt-BR readouts: decimal commas, split by semicolons.
    await box.fill('(0,7071; 0,7071; 0; 0)');
    await read.click();
    await expect(box).not.toHaveAttribute('aria-invalid', 'true');
    await expect(fields(page, 'angle-field').first()).toHaveValue('90,00');
  });
});

test('rotation-matrices: a refused entry’s message goes once the entries are numbers again', async ({
  page,
}) => {
  await openSlide(page, 'rotation-matrices');
  const error = page.locator('.matrix-fields .field-error');
  const r11 = page.locator('.matrix-fields input').first();
  await r11.fill('9999');
  await r11.press('Enter');
  await expect(error).toHaveText('Use entradas entre −100 e 100.');
  await r11.fill('0,5');
  await r11.press('Enter');
  await expect(error).toBeHidden();
  await r11.fill('abc');
  await r11.press('Enter');
  await expect(error).toContainText('Cada campo precisa de um número');
  await page.getByRole('button', { name: 'Rotação mais próxima' }).click();
  await expect(error).toBeHidden();
  await expect(page.locator('.matrix-readout .verdict')).toHaveText('✓ é uma rotação');
});

test('rotation-matrices: an edited entry breaks the rotation, the nearest rotation repairs it', async ({
  page,
}) => {
  const problems = await openSlide(page, 'rotation-matrices');
  const verdict = page.locator('.matrix-readout .verdict');
  await expect(verdict).toHaveText('✓ é uma rotação');
  const r12 = page.locator('.matrix-fields input').nth(1);
  await r12.fill('0,9');
  await r12.press('Enter');
  await expect(verdict).toHaveText('✗ não é uma rotação');
  await expect(page.locator('.column-checks .bad').first()).toBeVisible();
  await expect.poll(() => new URL(page.url()).searchParams.get('c2')).toMatch(/^0\.9,/);
  await page.getByRole('button', { name: 'Rotação mais próxima' }).click();
  await expect(verdict).toHaveText('✓ é uma rotação');
  await expect(page.locator('.column-checks .bad')).toHaveCount(0);
  // A reflection is named as one.
  const r11 = page.locator('.matrix-fields input').first();
  await page.getByRole('button', { name: 'Identidade' }).click();
  await r11.fill('-1');
  await r11.press('Enter');
  await expect(page.locator('.demo-readouts')).toContainText('reflexão');
  await expect.poll(() => distinctColours(page, page.locator('.stage-canvas'))).toBeGreaterThan(12);
  expect(problems).toEqual([]);
});

test('the <rotation-demo> element shows a demo on a plain page', async ({ page }) => {
  const problems = await openWatched(page, './tests/e2e/harness/embed.html');
  const frame = page.frameLocator('rotation-demo:not(#bad) iframe');
  await expect(frame.locator('.stage-canvas')).toBeVisible();
  await expect(frame.locator('html')).toHaveAttribute('lang', 'en');
  await expect(frame.locator('.slide-text')).toBeHidden();
  await expect(frame.locator('.angle-number').first()).toHaveValue('45.0');
  await expect(page.locator('#bad [role="alert"]')).toContainText('slide attribute');
  // The iframe grew to the height the demo reported.
  await expect
    .poll(() =>
      page
        .locator('rotation-demo:not(#bad) iframe')
        .evaluate((f) => f.getBoundingClientRect().height),
    )
    .not.toBe(900);
  expect(problems).toEqual([]);
});
