/**
 * Slides 4 and 5: the Euler product written out (and in the lecture's transposed form), and the two
 * readings of one convention meeting at the same pose.
 */
import { expect, test, type Page } from '@playwright/test';
import { mat3FromEuler } from '../../src/math';
import { openWatched } from './console';

const deg = (d: number) => (d * Math.PI) / 180;

/** The entries of a matrix grid, row by row, as text. */
async function entries(page: Page, selector: string, nth = 0): Promise<string[]> {
  return page.locator(selector).nth(nth).locator('.value').allInnerTexts();
}

test.describe('euler-matrices', () => {
  test('writes the product symbolically and evaluates it for the chosen angles', async ({
    page,
  }) => {
    const problems = await openWatched(page, './slides/euler-matrices/?a1=30&a2=40&a3=-25&lang=en');
    const product = '.formula-strip .matrix-brackets.product';
    expect(await entries(page, product)).toEqual([
      'c₂c₃',
      '−c₂s₃',
      's₂',
      'c₁s₃ + s₁s₂c₃',
      'c₁c₃ − s₁s₂s₃',
      '−s₁c₂',
      's₁s₃ − c₁s₂c₃',
      's₁c₃ + c₁s₂s₃',
      'c₁c₂',
    ]);
    const m = mat3FromEuler(new Float64Array(9), [deg(30), deg(40), deg(-25)], 'XYZ');
    const expected = [0, 1, 2].flatMap((r) =>
      [0, 1, 2].map((c) => (m[3 * c + r] as number).toFixed(3).replace('-', '−')),
    );
    expect(await entries(page, '.formula-strip .matrix-brackets.numeric')).toEqual(expected);
    // Another convention, another product: proper Euler ZXZ.
    await page.getByLabel('Convention').selectOption('ZXZ');
    await expect(page.locator(product).locator('.value').first()).toHaveText('c₁c₃ − s₁c₂s₃');
    await expect(page).toHaveURL(/seq=ZXZ/);
    expect(problems).toEqual([]);
  });

  test('shows the lecture’s transposed matrix, and the same rotation in the readout', async ({
    page,
  }) => {
    await page.goto('./slides/euler-matrices/?lang=en');
    const readout = await entries(page, '.demo-readouts .matrix-brackets');
    await page.getByRole('button', { name: 'Show the lecture’s matrix' }).click();
    await expect(page).toHaveURL(/seq=xyz/);
    await expect(page.getByRole('button', { name: /row vectors/ })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    const product = '.formula-strip .matrix-brackets.product';
    // The lecture's first row: c_y c_z, c_y s_z, −s_y (with 1, 2, 3 for x, y, z).
    expect((await entries(page, product)).slice(0, 3)).toEqual(['c₂c₃', 'c₂s₃', '−s₂']);
    // The lecture's Rx: +s above the diagonal.
    expect(await entries(page, '.formula-strip .matrix-brackets.symbolic')).toEqual([
      '1',
      '0',
      '0',
      '0',
      'c₁',
      's₁',
      '0',
      '−s₁',
      'c₁',
    ]);
    await expect(page.locator('.formula-note')).toContainText('matrix on the lecture’s slide');
    // The shown matrix is Rᵀ of the rotation in the readout (now xyz).
    const r = await entries(page, '.demo-readouts .matrix-brackets');
    const shown = await entries(page, '.formula-strip .matrix-brackets.numeric');
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 3; j++) expect(shown[3 * i + j]).toBe(r[3 * j + i]);
    expect(r).not.toEqual(readout);
  });
});

test.describe('euler-sequences', () => {
  test('the two readings differ on the way and meet at the end', async ({ page }) => {
    const problems = await openWatched(page, './slides/euler-sequences/?t=1.5&lang=en');
    const distance = page.locator('.reading-distance');
    await expect(distance).toContainText('differ by a rotation of');
    await expect(page.locator('.reading-title').nth(1)).toContainText('zyx (γ, β, α), extrinsic');
    await expect(page.locator('.reading-steps li.current')).toHaveCount(2);
    await page.getByRole('button', { name: 'Next turn ▶' }).click();
    await expect(page).toHaveURL(/t=2/);
    await expect(distance).toContainText('differ');
    await page.getByRole('button', { name: 'Next turn ▶' }).click();
    await expect(distance).toHaveText(
      'Same orientation: both readings have arrived at the same place.',
    );
    const left = await entries(page, '.reading');
    const right = await entries(page, '.reading', 1);
    expect(left).toEqual(right);
    expect(problems).toEqual([]);
  });

  test('all 24 conventions are one click away, and the opposite reading follows', async ({
    page,
  }) => {
    await page.goto('./slides/euler-sequences/?lang=en');
    await expect(page.locator('.radio-buttons input[type="radio"]')).toHaveCount(14);
    await page.getByRole('radio', { name: /^ZXZ/ }).check({ force: true });
    await page.getByRole('radio', { name: /^extrinsic/ }).check({ force: true });
    await expect(page).toHaveURL(/seq=zxz/);
    await expect(page.locator('.reading-title').nth(1)).toContainText('ZXZ (γ, β, α), intrinsic');
    await expect(page.locator('.reading-distance')).toHaveText(/^Same orientation/);
    // Playing from the start goes through the turns and stops at the end.
    await page.getByRole('button', { name: '◀ Previous turn' }).click();
    await page.getByRole('button', { name: '▶ Play' }).click();
    await expect(page.locator('.reading-distance')).toHaveText(/^Same orientation/, {
      timeout: 10_000,
    });
    await expect(page.getByRole('button', { name: '▶ Play' })).toBeVisible();
  });
});
