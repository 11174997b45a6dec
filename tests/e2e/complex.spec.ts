/**
 * Slides 13–16, the complex plane: dragging (mouse and touch) and the keyboard move the points and
 * the readouts follow with the right numbers; typed polar input works and bad input is refused at
 * its field; the vertex shader turns the F by the complex number it is given.
 */
import { expect, test, type Page } from '@playwright/test';
import { complexAbs, complexArg, complexMultiply } from '../../src/math';
import { openWatched } from './console';
import { colourAt } from './pixels';

type Complex = readonly [number, number];
const deg = (d: number) => (d * Math.PI) / 180;

/** A number as the pt-BR readouts write it: decimal comma, true minus. */
function pt(x: number, digits = 2): string {
  const text = x.toFixed(digits);
  return (/^-0(\.0+)?$/.test(text) ? text.slice(1) : text).replace('.', ',').replace('-', '−');
}
const ptComplex = (z: Complex, digits = 2) =>
  `${pt(z[0], digits)} ${z[1] < 0 ? '−' : '+'} ${pt(Math.abs(z[1]), digits)}i`;
const ptAngle = (radians: number) => `${pt((radians * 180) / Math.PI, 1)}°`;

/** Where the plane point z is on the page, from the mapping the frame publishes. */
async function pagePoint(page: Page, z: Complex): Promise<{ x: number; y: number }> {
  const frame = page.locator('.plane-frame');
  await expect(frame).toHaveAttribute('data-pixels-per-unit', /\d/);
  const box = await page.locator('.plane-canvas').boundingBox();
  if (!box) throw new Error('no canvas');
  const map = await frame.evaluate((element: HTMLElement) => ({
    ppu: Number(element.dataset.pixelsPerUnit),
    x: Number(element.dataset.originX),
    y: Number(element.dataset.originY),
  }));
  return { x: box.x + map.x + z[0] * map.ppu, y: box.y + map.y - z[1] * map.ppu };
}

async function mouseDrag(page: Page, from: Complex, to: Complex): Promise<void> {
  const a = await pagePoint(page, from);
  const b = await pagePoint(page, to);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 4 });
  await page.mouse.move(b.x, b.y, { steps: 4 });
  await page.mouse.up();
}

/** The readouts' text, one line per formula. */
const readouts = (page: Page) => page.locator('.cx-readouts');

