/**
 * Reliability drills over every page of the manifest and the playground: hundreds of malformed
 * URLs, WebGL contexts lost and restored, a browser without WebGL, hundreds of arcball drags, and
 * the layout at phone width and in present mode on a projector. Each drill states what a student
 * must still see; a failure names the page and the query, element or context at fault.
 */
import { expect, type Page } from '@playwright/test';
import { slides } from '../../src/slides/manifest';
import { reportCspViolations, watchConsole } from './console';
import { afterRender } from './frames';
import { malformedQueries, type SchemaKeys } from './malformed-queries';
import { distinctColours } from './pixels';
import { test } from './visit';

const PAGES = [
  ...slides.map((slide) => ({ name: slide.slug, path: `./slides/${slide.slug}/` })),
  { name: 'playground', path: './playground/' },
];

/** The malformed URLs, spread over the pages (the first pages get one more). */
const MALFORMED_TOTAL = 500;

interface DrillWindow {
  urlStateTest?: Record<string, string>[];
  drillContexts?: (WebGL2RenderingContext | WebGLRenderingContext)[];
}

/** Opens a page (without waiting for 'load': the demo mounts before DOMContentLoaded ends). */
async function open(page: Page, path: string): Promise<void> {
  await page.goto(path, { waitUntil: 'domcontentloaded' });
  await page.waitForFunction(
    () =>
      (window as DrillWindow).urlStateTest !== undefined &&
      document.querySelector('.stage-canvas, .no-webgl') !== null,
  );
}

/** Console errors and warnings, page errors, CSP violations and alert() dialogs of a page. */
async function watch(page: Page): Promise<string[]> {
  const problems = watchConsole(page);
  page.on('dialog', (dialog) => {
    problems.push(`dialog: ${dialog.message()}`);
    void dialog.dismiss();
  });
  await reportCspViolations(page);
  return problems;
}

const visibleCanvas = (page: Page) => page.locator('.stage-canvas:visible').first();

test.describe('500 malformed URLs', () => {
  for (const [index, { name, path }] of PAGES.entries()) {
    const count =
      Math.floor(MALFORMED_TOTAL / PAGES.length) + (index < MALFORMED_TOTAL % PAGES.length ? 1 : 0);
    test(`${name}: ${count} malformed queries each show a notice and a sane page`, async ({
      page,
    }) => {
      const problems = await watch(page);
      await open(page, path);
      const keys = await page.evaluate(() =>
        Object.assign({}, ...((window as DrillWindow).urlStateTest ?? [])),
      );
      expect(Object.keys(keys).length, 'the page reads some URL keys').toBeGreaterThan(0);
      for (const query of malformedQueries(name, keys as SchemaKeys, count)) {
        const shown = query.length > 200 ? `${query.slice(0, 200)}…` : query;
        await page.goto(`${path}${query}`, { waitUntil: 'commit' });
        // Waits for the demo, then reads what it shows, in one round trip.
        const handle = await page.waitForFunction(() => {
          if ((window as DrillWindow).urlStateTest === undefined) return null;
          if (!document.querySelector('.stage-canvas, .no-webgl')) return null;
          const notice = document.querySelector<HTMLElement>('.url-notice');
          const text = ['.demo-side', '.demo-controls']
            .map((selector) => document.querySelector<HTMLElement>(selector)?.innerText ?? '')
            .join('\n');
          const fields = [...document.querySelectorAll<HTMLInputElement>('.demo input')]
            .map((input) => input.value)
            .join('\n');
          return {
            notice: !!notice && !notice.hidden && notice.querySelectorAll('li').length > 0,
            injected: document.querySelectorAll('.demo img, .url-notice *[onerror]').length,
            bad: `${text}\n${fields}`.match(/NaN|Infinity|undefined/)?.[0] ?? null,
          };
        });
        const state = (await handle.jsonValue())!;
        expect(state.notice, `notice for ${shown}`).toBe(true);
        expect(state.injected, `markup injected by ${shown}`).toBe(0);
        expect(state.bad, `readouts and fields for ${shown}`).toBeNull();
        expect(problems, `console for ${shown}`).toEqual([]);
      }
      // The last of them still draws a scene (one pixel check per page keeps the drill short).
      await expect.poll(() => distinctColours(page, visibleCanvas(page))).toBeGreaterThan(12);
    });
  }
});

