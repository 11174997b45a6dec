/**
 * The gimbal rig of slides 9 and 10 (yaw-pitch-roll, gimbal-lock): the lock meter and the flagged
 * rings, dragging a ring by pointer, α and γ doing the same thing at the lock (and not away from
 * it), the sequence in a copied link, and the rig's frame time.
 *
 * Dragging uses the rig's test hook `window.gimbalRigTest` (set in `--mode test` builds only; see
 * src/ui/gimbal-rig.ts): `ringHandle(ring, turn)` says where a point of a ring appears on the
 * canvas after the ring has turned by `turn`, so a test can drag that point along its arc.
 */
import { expect, test, type Page } from '@playwright/test';
import { afterRender } from './frames';
import { openWatched } from './console';
import { colourAt, coloursAt, distinctColours } from './pixels';

const open = async (page: Page, slug: string, query = '') => {
  const problems = await openWatched(page, `./slides/${slug}/${query}`);
  await expect(page.locator('.stage-canvas')).toBeVisible();
  await page.waitForFunction(() => window.gimbalRigTest?.ringHandle(0, 0) != null);
  return problems;
};

const angleField = (page: Page, ring: 1 | 2 | 3) =>
  page.locator(`.ring-slider.ring-${ring} .angle-number`);

async function typeAngle(page: Page, ring: 1 | 2 | 3, degrees: string): Promise<void> {
  const field = angleField(page, ring);
  await field.fill(degrees);
  await field.press('Enter');
}

/** The value in a ring's typed field, in degrees (pt-BR decimal comma). */
async function angleOf(page: Page, ring: 1 | 2 | 3): Promise<number> {
  return Number((await angleField(page, ring).inputValue()).replace(',', '.').replace('−', '-'));
}

/**
 * Points along ring `ring`'s arc (0 outer … 2 inner) as it turns by 0 … `turnDegrees`, in CSS
 * pixels of the canvas, from a point of the ring that a press takes (not one hidden behind another
 * ring). The handle turns with the ring, so every point is taken before a drag starts.
 */
async function arcPoints(page: Page, ring: 0 | 1 | 2, turnDegrees: number, steps: number) {
  const phi = await takenPhi(page, ring);
  const points = await page.evaluate(
    ([k, turn, phi, steps]) =>
      Array.from({ length: steps! + 1 }, (_, i) =>
        window.gimbalRigTest!.ringHandle(k as 0 | 1 | 2, (turn! * i) / steps!, phi!),
      ),
    [ring, (turnDegrees * Math.PI) / 180, phi, steps],
  );
  return points.map((p) => p!);
}

/** The angle around ring `ring` from its pin of a point that a press takes (no ring hides it). */
async function takenPhi(page: Page, ring: 0 | 1 | 2): Promise<number> {
  const phi = await page.evaluate((k) => {
    const hook = window.gimbalRigTest!;
    for (const degrees of [65, 115, 245, 295, 40, 140, 220, 320, 90, 270]) {
      const phi = (degrees * Math.PI) / 180;
      const p = hook.ringHandle(k, 0, phi);
      if (p && hook.pickAt(p.x, p.y) === k) return phi;
    }
    return null;
  }, ring);
  expect(phi).not.toBeNull();
  return phi!;
}

/** The colour the canvas shows on ring `ring`, at a point of it no other ring hides. */
async function ringColour(page: Page, ring: 0 | 1 | 2): Promise<number[]> {
  const [point] = await arcPoints(page, ring, 0, 1);
  return colourAt(page, page.locator('.stage-canvas'), point!.x, point!.y);
}

/** Which channel of an RGB colour stands out: the axis it shows (x red, y green, z blue). */
const axisOfColour = ([r = 0, g = 0, b = 0]: number[]) =>
  r > g + 40 && r > b + 40
    ? 'x'
    : g > r + 40 && g >= b - 30
      ? 'y'
      : b > r + 40 && b > g
        ? 'z'
        : '?';

/** Drags ring `ring` by `turnDegrees` along its own arc, with the mouse. */
async function dragRing(page: Page, ring: 0 | 1 | 2, turnDegrees: number, steps = 24) {
  const box = (await page.locator('.stage-canvas').boundingBox())!;
  const points = await arcPoints(page, ring, turnDegrees, steps);
  await page.mouse.move(box.x + points[0]!.x, box.y + points[0]!.y);
  await page.mouse.down();
  for (const p of points.slice(1)) await page.mouse.move(box.x + p.x, box.y + p.y);
  await page.mouse.up();
}