test.describe('complex-numbers', () => {
  test('dragging z with the mouse moves it, and the sum and product follow the formulas', async ({
    page,
  }) => {
    const problems = await openWatched(page, './slides/complex-numbers/');
    await mouseDrag(page, [1.5, 0.5], [1.3, -0.7]);
    const z: Complex = [1.3, -0.7],
      w: Complex = [0.5, 1];
    await expect(readouts(page)).toContainText(`z = ${ptComplex(z)}`);
    await expect(page.locator('.cx-re').first()).toHaveValue('1,30');
    await expect.poll(() => new URL(page.url()).searchParams.get('z')).toBe('1.3,-0.7');
    const product = complexMultiply([0, 0], z, w) as unknown as Complex;
    const text = readouts(page);
    await expect(text).toContainText(`= (1,30·0,50 − (−0,70)·1,00) + (1,30·1,00 + (−0,70)·0,50)i`);
    await expect(text).toContainText(`= ${ptComplex(product)}`);
    await expect(text).toContainText(`z + w = (a + c) + (b + d)i`);
    await expect(text).toContainText(`= ${ptComplex([z[0] + w[0], z[1] + w[1]])}`);
    // |zw| = |z||w| and arg zw = arg z + arg w, with the numbers of this z and w.
    await expect(text).toContainText(
      `|zw| = ${pt(complexAbs(product), 3)} = |z|·|w| = ${pt(complexAbs(z), 3)} × ${pt(complexAbs(w), 3)}`,
    );
    await expect(text).toContainText(
      `arg zw = ${ptAngle(complexArg(product))} arg z + arg w = ${ptAngle(complexArg(z))} + ${ptAngle(complexArg(w))} = ${ptAngle(complexArg(z) + complexArg(w))}`,
    );
    expect(problems).toEqual([]);
  });

  test('a touch drag moves w, and a drag near a grid line lands on it', async ({ page }) => {
    await page.goto('./slides/complex-numbers/');
    const from = await pagePoint(page, [0.5, 1]);
    const to = await pagePoint(page, [-1.02, 0.49]);
    await page.locator('.plane-frame').evaluate(
      (frame, [a, b]) => {
        const fire = (type: string, p: { x: number; y: number }) =>
          frame.dispatchEvent(
            new PointerEvent(type, {
              bubbles: true,
              pointerId: 7,
              pointerType: 'touch',
              isPrimary: true,
              button: 0,
              clientX: p.x,
              clientY: p.y,
            }),
          );
        fire('pointerdown', a);
        fire('pointermove', { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 });
        fire('pointermove', b);
        fire('pointerup', b);
      },
      [from, to] as const,
    );
    await expect(readouts(page)).toContainText('w = −1,00 + 0,50i');
    await expect.poll(() => new URL(page.url()).searchParams.get('w')).toBe('-1,0.5');
  });

  test('the keyboard moves a point: arrows by 0.1, Shift+arrows by 0.01, and the page stays', async ({
    page,
  }) => {
    await page.goto('./slides/complex-numbers/?lang=en');
    const handle = page.locator('[data-handle="w"]');
    await handle.focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    await expect(readouts(page)).toContainText('w = 0.70 + 1.01i');
    await expect(handle).toHaveAttribute('aria-label', 'Point w: 0.70 + 1.01i');
    expect(new URL(page.url()).pathname).toContain('/slides/complex-numbers/');
    await expect.poll(() => new URL(page.url()).searchParams.get('w')).toBe('0.7,1.01');
  });

  test('typed polar input sets z; bad input is refused with a message at its field', async ({
    page,
  }) => {
    await page.goto('./slides/complex-numbers/');
    const polar = page.locator('.cx-polar').first();
    const r = polar.locator('.cx-r'),
      angle = polar.locator('.cx-angle');
    await r.fill('2');
    await angle.fill('90');
    await angle.press('Enter');
    await expect(readouts(page)).toContainText('z = 0,00 + 2,00i');
    await expect(page.locator('.cx-re').first()).toHaveValue('0,00');
    await expect(page.locator('.cx-im').first()).toHaveValue('2,00');
    // Not a number: refused, marked, explained under the row; z stays.
    await r.fill('dois');
    await r.press('Enter');
    await expect(r).toHaveAttribute('aria-invalid', 'true');
    await expect(polar.locator('.field-error')).toHaveText(/Digite um número/);
    await expect(readouts(page)).toContainText('z = 0,00 + 2,00i');
    // A negative length: refused too, with the reason.
    await r.fill('-1');
    await r.press('Enter');
    await expect(polar.locator('.field-error')).toContainText('não pode ser negativo');
    // Too long: taken at the limit, and said so; the plane zooms out to show it.
    const before = await page.locator('.plane-frame').getAttribute('data-pixels-per-unit');
    await r.fill('150');
    await r.press('Enter');
    await expect(polar.locator('.field-note')).toContainText('ajustei');
    await expect(r).toHaveValue('100,00');
    await expect(readouts(page)).toContainText('z = 0,00 + 100,00i');
    await expect
      .poll(async () =>
        Number(await page.locator('.plane-frame').getAttribute('data-pixels-per-unit')),
      )
      .toBeLessThan(Number(before) / 20);
    await expect(r).not.toHaveAttribute('aria-invalid', 'true');
  });
});

test.describe('euler-formula', () => {
  test('dragging e^{iφ} round the circle sets φ, with cos φ and sin φ; dragging z sets r', async ({
    page,
  }) => {
    const problems = await openWatched(page, './slides/euler-formula/');
    const start: Complex = [Math.cos(deg(40)), Math.sin(deg(40))];
    // Dropped near 90°: the drag lands on the multiple of 15°.
    await mouseDrag(page, start, [Math.cos(deg(91)), Math.sin(deg(91))]);
    const text = readouts(page);
    await expect(text).toContainText('φ = 90,0°');
    await expect(text).toContainText('cos φ = 0,000 sin φ = 1,000');
    await expect(page.locator('.angle-number')).toHaveValue('90,0');
    await expect.poll(() => new URL(page.url()).searchParams.get('phi')).toBe('90');
    // z was at r = 1.5 on the same ray; drag it to −1 + i.
    await mouseDrag(page, [0, 1.5], [-1, 1]);
    await expect(text).toContainText('|z| = r = 1,41');
    await expect(text).toContainText('arg z = φ = 135,0°');
    await expect(text).toContainText(
      `= ${ptComplex([-1.41 * Math.SQRT1_2, 1.41 * Math.SQRT1_2], 3)}`,
    );
    expect(problems).toEqual([]);
  });

  test('the slider, the play button and the units switch', async ({ page }) => {
    await page.goto('./slides/euler-formula/?phi=30&lang=en');
    await expect(readouts(page)).toContainText('eiφ = cos φ + i sin φ');
    await expect(readouts(page)).toContainText('= 0.866 + 0.500i');
    await page.getByRole('button', { name: 'rad', exact: true }).click();
    await expect(readouts(page)).toContainText('φ = 0.524 rad');
    await expect(page.getByRole('button', { name: 'φ = π/2' })).toBeVisible();
    await page.getByRole('button', { name: 'φ = π', exact: true }).click();
    await expect(readouts(page)).toContainText('= −1.000 + 0.000i');
    await page.getByRole('button', { name: '▶ Play' }).click();
    await page.waitForTimeout(600);
    await page.getByRole('button', { name: /Pause/ }).click();
    await expect.poll(() => new URL(page.url()).searchParams.get('phi')).not.toBe('180');
  });
});