/** Records every WebGL context the page makes (`window.drillContexts`). Before the page opens. */
async function recordContexts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const contexts: (WebGL2RenderingContext | WebGLRenderingContext)[] = [];
    (window as DrillWindow).drillContexts = contexts;
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement,
      ...args: Parameters<typeof getContext>
    ) {
      const context = getContext.apply(this, args);
      if (
        (context instanceof WebGL2RenderingContext || context instanceof WebGLRenderingContext) &&
        !contexts.includes(context)
      )
        contexts.push(context);
      return context;
    } as typeof getContext;
  });
}

test.describe('WebGL contexts lost and restored twice', () => {
  for (const { name, path } of PAGES) {
    test(`${name}: every canvas draws again after each restore`, async ({ page }) => {
      const problems = await watch(page);
      await recordContexts(page);
      await open(page, path);
      if (name === 'exercise') {
        // The student's view starts once its code has loaded, and a loss within 4 s of a shader
        // going live is blamed on that shader, which is then set aside (BLAME_MS in
        // student-view.ts; exercise.spec.ts tests it). This drill is about losses that come later.
        await expect(page.locator('.exercise-status')).toContainText('Compilou');
        await page.waitForTimeout(4_100);
      }
      const count = await page.evaluate(() => {
        const live = ((window as DrillWindow).drillContexts ?? []).filter(
          (gl) => (gl.canvas as HTMLCanvasElement).isConnected && !gl.isContextLost(),
        );
        live.forEach((gl, i) =>
          (gl.canvas as HTMLCanvasElement).setAttribute('data-drill', `${i}`),
        );
        return live.length;
      });
      expect(count, 'WebGL canvases on the page').toBeGreaterThan(0);
      const canvases = Array.from({ length: count }, (_, i) => page.locator(`[data-drill="${i}"]`));
      // What each visible canvas shows before: a scene (> 12 colours) or, like the exercise's
      // preview of the starter code, a plainer drawing that must come back as rich as it was.
      const before = new Map<number, number>();
      for (const [i, canvas] of canvases.entries()) {
        if (!(await canvas.isVisible())) continue;
        await expect.poll(() => distinctColours(page, canvas)).toBeGreaterThan(2);
        before.set(i, Math.min(13, await distinctColours(page, canvas)));
      }
      for (const cycle of [1, 2]) {
        const lost = await page.evaluate(async () => {
          const live = ((window as DrillWindow).drillContexts ?? []).filter((gl) =>
            (gl.canvas as HTMLCanvasElement).hasAttribute('data-drill'),
          );
          const extensions = live.map((gl) => gl.getExtension('WEBGL_lose_context'));
          /** Every canvas's next event of a type. */
          const all = (type: string) =>
            Promise.all(
              live.map(
                (gl) =>
                  new Promise((resolve) =>
                    gl.canvas.addEventListener(type, resolve, { once: true }),
                  ),
              ),
            );
          const lost = all('webglcontextlost');
          extensions.forEach((extension) => extension?.loseContext());
          await lost;
          // Restoring is allowed once the loss event has been dispatched to its end (a listener
          // must have called preventDefault); the promises resolve during that dispatch.
          await new Promise((resolve) => setTimeout(resolve, 0));
          const restored = all('webglcontextrestored');
          extensions.forEach((extension) => extension?.restoreContext());
          await restored;
          return live.filter((gl) => gl.isContextLost()).length;
        });
        expect(lost, `contexts still lost after restore ${cycle}`).toBe(0);
        for (const [i, least] of before) {
          await expect
            .poll(() => distinctColours(page, canvases[i]!), {
              message: `canvas ${i} draws after restore ${cycle}`,
            })
            .toBeGreaterThanOrEqual(least);
        }
      }
      expect(problems).toEqual([]);
    });
  }
});

test.describe('a browser without WebGL', () => {
  for (const { name, path } of PAGES) {
    test(`${name}: says the demo needs WebGL2, and the slide still reads`, async ({ page }) => {
      const problems = await watch(page);
      await page.addInitScript(() => {
        for (const prototype of [HTMLCanvasElement.prototype, OffscreenCanvas.prototype]) {
          const getContext = prototype.getContext as (this: unknown, ...args: unknown[]) => unknown;
          prototype.getContext = function (this: unknown, type: unknown, ...rest: unknown[]) {
            if (type === 'webgl2' || type === 'webgl' || type === 'experimental-webgl') return null;
            return getContext.call(this, type, ...rest);
          } as typeof prototype.getContext;
        }
      });
      await open(page, path);
      await expect(page.locator('.no-webgl').first()).toContainText(
        'Esta demonstração precisa de WebGL2',
      );
      await expect(page.locator('.stage-canvas')).toHaveCount(0);
      await expect(page.locator('h1')).toBeVisible();
      if (name !== 'playground') {
        await expect(page.locator('.slide-text [data-lang="pt"]')).toBeVisible();
        await expect(page.locator('.slide-text .katex').first()).toBeVisible();
      }
      await expect(page.locator('.demo-side')).not.toContainText(/NaN|Infinity|undefined/);
      expect(problems).toEqual([]);
    });
  }
});

