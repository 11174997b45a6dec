/**
 * Slides 30 and 31: lerp, nlerp and slerp between two keys (slerp's angular speed is constant,
 * lerp's |q| sags), and many keys (piecewise slerp's |ω| jumps at each inner key, SQUAD's does
 * not; keys added and removed survive a copied link). The hooks are documented in each slide's
 * main.ts.
 */
import { expect, test, type Page } from '@playwright/test';
import { openSlide } from './console';

// A slide's first frame compiles shaders on a software renderer: slow on a busy machine.
test.describe.configure({ timeout: 120_000 });

const number = async (page: Page, selector: string, key: string) =>
  Number(await page.locator(selector).getAttribute(`data-${key}`));

test.describe('lerp-slerp', () => {
  const row = (method: string) => `.race-table tr[data-method="${method}"]`;

  test('slerp turns at a constant speed, nlerp does not, and lerp leaves the sphere', async ({
    page,
  }) => {
    const problems = await openSlide(page, 'lerp-slerp');
    const slerpMin = await number(page, row('slerp'), 'speed-min');
    const slerpMax = await number(page, row('slerp'), 'speed-max');
    // The wide preset: 170° from A to B, so slerp turns 170° per unit of t, all the way.
    expect(slerpMin).toBeCloseTo((170 * Math.PI) / 180, 4);
    expect(slerpMax / slerpMin).toBeLessThan(1.01);
    const nlerpRatio =
      (await number(page, row('nlerp'), 'speed-max')) /
      (await number(page, row('nlerp'), 'speed-min'));
    expect(nlerpRatio).toBeGreaterThan(1.5);
    // Half way |lerp| = cos(Ω/2) with Ω = 85°; nlerp and slerp stay unit.
    expect(await number(page, row('lerp'), 'norm')).toBeCloseTo(
      Math.cos((42.5 * Math.PI) / 180),
      4,
    );
    expect(await number(page, row('nlerp'), 'norm')).toBeCloseTo(1, 6);
    expect(await number(page, row('slerp'), 'norm')).toBeCloseTo(1, 6);
    expect(problems).toEqual([]);
  });

  test('a closer pair sags less, and t moves the race', async ({ page }) => {
    await openSlide(page, 'lerp-slerp');
    await page.getByRole('button', { name: 'Um quarto de volta' }).click();
    await expect
      .poll(() => number(page, row('lerp'), 'norm'))
      .toBeCloseTo(Math.cos((22.5 * Math.PI) / 180), 4);
    await expect.poll(() => new URL(page.url()).searchParams.get('byaw')).toBe('90');
    const field = page.getByRole('textbox', { name: 'Parâmetro t (0 = A, 1 = B)' });
    await field.fill('0');
    await field.press('Enter');
    await expect.poll(() => number(page, row('lerp'), 'norm')).toBeCloseTo(1, 6);
    await expect(page.locator(row('slerp')).locator('td').nth(2)).toHaveText('0,0°');

    // Keys 20° apart across ±180°: A · B < 0, so B gives way to B′ = −B and A · B′ = cos Ω.
    // The header's separators are the readouts' own: "; " between pt-BR numbers.
    await expect(page.locator('.race-table thead')).toContainText('⟨q0; (q1; q2; q3)⟩');
    const keys = page.locator('.readout-line').filter({ hasText: 'cos Ω' });
    await expect(keys).toContainText('A · B = cos Ω, com Ω = 45,0°');
    const yaw = (key: string) =>
      page.getByRole('group', { name: `Chave ${key}` }).getByRole('textbox', { name: /^Guinada/ });
    for (const [key, value] of [
      ['A', '-170'],
      ['B', '170'],
    ] as const) {
      await yaw(key).fill(value);
      await yaw(key).press('Enter');
    }
    await expect(keys).toContainText('B′ = −B');
    await expect(keys).toContainText('A · B′ = cos Ω, com Ω = 10,0°');
    await expect(keys).not.toContainText('A · B =');
  });
});