test.describe('gimbal lock: the meter and the flagged rings', () => {
  test('reads 0 at β = 90° in XYZ with rings α and γ flagged, and not away from it', async ({
    page,
  }) => {
    const problems = await open(page, 'gimbal-lock', '?seq=XYZ&alpha=30&beta=90&gamma=20');
    await expect(page.locator('.lock-distance')).toHaveText('0,0°');
    await expect(page.locator('.lock-readout')).toHaveClass(/locked/);
    await expect(page.locator('.lock-status')).toContainText('Travado');
    await expect(page.locator('.lock-status')).toContainText('α + γ = 50,0°');
    await expect(page.locator('.ring-slider.ring-1')).toHaveClass(/locked/);
    await expect(page.locator('.ring-slider.ring-3')).toHaveClass(/locked/);
    await expect(page.locator('.ring-slider.ring-2')).not.toHaveClass(/locked/);
    await expect(page.locator('.lock-badge:visible')).toHaveCount(2);
    await expect(page.locator('.stage-label.ring-label.locked')).toHaveCount(2);

    await typeAngle(page, 2, '60');
    await expect(page.locator('.lock-distance')).toHaveText('30,0°');
    await expect(page.locator('.lock-readout')).not.toHaveClass(/locked/);
    await expect(page.locator('.ring-slider.locked')).toHaveCount(0);
    await expect(page.locator('.lock-badge:visible')).toHaveCount(0);
    await expect(page.locator('.stage-label.ring-label.locked')).toHaveCount(0);
    await expect(page.locator('.lock-status')).toContainText('Livre');
    expect(problems).toEqual([]);
  });

  test('“Go to the lock” finds the lock of any sequence, and the keys turn a ring', async ({
    page,
  }) => {
    await open(page, 'yaw-pitch-roll', '?seq=ZYX&beta=-20');
    await expect(page.locator('.lock-distance')).toHaveText('70,0°');
    await page.getByRole('button', { name: 'Levar ao travamento' }).click();
    await expect(angleField(page, 2)).toHaveValue('−90,0');
    await expect(page.locator('.lock-distance')).toHaveText('0,0°');
    // ZYX at β = −90°: the roll axis turns onto +Z, the yaw axis, so α + γ counts; at +90° onto
    // −Z, and α − γ counts.
    await expect(page.locator('.lock-status')).toContainText('α + γ');
    await typeAngle(page, 2, '90');
    await expect(page.locator('.lock-status')).toContainText('α − γ');
    // A slider's own keys turn its ring, and the page stays put.
    const range = page.locator('.ring-slider.ring-1 input[type="range"]');
    await range.focus();
    await page.keyboard.press('ArrowRight');
    await expect(angleField(page, 1)).toHaveValue('30,5');
    expect(new URL(page.url()).pathname).toContain('/slides/yaw-pitch-roll/');
  });
});