test('arcball: 200 real pointer drags keep the quaternion unit, with no NaN', async ({ page }) => {
  const problems = await watch(page);
  await open(page, './slides/arcball/');
  const canvas = page.locator('.stage-canvas');
  await expect(canvas).toHaveAttribute('data-ball-r', /^\d/);
  const ball = await canvas.evaluate((element: HTMLElement) => {
    const rect = element.getBoundingClientRect();
    const { ballCx, ballCy, ballR } = element.dataset;
    return { x: rect.left + Number(ballCx), y: rect.top + Number(ballCy), r: Number(ballR) };
  });
  // Seeded drags, up to 1.4 radii out (past the ball, still on the canvas), some of zero length.
  let seed = 23;
  const random = () => ((seed = (seed * 16807) % 2147483647) - 1) / 2147483646;
  const point = () => ({
    x: ball.x + (2 * random() - 1) * 1.4 * ball.r,
    y: ball.y + (2 * random() - 1) * 1.4 * ball.r,
  });
  for (let i = 0; i < 200; i++) {
    const from = point();
    const to = i % 10 === 0 ? from : point();
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 2 });
    await page.mouse.up();
  }
  // The readouts follow the last drag at the demo's next frame.
  await afterRender(page);
  const exact = (await canvas.getAttribute('data-quaternion'))!.split(',').map(Number);
  expect(exact).toHaveLength(4);
  expect(exact.every(Number.isFinite)).toBe(true);
  expect(Math.abs(Math.hypot(...exact) - 1)).toBeLessThanOrEqual(1e-9);
  // The readout (4 decimals): unit to the shown precision, and the same quaternion.
  const shown = (await page.locator('.quaternion-readout .value').allInnerTexts()).map((text) =>
    Number(text.replace('−', '-').replace(',', '.')),
  );
  expect(shown.every(Number.isFinite), shown.join(' ')).toBe(true);
  expect(Math.abs(Math.hypot(...shown) - 1)).toBeLessThanOrEqual(2e-4);
  const [x, y, z, w] = exact as [number, number, number, number];
  [w, x, y, z].forEach((c, i) => expect(Math.abs(c - shown[i]!)).toBeLessThanOrEqual(5.1e-5));
  expect(problems).toEqual([]);
});

/** The layout's faults: sideways scrolling, elements past the right edge, regions that overlap, clipped text. */
function layoutFaults(): string[] {
  const width = window.innerWidth;
  const faults: string[] = [];
  const name = (element: Element) => {
    const classes = [...element.classList].slice(0, 2).join('.');
    return `${element.tagName.toLowerCase()}${element.id ? `#${element.id}` : ''}${classes ? `.${classes}` : ''}`;
  };
  const size = (r: DOMRect) =>
    `${Math.round(r.left)}..${Math.round(r.right)}×${Math.round(r.top)}..${Math.round(r.bottom)}`;
  const root = document.documentElement;
  if (root.scrollWidth > width)
    faults.push(`the page scrolls sideways: scrollWidth ${root.scrollWidth} > ${width}`);
  const shown = (element: Element) => {
    const r = element.getBoundingClientRect();
    return r.width > 1 && r.height > 1 && getComputedStyle(element).visibility !== 'hidden';
  };
  /** Whether an ancestor below `main` clips or scrolls its content sideways (that is allowed). */
  const clipped = (element: Element) => {
    for (let e = element.parentElement; e && e.tagName !== 'MAIN'; e = e.parentElement) {
      if (getComputedStyle(e).overflowX !== 'visible') return true;
    }
    return false;
  };
  for (const element of document.querySelectorAll('main *')) {
    if (!shown(element) || clipped(element)) continue;
    const r = element.getBoundingClientRect();
    if (r.right > width + 0.5)
      faults.push(`${name(element)} reaches ${Math.round(r.right)} > ${width} (${size(r)})`);
  }
  // Text cut off by a container that hides its overflow, or a number too wide for its field.
  for (const input of document.querySelectorAll<HTMLInputElement>('main input[type="text"]')) {
    if (shown(input) && input.scrollWidth > input.clientWidth + 1)
      faults.push(
        `${name(input)} cuts its value "${input.value}": ${input.scrollWidth} > ${input.clientWidth}`,
      );
  }
  for (const element of document.querySelectorAll<HTMLElement>('main *')) {
    if (!shown(element) || element.closest('.stage-labels, .visually-hidden')) continue;
    const style = getComputedStyle(element);
    if (style.overflowX !== 'hidden' && style.overflowX !== 'clip') continue;
    if (!element.innerText?.trim()) continue;
    if (element.scrollWidth > element.clientWidth + 1)
      faults.push(
        `${name(element)} clips its text: ${element.scrollWidth} > ${element.clientWidth}`,
      );
  }
  // The demo's regions side by side or stacked, never over one another.
  const regions = ['.stage-canvas', '.demo-controls', '.demo-readouts', '.demo-wide']
    .flatMap((selector) => [...document.querySelectorAll(selector)])
    .filter(shown);
  for (let i = 0; i < regions.length; i++) {
    for (let j = i + 1; j < regions.length; j++) {
      const a = regions[i]!.getBoundingClientRect();
      const b = regions[j]!.getBoundingClientRect();
      const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
      const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
      if (
        w > 1 &&
        h > 1 &&
        !regions[i]!.contains(regions[j]!) &&
        !regions[j]!.contains(regions[i]!)
      )
        faults.push(`${name(regions[i]!)} (${size(a)}) overlaps ${name(regions[j]!)} (${size(b)})`);
    }
  }
  // Present mode's way out covers none of the slide's controls, canvas or readouts.
  const exit = document.querySelector('.leave-present');
  if (exit && shown(exit)) {
    const e = exit.getBoundingClientRect();
    for (const element of document.querySelectorAll(
      'main button, main input, main select, main .stage-canvas, main .demo-readouts *',
    )) {
      if (!shown(element)) continue;
      const r = element.getBoundingClientRect();
      if (r.left < e.right && r.right > e.left && r.top < e.bottom && r.bottom > e.top)
        faults.push(`the present mode's exit (${size(e)}) covers ${name(element)} (${size(r)})`);
    }
  }
  return faults;
}