test.describe('complex-product', () => {
  test('lengths multiply and angles add, in the table and by the formula', async ({ page }) => {
    await page.goto('./slides/complex-product/');
    const z: Complex = [1.6, 0.6],
      w: Complex = [0.8, 1.1];
    const product = complexMultiply([0, 0], z, w) as unknown as Complex;
    const row = page.locator('.cx-product-row');
    await expect(row).toContainText(
      `rs = ${pt(complexAbs(z))} × ${pt(complexAbs(w))} = ${pt(complexAbs(z) * complexAbs(w))}`,
    );
    await expect(row).toContainText(
      `φ + θ = ${ptAngle(complexArg(z))} + ${ptAngle(complexArg(w))} = ${ptAngle(complexArg(z) + complexArg(w))}`,
    );
    await expect(readouts(page)).toContainText(`= ${ptComplex(product)}`);
    await expect(readouts(page)).toContainText(`arg zw = ${ptAngle(complexArg(product))}`);
    // Multiplying by i: a quarter turn, same length.
    await page.getByRole('button', { name: 'i', exact: true }).click();
    await expect(row).toContainText(`= ${ptAngle(complexArg(z) + deg(90))}`);
    await expect(readouts(page)).toContainText(`= ${ptComplex([-z[1], z[0]])}`);
    await expect(page).toHaveURL(/w=0,1/);
  });

  test('a name keeps off the edge beside its point, and an arrow marks only a point off the picture', async ({
    page,
  }) => {
    // On a phone the tip of zw = 0.62 + 2.24i comes near the top, beside the name of the Im axis.
    await page.setViewportSize({ width: 390, height: 844 });
    await page.goto('./slides/complex-product/?lang=en');
    const label = (text: string) =>
      page.locator('.plane-label').filter({ hasText: new RegExp(`^\\W*${text}$`) });
    await expect(label('zw')).toHaveText('zw');
    const zw = await label('zw').boundingBox();
    const im = await label('Im').boundingBox();
    if (!zw || !im) throw new Error('labels not shown');
    const apart = zw.x >= im.x + im.width || im.x >= zw.x + zw.width || zw.y >= im.y + im.height;
    expect(apart, `zw ${JSON.stringify(zw)}, Im ${JSON.stringify(im)}`).toBe(true);
    // Dragged past the right edge (the view fits the points again only once the drag ends), z is
    // off the picture: its name waits at the edge and says which way it went.
    const from = await pagePoint(page, [1.6, 0.6]);
    const canvas = await page.locator('.plane-canvas').boundingBox();
    if (!canvas) throw new Error('no canvas');
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(canvas.x + canvas.width + 120, from.y, { steps: 4 });
    await expect(label('z')).toHaveText(/^[↗→↘] z$/);
    await expect(label('w')).toHaveText('w');
    await page.mouse.up();
  });

  test('an angle sum past 180° is shown with its equivalent', async ({ page }) => {
    await page.goto('./slides/complex-product/?z=-1,1&w=-1,0.5&lang=en');
    // 135° + 153.4° = 288.4°, one turn from −71.6°.
    await expect(page.locator('.cx-product-row')).toContainText(
      'φ + θ = 135.0° + 153.4° = 288.4° ≡ −71.6°',
    );
    await expect(readouts(page)).toContainText('arg zw = −71.6°');
  });
});

