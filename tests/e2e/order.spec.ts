/**
 * Slides 6–8 (commutativity, equivalences, rotation order): the numbers a student must see, and
 * the interactions that change them.
 */
import { expect, test, type Locator, type Page } from '@playwright/test';
import { openSlide } from './console';
import { distinctColours } from './pixels';

/** A matrix readout's entries, row by row, as numbers (pt-BR or English notation). */
async function entries(matrix: Locator): Promise<number[]> {
  const cells = await matrix.locator('.matrix-grid [role="cell"]').allInnerTexts();
  return cells.map((text) => Number(text.replace('−', '-').replace(',', '.')));
}

const rounded = (values: number[]) => values.map((v) => Math.round(v) + 0);

test.describe('commutativity', () => {
  test('shows the true products of Rx(90°) and Ry(90°) in both orders, and ‖A − B‖ = √6', async ({
    page,
  }) => {
    const problems = await openSlide(page, 'commutativity');
    const [a, b] = [0, 1].map((i) => page.locator('.demo-readouts .sequence-readout').nth(i));
    await expect(a!.locator('.formula-line')).toHaveText('A = Rx(90°) · Ry(90°)');
    await expect(b!.locator('.formula-line')).toHaveText('B = Ry(90°) · Rx(90°)');
    // Erratum 2: not Rx(90°) and Ry(90°), as the lecture printed.
    const matrixA = await entries(a!);
    const matrixB = await entries(b!);
    expect(rounded(matrixA)).toEqual([0, 0, 1, 1, 0, 0, 0, 1, 0]);
    expect(rounded(matrixB)).toEqual([0, 1, 0, 0, 0, -1, -1, 0, 0]);
    for (const v of [...matrixA, ...matrixB])
      expect(Math.abs(v - Math.round(v))).toBeLessThan(1e-9);
    const readouts = page.locator('.demo-readouts');
    await expect(readouts.locator('.distance-line')).toHaveText(
      `‖A − B‖ = ${Math.sqrt(6).toFixed(4).replace('.', ',')}`,
    );
    await expect(readouts.locator('.angle-line')).toContainText('120°');
    await expect(readouts.locator('.verdict-line')).toContainText('A ≠ B');
    expect(problems).toEqual([]);
  });

  test('the same axis twice commutes, typed or from a link', async ({ page }) => {
    await openSlide(page, 'commutativity');
    await page.getByRole('combobox', { name: 'Q, o fator da direita: eixo' }).selectOption('x');
    const angle = page.getByRole('textbox', { name: /P, o fator da esquerda: ângulo/ });
    await angle.fill('30');
    await angle.press('Enter');
    const readouts = page.locator('.demo-readouts');
    await expect(readouts.locator('.distance-line')).toHaveText('‖A − B‖ = 0 (< 10⁻⁹)');
    await expect(readouts.locator('.verdict-line')).toContainText('A = B');
    await expect(readouts.locator('.verdict-line')).toContainText('mesmo eixo');
    await expect.poll(() => new URL(page.url()).search).toContain('qAxis=x');
    await expect.poll(() => new URL(page.url()).search).toContain('pAngle=30');
    // Two half-turns about different axes commute too, and the link says so.
    await openSlide(page, 'commutativity', '?pAngle=180&qAngle=180&lang=en');
    await expect(readouts.locator('.verdict-line')).toContainText('Two half-turns');
    await expect(readouts.locator('.distance-line')).toHaveText('‖A − B‖ = 0 (< 10⁻⁹)');
  });

  test('steps from the identity through each factor, and the units switch reaches the formulas', async ({
    page,
  }) => {
    await openSlide(page, 'commutativity');
    const status = page.locator('.step-status');
    await page.getByRole('button', { name: 'Voltar ao início' }).click();
    await expect(status).toContainText('Início');
    await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe('0');
    await expect(status).toContainText('A gira Ry(90°) em torno do eixo y do mundo');
    await page.getByRole('button', { name: 'Passo ▶', exact: true }).click();
    await expect(status).toContainText('Passo 1 de 2 feito', { timeout: 15_000 });
    await expect(status).toContainText('A gira Rx(90°) em torno do eixo x do mundo');
    await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe('1');
    // The factor being applied is marked in the product.
    await page.locator('.step-range').evaluate((range: HTMLInputElement) => {
      range.value = '1.5';
      range.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await expect(page.locator('.demo-readouts .factor.current').first()).toHaveText('Rx(90°)');
    await expect
      .poll(() => distinctColours(page, page.locator('.stage-canvas')))
      .toBeGreaterThan(12);
    await page.getByRole('button', { name: 'rad', exact: true }).click();
    await expect(page.locator('.demo-readouts .formula-line').first()).toHaveText(
      'A = Rx(1,571 rad) · Ry(1,571 rad)',
    );
  });

  test('with reduced motion a step jumps at once', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openSlide(page, 'commutativity', '?t=0');
    await page.getByRole('button', { name: 'Passo ▶', exact: true }).click();
    await expect(page.locator('.step-range')).toHaveValue('1');
    await expect(page.getByRole('button', { name: /Animar/ })).toHaveAttribute(
      'aria-pressed',
      'false',
    );
  });
});

test.describe('equivalences', () => {
  test('Ry(180°)Rx(180°) and Rz(180°) are one orientation; a changed angle breaks it', async ({
    page,
  }) => {
    const problems = await openSlide(page, 'equivalences');
    const readouts = page.locator('.demo-readouts');
    await expect(readouts.locator('.formula-line').first()).toHaveText('A = Ry(180°) · Rx(180°)');
    await expect(readouts.locator('.formula-line').nth(1)).toHaveText('B = Rz(180°)');
    await expect(readouts.locator('.distance-line')).toHaveText('‖A − B‖ = 0 (< 10⁻⁹)');
    await expect(readouts.locator('.verdict-line')).toContainText('Mesma orientação');
    // Same rotation, opposite quaternions.
    await expect(readouts.locator('.sign-line')).toContainText('qA = −qB');
    const a = readouts.locator('.sequence-readout').first();
    expect(rounded(await entries(a))).toEqual([-1, 0, 0, 0, -1, 0, 0, 0, 1]);

    const second = page.getByRole('textbox', { name: /A, 2º giro: ângulo/ });
    await second.fill('170');
    await second.press('Enter');
    // Ry(170°)Rx(180°) is 10° away from Rz(180°): ‖A − B‖ = 2√2 sin 5°.
    const expected = (2 * Math.SQRT2 * Math.sin((5 * Math.PI) / 180)).toFixed(4).replace('.', ',');
    await expect(readouts.locator('.distance-line')).toHaveText(`‖A − B‖ = ${expected}`);
    await expect(readouts.locator('.verdict-line')).toContainText('Orientações diferentes');
    await expect(readouts.locator('.angle-line')).toContainText('10°');
    await expect.poll(() => new URL(page.url()).searchParams.get('A')).toBe('x180,y170');
    expect(problems).toEqual([]);
  });

  test('intrinsic XYZ(a, b, c) equals extrinsic zyx(c, b, a); rows can be emptied', async ({
    page,
  }) => {
    await openSlide(page, 'equivalences', '?lang=en');
    // A turn added to a sequence shown at its end keeps it at the end.
    await page.getByRole('combobox', { name: 'A, turn 3: axis' }).selectOption('z');
    await expect(page.locator('.step-range')).toHaveValue('3');
    await expect(page.locator('.step-status')).toContainText('both sequences have finished');
    await page.getByRole('button', { name: 'Intrinsic XYZ = extrinsic zyx' }).click();
    const readouts = page.locator('.demo-readouts');
    await expect(readouts.locator('.convention-line').first()).toHaveText(
      'Euler angles: intrinsic convention XYZ(30°; 45°; 60°)',
    );
    await expect(readouts.locator('.convention-line').nth(1)).toHaveText(
      'Euler angles: extrinsic convention zyx(60°; 45°; 30°)',
    );
    await expect(readouts.locator('.verdict-line')).toContainText('Same orientation');
    // Emptying B's last row leaves Ry(45°)Rz(60°): no longer the same.
    await page.getByRole('combobox', { name: 'B, turn 3: axis' }).selectOption('-');
    await expect(readouts.locator('.formula-line').nth(1)).toHaveText('B = Ry(45°) · Rz(60°)');
    await expect(readouts.locator('.verdict-line')).toContainText('Different orientations');
    await expect.poll(() => new URL(page.url()).searchParams.get('B')).toBe('z60,y45');
  });

  test('a malformed sequence in the link is reported and the default used', async ({ page }) => {
    const problems = await openSlide(page, 'equivalences', '?A=q90,x1&B=x10,y20,z30,x40');
    await expect(page.locator('.url-notice li')).toHaveCount(2);
    await expect(page.locator('.url-notice')).toContainText('"q90"');
    await expect(page.locator('.demo-readouts .verdict-line')).toContainText('Mesma orientação');
    expect(problems).toEqual([]);
  });
});

test.describe('rotation order', () => {
  const poseNow = (page: Page) => page.locator('.demo-readouts .matrix-readout').first();
  const finals = (page: Page) => page.locator('.demo-readouts .reading-pair .sequence-readout');

  test('the same angles read about the world and the body axes end in different poses', async ({
    page,
  }) => {
    const problems = await openSlide(page, 'rotation-order');
    const body = await entries(poseNow(page));
    expect(await entries(finals(page).first())).toEqual(body);
    await page.getByRole('button', { name: 'Eixos do mundo (fixos)' }).click();
    await expect.poll(() => entries(poseNow(page))).not.toEqual(body);
    const world = await entries(poseNow(page));
    expect(await entries(finals(page).nth(1))).toEqual(world);
    await expect(page.locator('.demo-readouts .verdict-line')).toContainText('poses diferentes');
    await expect(page.locator('.demo-readouts .distance-line')).not.toContainText('< 10⁻⁹');
    await expect.poll(() => new URL(page.url()).searchParams.get('frame')).toBe('world');
    expect(problems).toEqual([]);
  });

  test('body XYZ(a, b, c) is world zyx(c, b, a): reversing and switching keeps the pose', async ({
    page,
  }) => {
    await openSlide(page, 'rotation-order', '?s=x30,y45,z60&lang=en');
    await expect(page.locator('.demo-readouts .convention-line').first()).toHaveText(
      'Euler angles: intrinsic convention XYZ(30°; 45°; 60°)',
    );
    const before = await entries(poseNow(page));
    await page.getByRole('button', { name: 'Reverse the order and switch the reading' }).click();
    await expect(page.getByRole('button', { name: 'World axes (fixed)' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await expect(page.getByRole('combobox', { name: 'Turn 1: axis' })).toHaveValue('z');
    await expect(page.getByRole('textbox', { name: /Turn 1: angle/ })).toHaveValue('60.0');
    await expect(page.locator('.demo-readouts .formula-line').first()).toHaveText(
      'Rnow = Rx(30°) · Ry(45°) · Rz(60°)',
    );
    expect(await entries(poseNow(page))).toEqual(before);
    await expect.poll(() => new URL(page.url()).searchParams.get('s')).toBe('z60,y45,x30');
  });

  test('the reading can be switched mid-animation, and the animation goes on to the end', async ({
    page,
  }) => {
    test.slow();
    const problems = await openSlide(page, 'rotation-order');
    const status = page.locator('.step-status');
    const play = page.getByRole('button', { name: /Animar|Pausar/ });
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    // A loaded machine draws few frames a second: allow the turns their time.
    await expect(status).toContainText(/Giro 2 de 3: Ry\(−30°\) em torno do eixo y′ do corpo/, {
      timeout: 20_000,
    });
    await page.getByRole('button', { name: 'Eixos do mundo (fixos)' }).click();
    // Still playing, now about the world's axes: the turn under way is named by its world axis.
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    await expect(status).toContainText(/do mundo/);
    await expect
      .poll(() => page.locator('.step-range').inputValue().then(Number), { timeout: 20_000 })
      .toBeGreaterThan(2);
    await expect(status).toHaveText('Fim: os três giros aplicados.', { timeout: 30_000 });
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    expect(await entries(poseNow(page))).toEqual(await entries(finals(page).nth(1)));
    await expect.poll(() => new URL(page.url()).searchParams.get('frame')).toBe('world');
    expect(problems).toEqual([]);
  });
});