/**
 * On a laptop, scrolled down to the demo's last control: where the stage fits the window, it is
 * still all in view (it is sticky beside its controls). Null when it is, else what is wrong.
 */
function stageOutOfView(): string | null {
  const side = document.querySelector('.demo-side');
  const canvas = document.querySelector('.demo-stage .stage-canvas, .demo-stage canvas');
  if (!side?.lastElementChild || !canvas) return null;
  side.lastElementChild.scrollIntoView({ block: 'end' });
  const stage = canvas.getBoundingClientRect();
  if (stage.height > innerHeight - 16) return null;
  return stage.top >= 0 && stage.bottom <= innerHeight
    ? null
    : `scrolled to ${scrollY} px, the stage is at ${Math.round(stage.top)}–${Math.round(stage.bottom)} px of ${innerHeight}`;
}

test.describe('layout', () => {
  for (const { name, path } of PAGES) {
    test(`${name}: fits 320 px wide, a laptop scrolled down its controls and to its full-width part, and a 1920×1080 projector in present mode`, async ({
      page,
    }) => {
      await page.setViewportSize({ width: 320, height: 640 });
      await open(page, path);
      await expect(visibleCanvas(page)).toBeVisible();
      await expect.poll(() => page.evaluate(layoutFaults), { message: '320 px' }).toEqual([]);
      // A laptop, scrolled to the demo's last control, then to the full-width part under the
      // demo: the stage (sticky beside the controls) stays in view, and does not ride over it.
      await page.setViewportSize({ width: 1280, height: 800 });
      await expect
        .poll(() => page.evaluate(stageOutOfView), { message: '1280 px, at the last control' })
        .toBeNull();
      await page.evaluate(() =>
        document.querySelector('.demo-wide')?.scrollIntoView({ block: 'center' }),
      );
      await expect
        .poll(() => page.evaluate(layoutFaults), { message: '1280 px, scrolled' })
        .toEqual([]);
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.setViewportSize({ width: 1920, height: 1080 });
      await page.locator('h1').click();
      await page.keyboard.press('f');
      await expect(page.locator('html')).toHaveClass(/presenting/);
      await expect.poll(() => page.evaluate(layoutFaults), { message: 'present mode' }).toEqual([]);
      await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
      await expect
        .poll(() => page.evaluate(layoutFaults), { message: 'present mode, scrolled down' })
        .toEqual([]);
    });
  }
});

/** Whether the page is wider than its window: a message that does not wrap scrolls it sideways. */
const pageWidth = (page: Page) => page.evaluate(() => document.documentElement.scrollWidth);

