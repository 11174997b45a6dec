/**
 * Slides 17–22: the sphere rotation, the table of 1, i, j, k, the properties checked with numbers,
 * unit quaternions (the 3D angle is twice the 4D one), the product calculator against the
 * library's `hamilton`, and composing rotations in both orders.
 */
import { expect, test, type Locator, type Page } from '@playwright/test';
import { afterRender } from './frames';
import {
  angle4D,
  hamilton,
  pointFromLongitudeLatitude,
  quatFromAxisAngle,
  rotationAngleBetween,
} from '../../src/math';
import { openWatched } from './console';
import { distinctColours } from './pixels';

const deg = (d: number) => (d * Math.PI) / 180;
const degrees = (radians: number) => `${((radians * 180) / Math.PI).toFixed(1)}°`;
/** English readouts use a true minus sign. */
const fixed = (x: number, digits: number) => x.toFixed(digits).replace('-', '−');
const scalarFirst = (q: ArrayLike<number>, digits: number) => {
  const [x, y, z, w] = [0, 1, 2, 3].map((i) => q[i] as number) as [number, number, number, number];
  const term = (c: number, unit: string) =>
    fixed(c, digits).startsWith('−')
      ? ` − ${fixed(-c, digits)}${unit}`
      : ` + ${fixed(c, digits)}${unit}`;
  return `${fixed(w, digits)}${term(x, 'i')}${term(y, 'j')}${term(z, 'k')}`;
};

/** Types a quaternion into its four fields (scalar first) and commits the group with Enter. */
async function typeQuaternion(page: Page, name: string, scalarFirstValues: number[]) {
  for (const [i, value] of scalarFirstValues.entries()) {
    await page.getByLabel(`${name}${'₀₁₂₃'[i]}`, { exact: true }).fill(String(value));
  }
  await page.getByLabel(`${name}₃`, { exact: true }).press('Enter');
}

/** The number in the last "= …°" of a readout. */
async function lastAngle(locator: Locator): Promise<number> {
  const text = await locator.innerText();
  const match = /(−?\d+(?:\.\d+)?)°(?!.*°)/.exec(text);
  if (!match) throw new Error(`no angle in "${text}"`);
  return Number(match[1]!.replace('−', '-'));
}

test.describe('quaternion-product', () => {
  test('the calculator’s result is the library’s hamilton product, term by term', async ({
    page,
  }) => {
    const problems = await openWatched(page, './slides/quaternion-product/?lang=en');
    await typeQuaternion(page, 'p', [0.5, -1.25, 2, 3]);
    await typeQuaternion(page, 'q', [-2, 0.75, 1.5, -0.5]);
    await expect(page).toHaveURL(/p=-1\.25,2,3,0\.5/);
    await expect(page).toHaveURL(/q=0\.75,1\.5,-0\.5,-2/);
    const p = [-1.25, 2, 3, 0.5];
    const q = [0.75, 1.5, -0.5, -2];
    const pq = hamilton(new Float64Array(4), p, q);
    const qp = hamilton(new Float64Array(4), q, p);
    await expect(page.locator('.product-result')).toHaveText(`pq = ${scalarFirst(pq, 4)}`);
    await expect(page.locator('.reversed-result')).toHaveText(`qp = ${scalarFirst(qp, 4)}`);
    await expect(page.locator('.library-check')).toContainText('✓ Equal to the library’s product');
    // The readout in the lecture's order: q0 is the scalar.
    const readout = await page.locator('.demo-readouts .quaternion-readout .value').allInnerTexts();
    expect(readout).toEqual([pq[3], pq[0], pq[1], pq[2]].map((c) => fixed(c, 4)));
    // Sixteen terms; p1q3 carries ik = −j (erratum 4), not jk.
    await expect(page.locator('.term-cell')).toHaveCount(16);
    const p1q3 = page.locator('[data-term="p1q3"]');
    await expect(p1q3.locator('.term-symbolic')).toHaveText('p₁q₃ ik');
    await expect(p1q3.locator('.term-rule')).toHaveText('ik = −j');
    // p1 = −1.25, q3 = −0.5: −(−1.25)(−0.5) = −0.625 on j.
    await expect(p1q3.locator('.term-value')).toHaveText('−(−1.250)·(−0.500) = −0.625 j');
    await expect(page.locator('[data-term="p2q3"] .term-symbolic')).toHaveText('p₂q₃ jk');
    // The grouped sums end in the product's components.
    const sums = await page.locator('.regrouped-line strong').allInnerTexts();
    expect(sums).toEqual([pq[3], pq[0], pq[1], pq[2]].map((c) => fixed(c, 3)));
    // qp written with each language's separators, as every other quaternion of the site.
    const flips = page.locator('.readout-line').filter({ hasText: 'flips only the sign' });
    await expect(flips).toContainText(`⟨${fixed(qp[3] as number, 3)}, (`);
    await page.goto(page.url().replace('lang=en', 'lang=pt'));
    const troca = page.locator('.readout-line').filter({ hasText: 'troca só o sinal' });
    await expect(troca).toContainText(`⟨${fixed(qp[3] as number, 3).replace('.', ',')}; (`);
    expect(problems).toEqual([]);
  });

  test('a bad component is refused at the field, with no NaN anywhere', async ({ page }) => {
    await page.goto('./slides/quaternion-product/?lang=en');
    const before = await page.locator('.product-result').innerText();
    await page.getByLabel('q₂', { exact: true }).fill('abc');
    await page.getByLabel('q₂', { exact: true }).press('Enter');
    await expect(page.getByLabel('q₂', { exact: true })).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.quaternion-fields').nth(1).locator('.field-error')).toContainText(
      'Each field needs a number',
    );
    await expect(page.locator('.product-result')).toHaveText(before);
    await expect(page.locator('body')).not.toContainText('NaN');
  });
});

