/**
 * Slides 11 and 12: interpolating Euler angles (the paths differ by sequence, slerp's stays on one
 * circle and turns least, the detour near gimbal lock, wrapping across ±180°) and matrices (the
 * entry-wise lerp is not a rotation, slerp is; float32 drift with and without repair).
 *
 * Test hooks, documented here: each path's rows in `.path-table` are a `tbody.path-row` with
 * `data-path` (slerp or the sequence), `data-nose` (the unit nose direction at t, "x,y,z"),
 * `data-turned` (radians turned in all); the slerp row also has `data-plane-distance` (how far its
 * nose points stray from the plane perpendicular to its axis) and `data-origin-plane-distance` (from
 * the parallel plane through the origin: 0 means a great circle). On slide 12 the lerp's matrix
 * readout has `data-det`, the slerp line `data-det`, and each `.drift-table` row `data-step`,
 * `data-raw` and `data-repaired` (the error shown, never repaired and re-orthonormalized).
 */
import { expect, test, type Page } from '@playwright/test';
import { openSlide } from './console';
import { afterRender } from './frames';
import { distinctColours } from './pixels';

// A slide's first frame compiles shaders on a software renderer: slow on a busy machine.
test.describe.configure({ timeout: 120_000 });

const row = (page: Page, path: string) => page.locator(`.path-row[data-path="${path}"]`);
const data = async (page: Page, path: string, key: string) =>
  Number(await row(page, path).getAttribute(`data-${key}`));
const nose = async (page: Page, path: string) =>
  ((await row(page, path).getAttribute('data-nose')) ?? '').split(',').map(Number);

test.describe('euler-interpolation', () => {
  test('each sequence takes its own path, and none turns less than slerp', async ({ page }) => {
    const problems = await openSlide(page, 'euler-interpolation');
    await expect(page.locator('.path-row')).toHaveCount(4);
    const paths = ['slerp', 'XYZ', 'ZYX', 'ZXZ'];
    const noses = await Promise.all(paths.map((p) => nose(page, p)));
    for (const n of noses) expect(Math.hypot(...n)).toBeCloseTo(1, 5);
    // At t = 0.5 the noses point to different places, pairwise.
    for (let i = 0; i < noses.length; i++)
      for (let j = i + 1; j < noses.length; j++) {
        const [a, b] = [noses[i]!, noses[j]!];
        expect(Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!)).toBeGreaterThan(0.05);
      }
    const slerp = await data(page, 'slerp', 'turned');
    for (const p of ['XYZ', 'ZYX', 'ZXZ'])
      expect(await data(page, p, 'turned')).toBeGreaterThan(slerp);
    // Slerp's nose stays in one plane; here not through the origin (a small circle).
    expect(await data(page, 'slerp', 'plane-distance')).toBeLessThan(1e-6);
    expect(await data(page, 'slerp', 'origin-plane-distance')).toBeGreaterThan(0.1);
    await expect(page.locator('.slerp-note')).toContainText('só se esse ângulo fosse 90°');
    expect(problems).toEqual([]);
  });

  test('slerp moves a nose perpendicular to its axis along a great circle', async ({ page }) => {
    await openSlide(page, 'euler-interpolation');
    await page.getByRole('button', { name: 'Só guinada' }).click();
    await expect(page.locator('.slerp-note')).toContainText('um grande círculo da esfera');
    expect(await data(page, 'slerp', 'origin-plane-distance')).toBeLessThan(1e-6);
    expect(await data(page, 'slerp', 'plane-distance')).toBeLessThan(1e-6);
    // A yaw is a ZYX path too: there both agree; XYZ and ZXZ too (Z is their last or first axis).
    expect(await data(page, 'ZYX', 'turned')).toBeCloseTo(await data(page, 'slerp', 'turned'), 4);
    await expect.poll(() => new URL(page.url()).searchParams.get('byaw')).toBe('120');
    // Half the yaw at t = 0.5: q = (cos 30°, 0, 0, sin 30°), written in each language's own way.
    const quaternion = row(page, 'slerp').locator('.path-quaternion');
    await expect(quaternion).toHaveText('q = (0,866; 0,000; 0,000; 0,500)');
    await page.getByRole('button', { name: 'EN', exact: true }).click();
    await expect(quaternion).toHaveText('q = (0.866, 0.000, 0.000, 0.500)');
  });

  test('near gimbal lock ZYX takes a long detour and says so', async ({ page }) => {
    await openSlide(page, 'euler-interpolation');
    await page.getByRole('button', { name: 'Perto do travamento' }).click();
    await expect(row(page, 'ZYX').locator('.lock-warning')).toContainText('perto do travamento');
    const ratio = (await data(page, 'ZYX', 'turned')) / (await data(page, 'slerp', 'turned'));
    expect(ratio).toBeGreaterThan(1.3);
    await expect(row(page, 'ZXZ').locator('.lock-warning')).toHaveCount(0);
  });

  test('angles that pass ±180° go the short way, unless asked not to', async ({ page }) => {
    await openSlide(page, 'euler-interpolation');
    await page.getByRole('button', { name: 'Cruzando ±180°' }).click();
    await afterRender(page);
    const short = await data(page, 'ZYX', 'turned');
    await page.getByLabel('Ângulos que passam de ±180°').selectOption('raw');
    await expect.poll(() => data(page, 'ZYX', 'turned')).toBeGreaterThan(3 * short);
    await expect.poll(() => new URL(page.url()).searchParams.get('wrap')).toBe('raw');
  });

  test('sequences are toggled, t is typed or played, and the link keeps them', async ({ page }) => {
    await openSlide(page, 'euler-interpolation');
    await page.getByRole('checkbox', { name: 'YXZ' }).check();
    await page.getByRole('checkbox', { name: 'ZXZ' }).uncheck();
    await expect(page.locator('.path-row')).toHaveCount(4);
    await expect(row(page, 'YXZ')).toBeVisible();
    await expect.poll(() => new URL(page.url()).searchParams.get('seqs')).toBe('XYZ,YXZ,ZYX');
    const before = await nose(page, 'XYZ');
    const t = page.getByRole('textbox', { name: 'Parâmetro t (0 = A, 1 = B)' });
    await t.fill('0,25');
    await t.press('Enter');
    await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe('0.25');
    expect(await nose(page, 'XYZ')).not.toEqual(before);
    // At t = 0 every path is at A.
    await t.fill('0');
    await t.press('Enter');
    await afterRender(page);
    const start = await nose(page, 'slerp');
    for (const p of ['XYZ', 'YXZ', 'ZYX'])
      (await nose(page, p)).forEach((c, i) => expect(c).toBeCloseTo(start[i]!, 5));
    // Play moves t; pause stops it and keeps it in the URL.
    await page.getByRole('button', { name: '▶ Animar' }).click();
    await expect
      .poll(async () => Number((await t.inputValue()).replace(',', '.')))
      .toBeGreaterThan(0.05);
    await page.getByRole('button', { name: '❚❚ Pausar' }).click();
    const paused = await t.inputValue();
    await page.waitForTimeout(300);
    expect(await t.inputValue()).toBe(paused);
    await expect
      .poll(() => new URL(page.url()).searchParams.get('t'))
      .toBe(String(Number(paused.replace(',', '.'))));
    // The airplane can follow any path; the followed row is marked.
    await page.getByLabel('O avião segue').selectOption('ZYX');
    await expect(row(page, 'ZYX')).toHaveClass(/followed/);
    await expect.poll(() => new URL(page.url()).searchParams.get('follow')).toBe('ZYX');
    await page.reload();
    await expect(row(page, 'ZYX')).toHaveClass(/followed/);
    await expect(page.getByRole('checkbox', { name: 'YXZ' })).toBeChecked();
  });
});