test.describe('dragging a ring', () => {
  for (const [ring, turn] of [
    [0, 40],
    [1, -25],
    [2, 35],
  ] as const) {
    test(`turns ring ${ring + 1} by the angle dragged`, async ({ page }) => {
      const problems = await open(page, 'yaw-pitch-roll', '?alpha=30&beta=-20&gamma=15');
      const field = (ring + 1) as 1 | 2 | 3;
      const before = await angleOf(page, field);
      await dragRing(page, ring, turn);
      await expect.poll(() => angleOf(page, field)).not.toBe(before);
      const after = await angleOf(page, field);
      expect(Math.abs(after - (before + turn))).toBeLessThan(1);
      // The other rings did not move, and the URL has the new angle.
      for (const other of [1, 2, 3] as const) {
        if (other !== field) expect(await angleOf(page, other)).toBe([30, -20, 15][other - 1]);
      }
      const key = ['alpha', 'beta', 'gamma'][ring]!;
      await expect
        .poll(() => Number(new URL(page.url()).searchParams.get(key)))
        .toBeCloseTo(after, 0);
      expect(problems).toEqual([]);
    });
  }

  test('a touch drag turns a ring too, and a drag off the rings orbits the camera', async ({
    page,
  }) => {
    await open(page, 'yaw-pitch-roll', '?alpha=30&beta=-20&gamma=15');
    const box = (await page.locator('.stage-canvas').boundingBox())!;
    // A finger (pointer events of type touch) along the outer ring's arc.
    const points = await arcPoints(page, 0, 30, 16);
    await page.evaluate((path) => {
      const canvas = document.querySelector('.stage-canvas')!;
      const box = canvas.getBoundingClientRect();
      const send = (type: string, p: { x: number; y: number }) =>
        canvas.dispatchEvent(
          new PointerEvent(type, {
            bubbles: true,
            pointerType: 'touch',
            pointerId: 7,
            isPrimary: true,
            button: type === 'pointermove' ? -1 : 0,
            buttons: type === 'pointerup' ? 0 : 1,
            clientX: box.left + p.x,
            clientY: box.top + p.y,
          }),
        );
      send('pointerdown', path[0]!);
      for (const p of path.slice(1)) send('pointermove', p);
      send('pointerup', path[path.length - 1]!);
    }, points);
    await expect.poll(() => angleOf(page, 1)).toBeCloseTo(60, 0);
    // From a corner, far from every ring: the camera orbits and no angle changes.
    const label = page.locator('.stage-label.world-axis').first();
    const labelBefore = await label.boundingBox();
    await page.mouse.move(box.x + 15, box.y + 15);
    await page.mouse.down();
    await page.mouse.move(box.x + 120, box.y + 40, { steps: 6 });
    await page.mouse.up();
    await expect.poll(async () => (await label.boundingBox())?.x).not.toBe(labelBefore?.x);
    expect(await angleOf(page, 1)).toBeCloseTo(60, 0);
    expect(await angleOf(page, 2)).toBe(-20);
    expect(await angleOf(page, 3)).toBe(15);
  });

  test('a press a few pixels off a ring takes it, hovering outlines it, and ← → then stay on the stage', async ({
    page,
  }) => {
    const problems = await open(page, 'yaw-pitch-roll', '?alpha=30&beta=-20&gamma=15');
    const canvas = page.locator('.stage-canvas');
    const box = (await canvas.boundingBox())!;
    // A point of the outer ring's centre line, and the screen direction straight off it, along
    // which no other ring lies for 40 px.
    const { on, nx, ny } = (await page.evaluate(() => {
      const hook = window.gimbalRigTest!;
      for (let degrees = 0; degrees < 360; degrees += 10) {
        const phi = (degrees * Math.PI) / 180;
        const on = hook.ringHandle(0, 0, phi);
        const ahead = hook.ringHandle(0, 0, phi + 0.01);
        if (!on || !ahead || hook.pickAt(on.x, on.y) !== 0) continue;
        const length = Math.hypot(ahead.x - on.x, ahead.y - on.y);
        for (const side of [1, -1]) {
          const nx = (-side * (ahead.y - on.y)) / length,
            ny = (side * (ahead.x - on.x)) / length;
          let clear = true;
          for (let d = 1; d <= 40 && clear; d++) {
            const ring = hook.pickAt(on.x + d * nx, on.y + d * ny, 'touch');
            clear = ring === 0 || ring === null;
          }
          if (clear) return { on, nx, ny };
        }
      }
      return null;
    }))!;
    const off = (pixels: number) => ({ x: on.x + pixels * nx, y: on.y + pixels * ny });
    const pick = (p: { x: number; y: number }, pointerType = 'mouse') =>
      page.evaluate(([x, y, type]) => window.gimbalRigTest!.pickAt(x!, y!, type), [
        p.x,
        p.y,
        pointerType,
      ] as const);
    // The band: 15 px off the ring's line a mouse takes it; 26 px off only a finger does.
    expect(await pick(off(15))).toBe(0);
    expect(await pick(off(26))).toBeNull();
    expect(await pick(off(26), 'touch')).toBe(0);

    // Hovering outlines the ring (dark grey pixels just outside its tube) before any press.
    const line = Array.from({ length: 12 }, (_, i) => {
      const p = off(2 + i);
      return [p.x, p.y] as const;
    });
    const dark = async () =>
      (await coloursAt(page, canvas, line)).filter(
        ([r = 0, g = 0, b = 0]) => r + g + b < 200 && b - r < 30,
      ).length;
    expect(await dark()).toBe(0);
    await page.mouse.move(box.x + off(15).x, box.y + off(15).y);
    await expect.poll(() => page.evaluate(() => window.gimbalRigTest!.highlighted())).toBe(0);
    await expect(canvas).toHaveCSS('cursor', 'grab');
    await expect.poll(dark).toBeGreaterThan(1);

    // A drag from there turns the ring, not the camera.
    const label = page.locator('.stage-label.world-axis').first();
    const labelBefore = await label.boundingBox();
    const path = await page.evaluate(
      ([x, y]) => {
        // The ring's points near the one pressed, as the ring turns by 0 … 30°.
        const hook = window.gimbalRigTest!;
        let phi = 0;
        for (let d = 0, best = Infinity; d < 360; d += 0.5) {
          const p = hook.ringHandle(0, 0, (d * Math.PI) / 180)!;
          const miss = Math.hypot(p.x - x!, p.y - y!);
          if (miss < best) [best, phi] = [miss, (d * Math.PI) / 180];
        }
        return Array.from({ length: 13 }, (_, i) => hook.ringHandle(0, (i * Math.PI) / 36, phi)!);
      },
      [on.x, on.y] as const,
    );
    await page.mouse.down();
    for (const p of path.slice(1))
      await page.mouse.move(box.x + p.x + 15 * nx, box.y + p.y + 15 * ny);
    await page.mouse.up();
    await expect.poll(() => angleOf(page, 1)).toBeGreaterThan(45);
    expect((await label.boundingBox())?.x).toBe(labelBefore?.x);

    // The keys now belong to the stage: → turns the ring just dragged by 1°, and the page stays.
    const dragged = await angleOf(page, 1);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => angleOf(page, 1)).toBeCloseTo(dragged + 1, 5);
    expect(new URL(page.url()).pathname).toContain('/slides/yaw-pitch-roll/');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('ArrowLeft');
    await expect.poll(() => angleOf(page, 2)).toBe(-21);
    expect(await angleOf(page, 1)).toBeCloseTo(dragged, 5);
    expect(new URL(page.url()).pathname).toContain('/slides/yaw-pitch-roll/');
    expect(problems).toEqual([]);
  });

  test('snaps the middle ring onto the lock when dragged close to it', async ({ page }) => {
    await open(page, 'gimbal-lock', '?seq=XYZ&alpha=30&beta=80&gamma=20&preset=none');
    await dragRing(page, 1, 9.2);
    await expect(angleField(page, 2)).toHaveValue('90,0');
    await expect(page.locator('.lock-distance')).toHaveText('0,0°');
  });
});

