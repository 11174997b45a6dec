/**
 * Slides 24–26: rotating a point with the sandwich, the quaternion's matrix (checked another way,
 * and transposed as in the lecture), and the axis–angle recovery that acos gets wrong near 0.
 */
import { expect, test } from '@playwright/test';
import { mat3FromQuat, normalizeQuat, quatFromAxisAngle, rotateVec3 } from '../../src/math';
import { openWatched } from './console';

const deg = (d: number) => (d * Math.PI) / 180;
const fixed = (x: number, digits: number) => {
  const text = x.toFixed(digits);
  return /^-0\.0+$/.test(text) ? text.slice(1) : text.replace('-', '−');
};

test.describe('rotating-points', () => {
  test('r p is not a point, (r p) r⁻¹ is the rotated point, and the swapped order turns back', async ({
    page,
  }) => {
    const problems = await openWatched(
      page,
      './slides/rotating-points/?lang=en&axis=0,0,1&angle=90&v=1,0,1',
    );
    const q = quatFromAxisAngle(new Float64Array(4), [0, 0, 1], deg(90));
    const moved = rotateVec3(new Float64Array(3), q, [1, 0, 1]);
    await expect(page.locator('.moved-point')).toHaveText(
      `v′ = (${Array.from(moved, (x) => fixed(x, 3)).join(', ')})`,
    );
    await expect(page.locator('.row-result td').last()).toHaveText(
      'scalar part 0: a point again, v′',
    );
    // A point off the axis: the middle product has a non-zero scalar part.
    await page.goto('./slides/rotating-points/?lang=en&axis=1,0,0&angle=90&v=1,0,1');
    await expect(page.locator('.row-rp td.nonzero')).toContainText('≠ 0');
    await page.getByRole('button', { name: 'Swapped order: r⁻¹ p r' }).click();
    const inverse = quatFromAxisAngle(new Float64Array(4), [1, 0, 0], deg(-90));
    const back = rotateVec3(new Float64Array(3), inverse, [1, 0, 1]);
    await expect(page.locator('.moved-point')).toHaveText(
      `v′ = (${Array.from(back, (x) => fixed(x, 3)).join(', ')})`,
    );
    await expect(page).toHaveURL(/wrong=1/);
    expect(problems).toEqual([]);
  });

  test('a zero axis is refused at the field', async ({ page }) => {
    await page.goto('./slides/rotating-points/?lang=en');
    const fields = page.locator('.axis-fields input');
    for (let i = 0; i < 3; i++) await fields.nth(i).fill('0');
    await fields.nth(2).press('Enter');
    await expect(page.locator('.axis-fields .field-error')).toHaveText(
      'The axis cannot be the zero vector.',
    );
    await expect(page.locator('body')).not.toContainText('NaN');
  });
});

test.describe('quaternion-to-matrix', () => {
  test('the default q and a random one are unit: a rotation, on which both constructions agree', async ({
    page,
  }) => {
    const problems = await openWatched(page, './slides/quaternion-to-matrix/?lang=en');
    for (let i = 0; i < 3; i++) {
      await expect(page.locator('.matrix-readout .verdict')).toHaveText('✓ is a rotation');
      await expect(page.locator('.formula-agreement')).toHaveText(
        'Both constructions agree: largest difference between entries < 10⁻¹².',
      );
      await expect(page.locator('.quaternion-length')).toHaveText('|q| = 1.000000');
      await page.getByRole('button', { name: 'Random rotation' }).click();
    }
    expect(problems).toEqual([]);
  });

  test('typed to four decimals, 90° about x is a rotation up to rounding, and says how far off', async ({
    page,
  }) => {
    // |q|² = 2 · 0.7071² = 0.99998082: the formula and the sandwich differ by 1.918·10⁻⁵.
    await page.goto('./slides/quaternion-to-matrix/?lang=en&q0=0.7071&q1=0.7071&q2=0&q3=0');
    await expect(page.locator('.formula-agreement')).toHaveText(
      'Both constructions agree up to the rounding of |q|: largest difference between entries 1.9·10⁻⁵.',
    );
    await expect(page.locator('.formula-agreement')).not.toHaveClass(/\bbad\b/);
    await expect(page.locator('.matrix-readout .verdict')).toHaveText(
      '≈ a rotation, up to rounding',
    );
    await expect(page.locator('.quaternion-length')).toHaveText('|q| = 0.999990');
    await expect(page.locator('.quaternion-length')).not.toHaveClass(/\bbad\b/);
    await expect(page.locator('.unit-warning')).toContainText(
      'Nearly 1, as close as four decimals allow',
    );
    await page.getByRole('button', { name: 'Normalize q' }).click();
    await expect(page.locator('.matrix-readout .verdict')).toHaveText('✓ is a rotation');
    await expect(page.locator('.unit-warning')).toBeHidden();
  });

  test('q = 2: the formula still gives the identity, and the warning says why', async ({
    page,
  }) => {
    await page.goto('./slides/quaternion-to-matrix/?lang=en&q0=2&q1=0&q2=0&q3=0');
    await expect(page.locator('.matrix-readout .verdict')).toHaveText('✓ is a rotation');
    await expect(page.locator('.unit-warning')).toContainText(
      'Here it still gives the identity only because the vector part is zero',
    );
    await expect(page.locator('.unit-warning')).toHaveClass(/\bbad\b/);
  });

  test('the formula matches the sandwich for a unit q, and breaks for a non-unit one', async ({
    page,
  }) => {
    const problems = await openWatched(
      page,
      './slides/quaternion-to-matrix/?lang=en&q0=0.5&q1=0.5&q2=0.5&q3=0.5',
    );
    await expect(page.locator('.formula-agreement')).toHaveText(/^Both constructions agree/);
    const m = mat3FromQuat(new Float64Array(9), [0.5, 0.5, 0.5, 0.5]);
    const rows = [0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => fixed(m[3 * c + r] as number, 3)));
    const numeric = page.locator('.formula-strip .matrix-brackets.numeric').first();
    await expect(numeric.locator('.value')).toHaveText(rows);
    // −q: the same matrix.
    await page.getByRole('button', { name: 'Replace q by −q' }).click();
    await expect(page).toHaveURL(/q0=-0\.5/);
    await expect(numeric.locator('.value')).toHaveText(rows);
    // The lecture's form is the transpose.
    await page.getByRole('button', { name: /lecture’s form/ }).click();
    const transposed = [0, 1, 2].flatMap((r) =>
      [0, 1, 2].map((c) => fixed(m[3 * r + c] as number, 3)),
    );
    await expect(numeric.locator('.value')).toHaveText(transposed);
    await page.getByRole('button', { name: /lecture’s form/ }).click();
    // A non-unit q: no longer a rotation, and the two constructions part ways.
    const q0 = page.locator('.quaternion-fields input').first();
    await q0.fill('2');
    await q0.press('Enter');
    await expect(page.locator('.matrix-readout .verdict')).toHaveText('✗ is not a rotation');
    await expect(page.locator('.formula-agreement')).toHaveText(/^The two constructions disagree/);
    await page.getByRole('button', { name: 'Normalize q' }).click();
    await expect(page.locator('.matrix-readout .verdict')).toHaveText('✓ is a rotation');
    const unit = normalizeQuat(new Float64Array(4), [-0.5, -0.5, -0.5, 2]);
    await expect(q0).toHaveValue(fixed(unit[3] as number, 4));
    expect(problems).toEqual([]);
  });
});