test.describe('matrix-representation', () => {
  const det = async (page: Page, selector: string) =>
    Number(await page.locator(selector).getAttribute('data-det'));

  test('the entry-wise average of two rotations shrinks; slerp stays a rotation', async ({
    page,
  }) => {
    const problems = await openSlide(page, 'matrix-representation');
    // The default pair is 158° apart: at t = ½, det = cos²(79°) ≈ 0.036.
    expect(await det(page, '.matrix-readout')).toBeLessThan(0.1);
    expect(await det(page, '.matrix-readout')).toBeCloseTo(Math.cos((79 * Math.PI) / 180) ** 2, 3);
    expect(await det(page, '.demo-readouts p[data-det]')).toBeCloseTo(1, 6);
    await expect(page.locator('.matrix-readout .verdict')).toHaveText('✗ não é uma rotação');
    await expect(page.locator('.column-checks .bad')).not.toHaveCount(0);
    // A quarter turn shrinks less: cos²(45°) = ½.
    await page.getByRole('button', { name: 'Um quarto de volta' }).click();
    await expect.poll(() => det(page, '.matrix-readout')).toBeCloseTo(0.5, 4);
    // At t = 0 the average is A itself.
    const t = page.getByRole('textbox', { name: 'Parâmetro t (0 = A, 1 = B)' });
    await t.fill('0');
    await t.press('Enter');
    await expect(page.locator('.matrix-readout .verdict')).toHaveText('✓ é uma rotação');
    expect(await det(page, '.matrix-readout')).toBeCloseTo(1, 6);
    await expect
      .poll(() => distinctColours(page, page.locator('.stage-canvas')))
      .toBeGreaterThan(12);
    expect(problems).toEqual([]);
  });

  test('float32 drift grows without repair and stays bounded with it', async ({ page }) => {
    const problems = await openSlide(page, 'matrix-representation');
    await expect(page.locator('.drift-progress')).toHaveText('Pronto: 100.000 passos.', {
      timeout: 30_000,
    });
    const rows = page.locator('.drift-table tbody tr');
    await expect(rows).toHaveCount(3);
    const read = async (i: number, key: 'raw' | 'repaired') =>
      Number(await rows.nth(i).getAttribute(`data-${key}`));
    expect(await rows.nth(2).getAttribute('data-step')).toBe('100000');
    // ‖R Rᵀ − I‖ at N/100, N/10 and N: about tenfold each time never repaired…
    expect(await read(1, 'raw')).toBeGreaterThan(5 * (await read(0, 'raw')));
    expect(await read(2, 'raw')).toBeGreaterThan(5 * (await read(1, 'raw')));
    expect(await read(2, 'raw')).toBeGreaterThan(1e-3);
    // …and at float32's rounding when re-orthonormalized every 100 steps.
    for (const i of [0, 1, 2]) expect(await read(i, 'repaired')).toBeLessThan(1e-6);
    // The plot is drawn and described for screen readers.
    await expect(page.locator('.drift-plot canvas').first()).toBeVisible();
    // uPlot's style sheet came with the chart's lazy chunk (build/preload-helper.ts links it).
    await expect(page.locator('.drift-plot .u-over').first()).toHaveCSS('position', 'absolute');
    await expect
      .poll(() => distinctColours(page, page.locator('.drift-plot .plot-canvas')), {
        timeout: 60_000,
      })
      .toBeGreaterThan(4);
    await expect(page.locator('.drift-plot figure .visually-hidden')).toContainText(
      'sem correção: de',
    );
    // The angle drifts either way: the repair keeps a rotation, not the right one.
    await page.getByLabel('Erro medido').selectOption('angle');
    await expect.poll(() => new URL(page.url()).searchParams.get('metric')).toBe('angle');
    expect(await read(2, 'repaired')).toBeGreaterThan(await read(0, 'repaired'));
    expect(problems).toEqual([]);
  });

  test('a long run is computed in slices, without freezing the page', async ({ page }) => {
    await openSlide(page, 'matrix-representation');
    await expect(page.locator('.drift-progress')).toHaveText(/^Pronto/);
    // Playwright scrolls a control into view before choosing in it, and a browser's first scroll
    // down this long page paints it in one long task of its own, which is not the drift's: scroll
    // first, and let the page draw.
    await page.getByLabel('N, quantas vezes S é aplicada').scrollIntoViewIfNeeded();
    await afterRender(page);
    // Every progress text, when the run started and ended, and the longest task meanwhile.
    await page.evaluate(() => {
      const w = window as unknown as { seen: string[]; longest: number; span: number[] };
      w.seen = [];
      w.longest = 0;
      w.span = [];
      new MutationObserver(() => {
        const text = document.querySelector('.drift-progress')?.textContent ?? '';
        w.seen.push(text);
        if (text.startsWith('Calculando') && w.span.length === 0) w.span.push(performance.now());
        if (text.startsWith('Pronto') && w.span.length === 1) w.span.push(performance.now());
      }).observe(document.querySelector('.drift-progress')!, { childList: true, subtree: true });
      new PerformanceObserver((list) => {
        for (const entry of list.getEntries()) w.longest = Math.max(w.longest, entry.duration);
      }).observe({ type: 'longtask' });
    });
    await page
      .getByLabel('k: a cópia corrigida é reortonormalizada a cada k passos')
      .selectOption('1');
    await page.getByLabel('N, quantas vezes S é aplicada').selectOption('1000000');
    await expect(page.locator('.drift-progress')).toHaveText('Pronto: 1.000.000 passos.', {
      timeout: 90_000,
    });
    const { seen, longest, span } = await page.evaluate(() => {
      const w = window as unknown as { seen: string[]; longest: number; span: number[] };
      return { seen: w.seen, longest: w.longest, span: w.span };
    });
    const partial = seen.filter((text) => /Calculando… ([1-9]\d?) %/.test(text));
    expect(partial.length).toBeGreaterThan(3);
    // A million repaired steps take about a second and a half of computing; done in one go, that
    // would be one long task. In slices the page gets the thread back often: no task comes near
    // the whole run (a fraction, so that a busy machine, which slows everything, does not matter).
    const whole = (span[1] ?? 0) - (span[0] ?? 0);
    expect(whole).toBeGreaterThan(0);
    expect(longest).toBeLessThan(whole / 4);
    await expect.poll(() => new URL(page.url()).searchParams.get('steps')).toBe('1000000');
    expect(new URL(page.url()).searchParams.get('every')).toBe('1');
  });

  test('the drift panel speaks English too', async ({ page }) => {
    await openSlide(page, 'matrix-representation', '?lang=en&step=2');
    await expect(page.locator('.drift-progress')).toHaveText('Done: 100,000 steps.');
    await expect(page.locator('.drift-panel')).not.toContainText(/[ãõçê]/);
    await expect(page.locator('.drift-panel')).toContainText('Re-orthonormalized every 100');
    await expect(
      page.getByRole('textbox', { name: 'Angle of the small rotation S (degrees)' }),
    ).toHaveValue('2.0');
  });
});