test.describe('complex-rotation', () => {
  /** The F's top arm, middle: a point inside the letter before any turn. */
  const ARM: Complex = [0.3 + 0.44, 0.15 + 0.9];
  const F_BLUE = [0x2e, 0x6f, 0xdf];
  const close = (a: number[], b: number[], tolerance = 10) =>
    a.length === 3 && a.every((v, i) => Math.abs(v - (b[i] as number)) <= tolerance);

  async function colourOfPoint(page: Page, z: Complex): Promise<number[]> {
    // Labels and handles are page elements over the canvas: hide them to see the GL output alone.
    // Through the style objects: the site's policy refuses a <style> element added at run time.
    await page.evaluate(() => {
      for (const element of document.querySelectorAll<HTMLElement>(
        '.plane-labels, .plane-handles',
      )) {
        element.style.visibility = 'hidden';
      }
    });
    const canvas = page.locator('.plane-canvas');
    const box = await canvas.boundingBox();
    const p = await pagePoint(page, z);
    return colourAt(page, canvas, p.x - (box?.x ?? 0), p.y - (box?.y ?? 0));
  }

  test('the shader turns the F by c: the arm is where c·z puts it, not where −c or c̄ would', async ({
    page,
  }) => {
    const problems = await openWatched(page, './slides/complex-rotation/?angle=90');
    await expect(readouts(page)).toContainText('c = 0,000 + 1,000i');
    await expect(page.locator('.rotor-value')).toContainText('vec2(0.000, 1.000)');
    // i·(x + yi) = −y + xi.
    const turned: Complex = [-ARM[1], ARM[0]];
    await expect.poll(async () => close(await colourOfPoint(page, turned), F_BLUE)).toBe(true);
    // Turned the other way (−90°), or mirrored: nothing solid there.
    expect(close(await colourOfPoint(page, [ARM[1], -ARM[0]]), F_BLUE, 40)).toBe(false);
    expect(close(await colourOfPoint(page, [-ARM[1], -ARM[0]]), F_BLUE, 40)).toBe(false);
    // The original F is still there, faded (c⁰F): lighter than the turned one.
    const ghost = await colourOfPoint(page, ARM);
    expect(close(ghost, F_BLUE, 40)).toBe(false);
    expect(ghost[2]).toBeGreaterThan(200);
    expect(problems).toEqual([]);
  });

  test('|c| ≠ 1 scales the F, with a note; each × c multiplies again', async ({ page }) => {
    await page.goto('./slides/complex-rotation/?angle=0&free=1&r=1.5');
    await expect(page.locator('.scale-note')).toContainText('estica o F por 1,50');
    await expect
      .poll(async () => close(await colourOfPoint(page, [ARM[0] * 1.5, ARM[1] * 1.5]), F_BLUE))
      .toBe(true);
    await page.goto('./slides/complex-rotation/?angle=30');
    await page.getByRole('button', { name: '× c de novo' }).click();
    await page.getByRole('button', { name: '× c de novo' }).click();
    await expect.poll(() => new URL(page.url()).searchParams.get('n')).toBe('3');
    const text = readouts(page);
    await expect(text).toContainText('arg c³ = 3·θ = 90,0°');
    await expect(text).toContainText('|c³| = |c|³ = 1,000');
    await expect(text).toContainText('c³ = 0,000 + 1,000i');
    await expect(page.locator('.rotor-value')).toContainText('vec2(0.000, 1.000), c³');
    await expect
      .poll(async () => close(await colourOfPoint(page, [-ARM[1], ARM[0]]), F_BLUE))
      .toBe(true);
    // The corner p keeps its length: |c³p| = |p|.
    const p: Complex = [0.98, 1.15];
    await expect(text).toContainText(
      `|p| = ${pt(complexAbs(p), 3)} |c³p| = ${pt(complexAbs(p), 3)}`,
    );
  });

  test('c stays on the unit circle: typed a + bi is normalized, keys turn it', async ({ page }) => {
    await page.goto('./slides/complex-rotation/');
    const row = page.locator('.cx-cartesian');
    await row.locator('.cx-re').fill('0');
    await row.locator('.cx-im').fill('2');
    await row.locator('.cx-im').press('Enter');
    await expect(row.locator('.field-note')).toContainText('usei c/|c|');
    await expect(readouts(page)).toContainText('arg c = θ = 90,0°');
    await expect(page.locator('.cx-r')).toHaveJSProperty('readOnly', true);
    await page.locator('[data-handle="c"]').focus();
    await page.keyboard.press('ArrowUp');
    await expect(readouts(page)).toContainText('arg c = θ = 95,0°');
    await page.keyboard.press('Shift+ArrowDown');
    await expect(readouts(page)).toContainText('arg c = θ = 94,0°');
    await expect(readouts(page)).toContainText('|c| = 1,00');
  });
});