test.describe('at the lock α and γ do the same thing', () => {
  /** The live matrix and the quaternion after setting α and γ (degrees), as text. */
  async function orientationAfter(page: Page, alpha: string, gamma: string) {
    await typeAngle(page, 1, alpha);
    await typeAngle(page, 3, gamma);
    await afterRender(page);
    return {
      matrix: await page.locator('.lock-matrices .matrix-readout').first().innerText(),
      quaternion: await page.locator('.quaternion-readout').innerText(),
    };
  }

  test('turning α or γ by +10° gives the same orientation at β = 90°, different at 60°', async ({
    page,
  }) => {
    await open(page, 'gimbal-lock', '?seq=XYZ&alpha=30&beta=90&gamma=20');
    const start = await orientationAfter(page, '30', '20');
    const byAlpha = await orientationAfter(page, '40', '20');
    const byGamma = await orientationAfter(page, '30', '30');
    expect(byAlpha).toEqual(byGamma);
    expect(byAlpha.matrix).not.toEqual(start.matrix);
    await expect(page.locator('.compare-line')).toContainText('a 0,0° uma da outra');
    await expect(page.locator('.lock-check')).toContainText('iguais');

    await typeAngle(page, 2, '60');
    const awayAlpha = await orientationAfter(page, '40', '20');
    const awayGamma = await orientationAfter(page, '30', '30');
    expect(awayAlpha.matrix).not.toEqual(awayGamma.matrix);
    expect(awayAlpha.quaternion).not.toEqual(awayGamma.quaternion);
    await expect(page.locator('.compare-line')).not.toContainText('a 0,0° uma');
    await expect(page.locator('.lock-check')).toContainText('diferentes');

    // At β = −90° only α − γ counts: the comparison turns γ the other way, and the poses meet.
    await typeAngle(page, 2, '-90');
    await expect(page.locator('.compare-line')).toContainText('γ em −20,0°');
    await expect(page.locator('.compare-line')).toContainText('a 0,0° uma da outra');
  });

  test('the Z-X-Z case: R = Rz(α + γ) at β = 0, shown beside the live matrix', async ({ page }) => {
    await open(page, 'gimbal-lock', '?lang=en');
    await page.getByRole('button', { name: 'Z-X-Z at β = 0' }).click();
    await expect(page.getByRole('button', { name: 'Z-X-Z at β = 0' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await expect(page.locator('.demo-controls select')).toHaveValue('ZXZ');
    await expect(angleField(page, 2)).toHaveValue('0.0');
    await expect(page.locator('.lock-distance')).toHaveText('0.0°');
    await expect(page.locator('.formula-line').first()).toContainText('Rz(α + γ)');
    await expect(page.locator('.lock-check')).toContainText('equal');
    // Live R and the locked form show the same entries: Rz(50°).
    const grids = page.locator('.lock-matrices .matrix-grid');
    await expect(grids).toHaveCount(2);
    expect(await grids.nth(0).innerText()).toBe(await grids.nth(1).innerText());
    await expect(grids.nth(0)).toContainText('0.643');
    await expect.poll(() => new URL(page.url()).searchParams.get('preset')).toBe('zxz');
  });
});

test('the sequence survives a copied link', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page, 'yaw-pitch-roll');
  // Each ring in its axis's colour, as every axis of the site: in ZYX the outer (yaw) ring is blue.
  const tagAxes = () =>
    page
      .locator('.ring-tag')
      .evaluateAll((tags) => tags.map((tag) => tag.className.replace(/.*axis-/, '')));
  await expect.poll(tagAxes).toEqual(['z', 'y', 'x']);
  await expect(page.locator('.stage-label.ring-1')).toHaveClass(/axis-z/);
  expect(axisOfColour(await ringColour(page, 0))).toBe('z');
  expect(axisOfColour(await ringColour(page, 1))).toBe('y');
  expect(axisOfColour(await ringColour(page, 2))).toBe('x');
  await page.locator('.demo-controls select').selectOption('ZXZ');
  await expect.poll(tagAxes).toEqual(['z', 'x', 'z']);
  await expect.poll(async () => axisOfColour(await ringColour(page, 1))).toBe('x');
  expect(axisOfColour(await ringColour(page, 2))).toBe('z');
  await expect(page.locator('.ring-slider.ring-2 label')).toContainText('em torno de X');
  await expect(page.locator('.ring-slider.ring-3 label')).toContainText('em torno de Z');
  await expect(page.locator('.stage-label.ring-1')).toHaveText(/^α \(Z\)/);
  await expect(page.locator('.stage-label.ring-2')).toHaveText(/^β \(X\)/);
  await expect(page.locator('.formula-line').first()).toContainText('Rz(α) Rx(β) Rz(γ)');
  await typeAngle(page, 2, '0');
  await expect(page.locator('.lock-distance')).toHaveText('0,0°');
  await expect.poll(() => new URL(page.url()).searchParams.get('seq')).toBe('ZXZ');
  const readout = await page.locator('.demo-side').innerText();
  await page.getByRole('button', { name: 'Copiar link' }).click();
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  const other = await context.newPage();
  await other.goto(copied);
  await expect(other.locator('.demo-controls select')).toHaveValue('ZXZ');
  await expect.poll(() => other.locator('.demo-side').innerText()).toBe(readout);
});

test('the rig draws again after its WebGL context is lost and restored', async ({ page }) => {
  const problems = await open(page, 'yaw-pitch-roll');
  const canvas = page.locator('.stage-canvas');
  await page.evaluate(async () => {
    const gl = document.querySelector('canvas')!.getContext('webgl2')!;
    const extension = gl.getExtension('WEBGL_lose_context')!;
    extension.loseContext();
    await new Promise((resolve) => setTimeout(resolve, 100));
    extension.restoreContext();
  });
  // The paths are rebuilt with the rest: drag the inner ring and see the scene change.
  await expect.poll(() => distinctColours(page, canvas), { timeout: 15_000 }).toBeGreaterThan(12);
  const before = await canvas.screenshot();
  await typeAngle(page, 3, '60');
  await expect.poll(async () => (await canvas.screenshot()).equals(before)).toBe(false);
  expect(problems).toEqual([]);
});