test.describe('quaternion-to-axis-angle', () => {
  test('acos gives θ = 0 and an axis v/0 at θ = 10⁻⁹, v still holding θ/2, while atan2 recovers angle and axis', async ({
    page,
  }) => {
    const problems = await openWatched(
      page,
      './slides/quaternion-to-axis-angle/?lang=en&theta=1e-9',
    );
    // q₀ rounds to 1 but |v| = sin(θ/2) does not: the division is v/0, not 0/0.
    await expect(page.locator('.by-acos td').nth(2)).toHaveText('infinite (v/0, with v ≠ 0)');
    await expect(page.locator('.by-atan2 td').first()).toHaveText('1.00·10⁻⁹ rad');
    await expect(page.locator('.by-atan2 td').nth(2)).toHaveText('(0.4800, 0.6000, 0.6400)');
    await expect(page.locator('.recovery-verdict')).toHaveText(
      'The lecture’s formula gives no axis at all here: q₀ rounded to 1, acos gave θ = 0 and the axis becomes v/0, yet v is not zero: |v| = 5.00·10⁻¹⁰, nearly θ/2. atan2 recovers both angle and axis.',
    );
    for (const readout of [page.locator('.demo-readouts'), page.locator('.recovery-table')])
      await expect(readout).not.toContainText('0/0');
    await expect(page.locator('.plot canvas').first()).toBeVisible();
    await expect(page.locator('body')).not.toContainText(/NaN|Infinity/);
    expect(problems).toEqual([]);
  });

  test('in single precision acos is percent-level wrong at 10⁻³, and both agree at π', async ({
    page,
  }) => {
    await page.goto('./slides/quaternion-to-axis-angle/?lang=en&theta=0.001&precision=float32');
    // The acos row is flagged (relative error above 10⁻³), the atan2 row is not.
    await expect(page.locator('.by-acos')).toHaveClass(/failing/);
    await expect(page.locator('.by-atan2')).not.toHaveClass(/failing/);
    await expect(page.locator('.recovery-verdict')).toHaveText(
      /^acos is losing precision: a relative error of 0\.0\d+, against \S+·10⁻\S+ with atan2\.$/,
    );
    await expect(page.locator('.q0-gap')).toContainText('rounding eats those digits');
    await page.getByRole('button', { name: 'θ = π' }).click();
    await expect(page.locator('.recovery-verdict')).toHaveText(
      'At this angle both formulas agree.',
    );
    await expect(page.locator('.q0-gap')).toHaveText(
      '1 − q₀ = 1.0000: with q₀ far from ±1, acos loses no digits.',
    );
    await expect(page).toHaveURL(/theta=3\.14159/);
  });

  test('the presets are named once, and again only when the preferences change', async ({
    page,
  }) => {
    await page.goto('./slides/quaternion-to-axis-angle/?lang=en');
    const presets = page.getByRole('button', { name: /^θ = / });
    await expect(presets).toHaveText(['θ = 0.0100', 'θ = 1.00·10⁻⁴', 'θ = 1.00·10⁻⁸', 'θ = π']);
    // Count what is written into the buttons while the reader moves the angle.
    await presets.first().evaluate((button) => {
      const row = button.parentElement as HTMLElement;
      const counter = window as unknown as { presetWrites: number };
      counter.presetWrites = 0;
      new MutationObserver((records) => (counter.presetWrites += records.length)).observe(row, {
        subtree: true,
        childList: true,
        characterData: true,
      });
    });
    const decade = page.getByRole('slider', { name: /Small angles/ });
    await decade.focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowLeft');
    await presets.last().click();
    await expect(page).toHaveURL(/theta=3\.14159/);
    expect(
      await page.evaluate(() => (window as unknown as { presetWrites: number }).presetWrites),
    ).toBe(0);
    // In Portuguese the names follow the decimal comma.
    await page.getByRole('button', { name: 'PT', exact: true }).click();
    await expect(presets.first()).toHaveText('θ = 0,0100');
  });
});