test.describe('multi-key-interpolation', () => {
  const joints = (page: Page) => page.locator('.joint-table tbody tr');
  const jump = async (page: Page, i: number, kind: string) => {
    const r = joints(page).nth(i);
    const before = Number(await r.getAttribute(`data-${kind}-before`));
    const after = Number(await r.getAttribute(`data-${kind}-after`));
    return Math.abs(after - before) / Math.max(before, after);
  };

  test('piecewise slerp jumps at every inner key, SQUAD does not', async ({ page }) => {
    const problems = await openSlide(page, 'multi-key-interpolation');
    await expect(joints(page)).toHaveCount(3);
    for (let i = 0; i < 3; i++) {
      expect(await jump(page, i, 'slerp')).toBeGreaterThan(0.05);
      expect(await jump(page, i, 'squad')).toBeLessThan(0.01);
    }
    // Evenly spaced times: slerp still jumps (the angles differ), SQUAD still does not.
    await page.getByRole('button', { name: 'Tempos igualmente espaçados' }).click();
    await expect(joints(page).first()).toHaveAttribute('data-time', '1.25');
    for (let i = 0; i < 3; i++) {
      expect(await jump(page, i, 'slerp')).toBeGreaterThan(0.05);
      expect(await jump(page, i, 'squad')).toBeLessThan(0.01);
    }
    expect(problems).toEqual([]);
  });

  test('keys added, removed and turned survive a copied link', async ({ page, context }) => {
    await openSlide(page, 'multi-key-interpolation');
    // Add a key after key 2 (the selected one), remove key 5, turn the new key 3.
    await page.getByRole('button', { name: '+ Chave depois da selecionada' }).click();
    await expect(page.locator('.key-row:not([hidden])')).toHaveCount(6);
    await page.getByRole('button', { name: 'Remover a chave 5' }).click();
    await expect(page.locator('.key-row:not([hidden])')).toHaveCount(5);
    await expect(page.getByRole('button', { name: 'Chave 3', exact: true })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await page.getByRole('button', { name: 'Girar a chave para a direita' }).click();
    const time = page.getByRole('textbox', { name: 'Tempo da chave 3, em segundos' });
    await expect(time).toHaveValue('2,00');
    await time.fill('2,5');
    await time.press('Enter');
    await expect(joints(page).nth(1)).toHaveAttribute('data-time', '2.5');
    await expect.poll(() => new URL(page.url()).searchParams.get('keys') ?? '').toContain(';2.5,');
    const side = await page.locator('.demo-side').innerText();
    const copy = await context.newPage();
    await copy.goto(page.url());
    await expect(copy.locator('.key-row:not([hidden])')).toHaveCount(5);
    await expect(copy.locator('.joint-table tbody tr').nth(1)).toHaveAttribute('data-time', '2.5');
    expect(await copy.locator('.demo-side').innerText()).toBe(side);
    // A time out of order is refused at the field, and the keys stay as they were.
    await time.fill('9');
    await time.press('Enter');
    await expect(page.locator('.key-row').nth(2).locator('.field-error')).toContainText('Entre');
    await expect(joints(page).nth(1)).toHaveAttribute('data-time', '2.5');
    // A number past a double's range is too large, as in every other field, not "no time".
    await time.fill('1e400');
    await time.press('Enter');
    await expect(page.locator('.key-row').nth(2).locator('.field-error')).toContainText(
      'grande demais',
    );
    await expect(joints(page).nth(1)).toHaveAttribute('data-time', '2.5');
  });

  test('dragging on the sphere turns the selected key', async ({ page }) => {
    await openSlide(page, 'multi-key-interpolation');
    const canvas = page.locator('.stage-canvas');
    await expect(canvas).toHaveAttribute('data-ball-r', /^\d/);
    await expect(canvas).toHaveAttribute('data-arcball', 'ready');
    const before = await page
      .locator('.joint-table tbody tr')
      .first()
      .getAttribute('data-slerp-before');
    const box = (await canvas.boundingBox())!;
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    await page.mouse.move(cx + 60, cy - 20, { steps: 4 });
    await page.mouse.up();
    await expect
      .poll(() => page.locator('.joint-table tbody tr').first().getAttribute('data-slerp-before'))
      .not.toBe(before);
    await expect.poll(() => new URL(page.url()).searchParams.get('keys')).not.toBeNull();
  });
});