/** Types into a field and commits it, as a person does: Enter (a group also commits on leaving). */
async function typeInto(page: Page, selector: string, text: string): Promise<void> {
  const field = page.locator(selector);
  await field.fill(text);
  await field.press('Enter');
}

test.describe('typed input: a clear message where the person looks, the other values kept', () => {
  test('representations: 1e308 and 5000 digits in a quaternion, a matrix and an Euler field', async ({
    page,
  }) => {
    const problems = await watch(page);
    await open(page, './slides/representations/?lang=en');
    const euler = page.locator('.euler-fields input');
    // A huge quaternion component: normalized, and |q| written in scientific notation.
    await typeInto(page, '.quaternion-fields input >> nth=0', '1e308');
    const quaternionNote = page.locator('.quaternion-fields .field-error');
    await expect(quaternionNote).toHaveText('|q| was 1.0000·10³⁰⁸; it was normalized to 1.');
    expect(await pageWidth(page)).toBe(1280);
    // A huge matrix entry: not a rotation, and the message stays one short line.
    await typeInto(page, '.matrix-fields input >> nth=0', '1e308');
    const matrixError = page.locator('.matrix-fields .field-error');
    await expect(matrixError).toContainText('Not a rotation');
    await expect(matrixError).toContainText('det R = 1.0000·10³⁰⁸');
    expect(await pageWidth(page)).toBe(1280);
    // Whatever a message holds, it wraps rather than widens the page.
    await expect(matrixError).toHaveCSS('overflow-wrap', 'anywhere');
    // A number past what a double holds is too large, not "no number".
    await typeInto(page, '.matrix-fields input >> nth=0', '9'.repeat(5000));
    await expect(matrixError).toHaveText('That number is too large (beyond 10³⁰⁸).');
    expect(await pageWidth(page)).toBe(1280);
    // A huge Euler angle: refused with a message, the three angles as they were (none reset).
    const shown = await euler.evaluateAll((inputs) =>
      inputs.map((input) => (input as HTMLInputElement).value),
    );
    await typeInto(page, '.euler-fields input >> nth=1', '1e308');
    await expect(page.locator('.euler-fields .field-error')).toHaveText(
      'That angle is too large: at most a thousand turns (±360,000°).',
    );
    await expect(euler.nth(0)).toHaveValue(shown[0]!);
    await expect(euler.nth(2)).toHaveValue(shown[2]!);
    await expect(euler.nth(1)).toHaveAttribute('aria-invalid', 'true');
    expect(await pageWidth(page)).toBe(1280);
    expect(problems).toEqual([]);
  });

  test('rotations: a joint angle of 1e308 says it is too large; π/2 in radians is taken', async ({
    page,
  }) => {
    const problems = await watch(page);
    await open(page, './slides/rotations/?lang=en&j1=30');
    const joint = page.locator('.angle-slider').first();
    await typeInto(page, '.angle-slider >> nth=0 >> .angle-number', '1e308');
    await expect(joint.locator('.field-error')).toHaveText(
      'That angle is too large: at most a thousand turns (±360,000°).',
    );
    await expect(joint.locator('.angle-range')).toHaveValue('30');
    // In radians the example is in radians, and π/2 is an angle.
    await open(page, './slides/rotations/?lang=en&units=rad&j1=30');
    await typeInto(page, '.angle-slider >> nth=0 >> .angle-number', 'π/2!');
    await expect(joint.locator('.field-error')).toHaveText(
      'Type an angle in radians, such as π/2, −π/6 or 1.2.',
    );
    await typeInto(page, '.angle-slider >> nth=0 >> .angle-number', 'π/2');
    await expect(joint.locator('.field-error')).toBeEmpty();
    await expect(joint.locator('.angle-number')).toHaveValue('1.571');
    await typeInto(page, '.angle-slider >> nth=0 >> .angle-number', '-pi/6');
    await expect(joint.locator('.angle-number')).toHaveValue('−0.524');
    await expect(page).toHaveURL(/j1=-30(&|$)/);
    expect(problems).toEqual([]);
  });

  test('?lang=xx gets the address notice, and the page stays in Portuguese', async ({ page }) => {
    const problems = await watch(page);
    await open(page, './slides/rotations/?lang=xx');
    const notice = page.locator('.url-notice');
    await expect(notice).toBeVisible();
    await expect(notice).toContainText(
      'O valor "xx" do parâmetro "lang" não é válido: esperava pt (português) ou en (inglês).',
    );
    await expect(page.locator('html')).toHaveAttribute('lang', 'pt-BR');
    expect(problems).toEqual([]);
  });
});
