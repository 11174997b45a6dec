/**
 * Slides 28 and 29: the hypersphere view. Test hooks, documented here: on slide 28 the readout
 * block `.s3-points` has `data-q`, `data-projected-q` and `data-projected-minus-q` (full precision,
 * gl-matrix order for q); the walk's lines `.s3-distance` and `.s3-turn` say s and 2s. On slide 29
 * `.s3-dot` has `data-sign` (negative/positive) and `.s3-followed` has `data-end` (q or minus-q)
 * and `data-turn` (radians turned along the arc followed).
 */
import { expect, test, type Page } from '@playwright/test';
import {
  pointFromLongitudeLatitude,
  quatFromAxisAngle,
  stereographicProjection,
} from '../../src/math';
import { openSlide } from './console';

test.describe.configure({ timeout: 120_000 });

const deg = (d: number) => (d * Math.PI) / 180;

const numbers = async (page: Page, selector: string, key: string) =>
  ((await page.locator(selector).getAttribute(`data-${key}`)) ?? '').split(',').map(Number);

test.describe('hyperspheres', () => {
  test('q and −q are drawn where the stereographic projection puts them', async ({ page }) => {
    const problems = await openSlide(page, 'hyperspheres', '?alon=-30&alat=10&qa=200&lang=en');
    const q = quatFromAxisAngle(
      new Float64Array(4),
      pointFromLongitudeLatitude(new Float64Array(3), deg(-30), deg(10)),
      deg(200),
    );
    const minusQ = Float64Array.from(q, (c) => -c);
    const expected = stereographicProjection(new Float64Array(3), q);
    const expectedMinus = stereographicProjection(new Float64Array(3), minusQ);
    const shown = await numbers(page, '.s3-points', 'projected-q');
    const shownMinus = await numbers(page, '.s3-points', 'projected-minus-q');
    shown.forEach((c, i) => expect(c).toBeCloseTo(expected[i]!, 12));
    shownMinus.forEach((c, i) => expect(c).toBeCloseTo(expectedMinus[i]!, 12));
    // The visible readout says the same, to three digits.
    const text = await page.locator('.s3-points').innerText();
    const rounded = Array.from(expectedMinus, (c) => c.toFixed(3).replace('-', '−')).join(', ');
    expect(text).toContain(`P(−q) = (${rounded})`);
    expect(problems).toEqual([]);
  });

  test('180° along the arc is a 360° turn to −q, the whole circle 720°', async ({ page }) => {
    const problems = await openSlide(page, 'hyperspheres', '?lang=en');
    await page.getByRole('button', { name: 's = 180°' }).click();
    await expect(page.locator('.s3-distance')).toContainText('s = 180.0°');
    await expect(page.locator('.s3-turn')).toContainText('2s = 360.0°');
    await expect(page.locator('.degenerate-note')).toContainText('Reached −q after a 360° turn');
    // q(s) is −q: its readout is −q's, negated component by component.
    const lines = await page.locator('.s3-points').innerText();
    const minusQ = /−q = (⟨[^⟩]*⟩)/.exec(lines)?.[1];
    expect(lines).toContain(`q(s) = ${minusQ}`);
    await page.getByRole('button', { name: 's = 360°' }).click();
    await expect(page.locator('.s3-turn')).toContainText('2s = 720.0°');
    await expect(page.locator('.degenerate-note')).toContainText('a 720° turn');
    await expect.poll(() => page.url()).toContain('s=360');
    expect(problems).toEqual([]);
  });
});

/** Pairs of shown stage labels whose boxes overlap by more than 3 px each way, one of them a point's. */
const coveredLabels = (page: Page) =>
  page.evaluate(() => {
    const shown = [...document.querySelectorAll<HTMLElement>('.stage-label')].filter(
      (e) => !e.hidden && e.offsetWidth > 0,
    );
    const point = (e: Element) => /handle-|s3-walker/.test(e.className);
    const pairs: string[] = [];
    shown.forEach((a, i) =>
      shown.slice(i + 1).forEach((b) => {
        if (!point(a) && !point(b)) return;
        const r = a.getBoundingClientRect();
        const s = b.getBoundingClientRect();
        const w = Math.min(r.right, s.right) - Math.max(r.left, s.left);
        const h = Math.min(r.bottom, s.bottom) - Math.max(r.top, s.top);
        if (w > 3 && h > 3) pairs.push(`${a.textContent} over ${b.textContent}`);
      }),
    );
    return pairs;
  });

test.describe('quaternion-interpolation', () => {
  test('the points’ labels step aside of the other labels as slerp walks past −q and −i', async ({
    page,
  }) => {
    // By default −q lies over −i in the picture, and slerp at t = 0.5 right beside them.
    for (const t of ['0.5', '0.7', '0.9']) {
      const problems = await openSlide(page, 'quaternion-interpolation', `?t=${t}`);
      await expect.poll(() => coveredLabels(page), { message: `t = ${t}` }).toEqual([]);
      expect(problems).toEqual([]);
    }
  });

  test('p · q < 0 is flagged; the shortest switch picks the other arc and turn', async ({
    page,
  }) => {
    const problems = await openSlide(page, 'quaternion-interpolation', '?lang=en');
    const dot = page.locator('.s3-dot');
    const followed = page.locator('.s3-followed');
    await expect(dot).toHaveAttribute('data-sign', 'negative');
    await expect(dot).toContainText('< 0');
    await expect(page.locator('.degenerate-note')).toBeVisible();
    await expect(followed).toHaveAttribute('data-end', 'minus-q');
    const short = Number(await followed.getAttribute('data-turn'));
    expect(short).toBeLessThanOrEqual(Math.PI);
    await expect(followed).toContainText('(≤ 180°)');

    await page.getByRole('button', { name: /Shortest path/ }).click();
    await expect(followed).toHaveAttribute('data-end', 'q');
    const long = Number(await followed.getAttribute('data-turn'));
    expect(long).toBeGreaterThan(Math.PI);
    // The two arcs reach the same orientation: together they turn a whole 360°.
    expect(short + long).toBeCloseTo(2 * Math.PI, 9);
    await expect(followed).toContainText('(> 180°)');
    await expect.poll(() => page.url()).toContain('path=direct');

    // Negating q flips the sign of p · q; the direct path then is the short one.
    await page.getByRole('button', { name: /Replace q by −q/ }).click();
    await expect(dot).toHaveAttribute('data-sign', 'positive');
    await expect(followed).toContainText('(≤ 180°)');
    expect(Number(await followed.getAttribute('data-turn'))).toBeCloseTo(short, 9);
    expect(problems).toEqual([]);
  });
});