test.describe('quaternions', () => {
  test('the table holds Hamilton’s sixteen products, and a click explains one', async ({
    page,
  }) => {
    const problems = await openWatched(page, './slides/quaternions/?lang=en');
    const expected = [
      ['1', 'i', 'j', 'k'],
      ['i', '−1', 'k', '−j'],
      ['j', '−k', '−1', 'i'],
      ['k', 'j', '−i', '−1'],
    ];
    const units = ['1', 'i', 'j', 'k'];
    for (const [r, row] of expected.entries()) {
      for (const [c, value] of row.entries()) {
        await expect(
          page.locator(`.unit-cell[data-row="${units[r]}"][data-col="${units[c]}"]`),
        ).toHaveText(value);
      }
    }
    const explanation = page.locator('.unit-explanation');
    await expect(explanation).toContainText('ij = k');
    await page.getByRole('button', { name: 'j × i = −k' }).click();
    await expect(page.getByRole('button', { name: 'j × i = −k' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await expect(explanation).toContainText('ji = −k');
    await expect(explanation).toContainText('ji = −ij = −k');
    await expect(page).toHaveURL(/row=j&col=i/);
    await expect(page.locator('.demo-readouts .big-readout')).toHaveText('j · i = −k');
    await expect(page.locator('.demo-readouts')).toContainText('180.0° about z');
    // The keyboard: arrows move through the table (focus stays on the chosen cell).
    await page.keyboard.press('ArrowRight');
    await expect(page.getByRole('button', { name: 'j × j = −1' })).toBeFocused();
    await expect(page.getByRole('button', { name: 'j × j = −1' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    // j is the column's default, so the address leaves it out.
    await expect(page).toHaveURL(/row=j$/);
    await expect(explanation).toContainText('j² = −1');
    await page.getByRole('button', { name: 'i × i = −1' }).click();
    await expect(explanation).toContainText('i² = −1');
    await expect(page.locator('.demo-readouts')).toContainText('As a rotation: none');
    expect(problems).toEqual([]);
  });

  test('as rotations, i then j ends where k alone does', async ({ page }) => {
    await page.goto('./slides/quaternions/?row=j&col=i&lang=en');
    const values = page.locator('.demo-readouts .quaternion-readout .value');
    await expect(values).toHaveText(['0.0000', '0.0000', '0.0000', '−1.0000']);
    // Halfway through the first turn (i, about x): 90° about x.
    const first = page.getByLabel('1st, the column: i, half turn about x (degrees)');
    await first.fill('90');
    await first.press('Enter');
    await expect(page.locator('.demo-readouts')).toContainText('On the way');
  });

  test('once i × j is done, the arrow is on z, as for k alone', async ({ page }) => {
    const problems = await openWatched(page, './slides/quaternions/?row=1&col=k&lang=en');
    // The canvas alone: the labels over it name the product, which differs.
    await page.locator('.stage-labels').evaluate((labels) => (labels.style.visibility = 'hidden'));
    const canvas = page.locator('.stage-canvas');
    await expect.poll(() => distinctColours(page, canvas), { timeout: 60_000 }).toBeGreaterThan(12);
    await expect(page.locator('.demo-readouts')).toContainText('180.0° about z (the arrow)');
    const k = await canvas.screenshot();
    // i j ends as k does: the same cube and, with both turns done, the same arrow (not x, the
    // last turn's axis).
    for (const name of ['i × j = k', 'j × i = −k']) {
      await page.getByRole('button', { name }).click();
      await expect(page.locator('.demo-readouts')).toContainText('180.0° about z (the arrow)');
      await expect.poll(async () => (await canvas.screenshot()).equals(k)).toBe(true);
    }
    // Halfway through i's turn the arrow is on x: the picture is no longer k's.
    await page.getByRole('button', { name: 'i × j = k' }).click();
    const row = page.getByLabel('2nd, the row: i, half turn about x (degrees)');
    await row.fill('90');
    await row.press('Enter');
    await expect(page.locator('.demo-readouts')).toContainText('On the way');
    await expect.poll(async () => (await canvas.screenshot()).equals(k)).toBe(false);
    expect(problems).toEqual([]);
  });
});

test.describe('quaternion-properties', () => {
  async function expectIdentities(page: Page) {
    const rows = page.locator('.identity-table tbody tr');
    await expect(rows).toHaveCount(10);
    await expect(page.locator('tr[data-formula="pq ≠ qp"] .identity-verdict')).toHaveText(
      '≠ they differ',
    );
    const sides = await page.locator('tr[data-formula="pq ≠ qp"] .identity-side').allInnerTexts();
    expect(sides[0]!.replace('pq =', '')).not.toBe(sides[1]!.replace('qp =', ''));
    for (const formula of [
      '(pq)r = p(qr)',
      'p(q + r) = pq + pr',
      '(p + q)r = pr + qr',
      'αq = qα',
      '(αp)q = α(pq) = p(αq)',
      'q q⁻¹ = q⁻¹ q = 1',
      '|pq| = |p| |q|',
      '(pq)* = q* p*',
    ]) {
      await expect(page.locator(`tr[data-formula="${formula}"] .identity-verdict`)).toHaveText(
        '= ✓',
      );
    }
    await expect(page.locator('.identity.bad')).toHaveCount(0);
    await expect(page.locator('.demo-readouts .big-readout')).toHaveText(
      'pq ≠ qp; 9 of 9 identities hold',
    );
  }

  test('pq ≠ qp while every other identity holds, for a rolled triple too', async ({ page }) => {
    const problems = await openWatched(page, './slides/quaternion-properties/?lang=en');
    await expectIdentities(page);
    const p0 = await page.getByLabel('p₀', { exact: true }).inputValue();
    await page.getByRole('button', { name: 'Roll new p, q, r' }).click();
    await expect(page).toHaveURL(/seed=1844/);
    await expect(page.getByLabel('p₀', { exact: true })).not.toHaveValue(p0);
    await expectIdentities(page);
    // A typed q: the inverse is ⟨q0, −v⟩/|q|².
    await typeQuaternion(page, 'q', [1, 1, 1, 1]);
    await expect(page.locator('tr[data-formula="q q⁻¹ = q⁻¹ q = 1"] .identity-note')).toHaveText(
      'q⁻¹ = ⟨q₀, −v⟩ / |q|² = 0.2500 − 0.2500i − 0.2500j − 0.2500k',
    );
    await expectIdentities(page);
    expect(problems).toEqual([]);
  });

  test('parallel vector parts commute, and q = 0 has no inverse', async ({ page }) => {
    await page.goto('./slides/quaternion-properties/?lang=en&p=1,2,3,4&q=2,4,6,-1&r=0,0,0,0');
    await expect(page.locator('tr[data-formula="pq ≠ qp"] .identity-verdict')).toHaveText('= ✓');
    await expect(page.locator('tr[data-formula="pq ≠ qp"]')).toContainText('Here they commute');
    await page.goto('./slides/quaternion-properties/?lang=en&q=0,0,0,0');
    await expect(page.locator('tr[data-formula="q q⁻¹ = q⁻¹ q = 1"]')).toContainText(
      'q = 0 has no inverse',
    );
    await expect(page.locator('body')).not.toContainText(/NaN|Infinity/);
  });
});

test.describe('unit-quaternions', () => {
  for (const [name, query, negative] of [
    ['with p·q > 0', 'pa=60&qlon=30&qlat=20&qa=150', false],
    ['with p·q < 0, to the nearer −q', 'pa=60&qlon=30&qlat=20&qa=320', true],
    ['with −q chosen', 'pa=60&qlon=30&qlat=20&qa=150&neg=1', true],
  ] as const) {
    test(`the 3D angle is twice the 4D angle to the nearer representative, ${name}`, async ({
      page,
    }) => {
      await page.goto(`./slides/unit-quaternions/?lang=en&${query}`);
      const params = new URLSearchParams(query);
      const qAxis = pointFromLongitudeLatitude(new Float64Array(3), deg(30), deg(20));
      const p = quatFromAxisAngle(new Float64Array(4), [0, 0, 1], deg(60));
      const q = quatFromAxisAngle(new Float64Array(4), qAxis, deg(Number(params.get('qa'))));
      const negated = params.get('neg') === '1';
      if (negated) for (let i = 0; i < 4; i++) q[i] = -q[i]!;
      // With −q chosen the readouts name it: p · (−q).
      const used = negated ? '(−q)' : 'q';
      const phi = angle4D(p, q);
      const theta = rotationAngleBetween(p, q);
      await expect(page.locator('.demo-readouts')).toContainText(
        `φ = arccos(p · ${used}) = ${degrees(phi)}`,
      );
      const rotation = page.locator('.demo-readouts .big-readout');
      await expect(rotation).toContainText(`θ = ${degrees(theta)}`);
      const nearer = Math.min(phi, Math.PI - phi);
      await expect(rotation).toContainText(`2 × ${degrees(nearer)}`);
      expect(Math.abs(theta - 2 * nearer)).toBeLessThan(1e-12);
      await expect(page.locator('.demo-readouts')).toContainText(
        negated
          ? 'p · (−q) < 0: q is nearer to p'
          : negative
            ? 'p · q < 0: −q is nearer to p'
            : 'p · q ≥ 0: q is already the nearer',
      );
    });
  }

  test('−q is the same rotation: the 3D angle stays, the 4D angle becomes 180° − φ', async ({
    page,
  }) => {
    await page.goto('./slides/unit-quaternions/?lang=en');
    const rotation = page.locator('.demo-readouts .big-readout');
    const before = await rotation.innerText();
    await page.getByRole('button', { name: 'Use −q instead of q (same rotation)' }).click();
    await expect(page).toHaveURL(/neg=1/);
    // The readouts now name the quaternion they use −q.
    await expect(page.locator('.demo-readouts')).toContainText('φ = arccos(p · (−q)) = 112.9°');
    await expect(page.locator('.demo-readouts')).toContainText('p · (−q) < 0: q is nearer to p.');
    await expect(rotation).toHaveText(before);
  });
});

test.describe('sphere-rotation', () => {
  test('dragging P′ on the sphere changes the angle, as its new place says', async ({ page }) => {
    const problems = await openWatched(page, './slides/sphere-rotation/?lang=en');
    const angleLine = page.locator('.demo-readouts .big-readout');
    await expect(angleLine).toHaveText('θ = atan2(|P × P′|, P · P′) = 114.8°');
    const canvas = page.locator('.stage-canvas');
    const box = (await canvas.boundingBox())!;
    // The label P′ is pinned to the point itself (its transform is the point on the canvas).
    await expect
      .poll(() => page.locator('.stage-label.handle-b').evaluate((e) => e.style.transform))
      .toMatch(/translate/);
    const transform = await page
      .locator('.stage-label.handle-b')
      .evaluate((e) => e.style.transform);
    const [x, y] = /translate\(([-\d.]+)px, ([-\d.]+)px\)/.exec(transform)!.slice(1).map(Number);
    const start = { x: box.x + x!, y: box.y + y! };
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) await page.mouse.move(start.x - 10 * k, start.y + 9 * k);
    await page.mouse.up();
    await expect(page).toHaveURL(/lon2=/);
    const url = new URL(page.url());
    const lon2 = Number(url.searchParams.get('lon2') ?? 120);
    const lat2 = Number(url.searchParams.get('lat2') ?? 40);
    expect([lon2, lat2]).not.toEqual([120, 40]);
    // The readout is the angle between P and the dragged P′.
    const p = pointFromLongitudeLatitude(new Float64Array(3), deg(10), deg(-15));
    const pPrime = pointFromLongitudeLatitude(new Float64Array(3), deg(lon2), deg(lat2));
    const cross = Math.hypot(
      p[1]! * pPrime[2]! - p[2]! * pPrime[1]!,
      p[2]! * pPrime[0]! - p[0]! * pPrime[2]!,
      p[0]! * pPrime[1]! - p[1]! * pPrime[0]!,
    );
    const theta = Math.atan2(cross, p[0]! * pPrime[0]! + p[1]! * pPrime[1]! + p[2]! * pPrime[2]!);
    await expect(angleLine).toHaveText(`θ = atan2(|P × P′|, P · P′) = ${degrees(theta)}`);
    expect(Math.abs((await lastAngle(angleLine)) - 114.8)).toBeGreaterThan(5);
    // The slider shows where the drag left P′, and the camera did not move.
    await expect(page.getByLabel('P′: longitude (degrees)')).toHaveValue(lon2.toFixed(1));
    expect(problems).toEqual([]);
  });

  test('P′ = ±P leaves the axis undefined, and says so', async ({ page }) => {
    await page.goto('./slides/sphere-rotation/?lang=en');
    await page.getByRole('button', { name: 'P′ opposite P' }).click();
    await expect(page.locator('.degenerate-note')).toContainText('P′ = −P: every great circle');
    await expect(page.locator('.demo-readouts .big-readout')).toHaveText(
      'θ = atan2(|P × P′|, P · P′) = 180.0°',
    );
    await expect(page.locator('.demo-readouts')).toContainText('n: undefined (P × P′ = 0)');
    await expect(page.locator('.demo-readouts')).toContainText('|R P − P′| < 10⁻¹²');
    await page.getByRole('button', { name: 'P′ = P' }).click();
    await expect(page.locator('.degenerate-note')).toContainText('P′ = P: there is nothing');
    await expect(page.locator('body')).not.toContainText('NaN');
  });
});

test.describe('quaternion-rotation', () => {
  const chosen = (page: Page) => page.locator('.composite.chosen');

  test('swapping the order changes the result when the axes differ, not when they agree', async ({
    page,
  }) => {
    const problems = await openWatched(page, './slides/quaternion-rotation/?lang=en');
    // q1 = 90° about x, q2 = 90° about y: q2 q1 = Ry(90°) Rx(90°).
    const q1 = quatFromAxisAngle(new Float64Array(4), [1, 0, 0], deg(90));
    const q2 = quatFromAxisAngle(new Float64Array(4), [0, 1, 0], deg(90));
    const q21 = hamilton(new Float64Array(4), q2, q1);
    const q12 = hamilton(new Float64Array(4), q1, q2);
    await expect(chosen(page)).toContainText(scalarFirst(q21, 4));
    const swap = page.getByRole('button', { name: /^Swap the order/ });
    await swap.click();
    await expect(page).toHaveURL(/order=12/);
    await expect(chosen(page)).toContainText(scalarFirst(q12, 4));
    await expect(page.locator('.order-verdict')).toContainText('q₂q₁ ≠ ±q₁q₂: different rotations');
    // The same axis: both orders agree.
    await page.getByRole('button', { name: 'a₂ = a₁ (same axis)' }).click();
    await afterRender(page);
    const same = await chosen(page).innerText();
    await swap.click();
    await expect(chosen(page)).toHaveText(same);
    const verdict = page.locator('.order-verdict');
    await expect(verdict).toContainText('q₂q₁ = q₁q₂');
    await expect(verdict).toContainText('The axes lie on one line (a₂ = ±a₁)');
    // Half turns about x and y: q₁q₂ = k, q₂q₁ = −k, opposite quaternions of one rotation.
    await page.getByRole('button', { name: 'Half turns about x and y' }).click();
    await expect(page).toHaveURL(/lang=en&th1=180&th2=180$/);
    await expect(verdict).toHaveText(
      'q₂q₁ = −q₁q₂: opposite quaternions, the same rotation. These are two half turns about perpendicular axes: the airplane does not see the order, the quaternion’s sign does.',
    );
    await expect(verdict).toHaveClass(/\bsame\b/);
    const composite = page.locator('.composite');
    await expect(composite).toHaveText([
      '0.0000 + 0.0000i + 0.0000j − 1.0000k: 180.0° about (0.000, 0.000, 1.000)',
      '0.0000 + 0.0000i + 0.0000j + 1.0000k: 180.0° about (0.000, 0.000, 1.000)',
    ]);
    expect(problems).toEqual([]);
  });

  test('q = ⟨cos θ/2, a sin θ/2⟩ follows the typed angle', async ({ page }) => {
    await page.goto('./slides/quaternion-rotation/?lang=en');
    const angle = page.getByLabel('θ₁: angle (degrees)');
    await angle.fill('360');
    await angle.press('Enter');
    await expect(page.locator('.demo-readouts')).toContainText('q₁ = ⟨cos 180.0°, a₁ sin 180.0°⟩');
    const first = page.locator('.demo-readouts .quaternion-readout').first().locator('.value');
    await expect(first).toHaveText(['−1.0000', '0.0000', '0.0000', '0.0000']);
    await expect(page.locator('.order-verdict')).toContainText(
      'q₂q₁ = q₁q₂: here the order does not matter. One of the turns is none (0° or 360°, q = ±1)',
    );
  });
});
