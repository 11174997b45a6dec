/**
 * Slide 27, the walker on a sphere: walking straight on comes home (with q turned into −q), the
 * north point is a place like any other, keys and buttons move it, and the right-angled triangle
 * comes back turned by its area. Motion is reduced, so every move lands at once.
 */
import { expect, test, type Page } from '@playwright/test';
import { openWatched } from './console';

const SLIDE = './slides/spheres/?lang=en';

async function open(page: Page, query = ''): Promise<string[]> {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  const problems = await openWatched(page, SLIDE + query);
  await expect(page.locator('.stage-canvas')).toBeVisible();
  return problems;
}

const walkLine = (page: Page, name: string) => page.locator(`.walk-lines .${name}`);

test.describe('spheres', () => {
  test('once around in steps of 360°/N, from the start even after a walk, comes home: the same R, but −q; twice around, q again', async ({
    page,
  }) => {
    const problems = await open(page, '&step=30');
    const entries = page.locator('.matrix-readout .value');
    const before = await entries.allTextContents();
    // A walk first, away from the start and turned: the lap goes back to the start before it sets out.
    for (const name of [/Forward/, /Turn left/, /Forward/])
      await page.getByRole('button', { name }).click();
    await expect(walkLine(page, 'distance-back')).not.toContainText(': 0.0°');
    const around = page.getByRole('button', { name: 'Once around, straight ahead' });
    await around.click();
    await expect(page.locator('.walk-lines')).toContainText('Walked: 360.0° of arc');
    await expect(page.locator('.walk-lines')).toContainText('Turns made Σ: 0.0°');
    await expect(walkLine(page, 'distance-back')).toHaveText(
      'Distance to the start: 0.0° (along the great circle)',
    );
    await expect(walkLine(page, 'compared-line')).toContainText(
      'but with −q, the opposite of the starting q',
    );
    await expect(entries).toHaveText(before);
    await around.click();
    await expect(page.locator('.walk-lines')).toContainText('Walked: 720.0° of arc');
    await expect(walkLine(page, 'compared-line')).toHaveText(
      'Compared with the start: the same pose, with the starting q',
    );
    // Starting afresh here clears the odometer.
    await page.getByRole('button', { name: 'Start from here' }).click();
    await expect(page.locator('.walk-lines')).toContainText('Walked: 0.0° of arc');
    expect(problems).toEqual([]);
  });

  test('keys and buttons walk it over the north point, where only the globe’s longitude fails', async ({
    page,
  }) => {
    const problems = await open(page);
    // The default start: latitude 30°, facing north; four 15° steps reach the north point.
    const canvas = page.locator('.stage-canvas');
    await canvas.focus();
    for (const key of ['ArrowUp', 'ArrowUp', 'w', 'W']) await canvas.press(key);
    await expect(page).toHaveURL(/walked=60/);
    await expect(walkLine(page, 'globe-line')).toHaveText(
      'On the globe (not for the walker): latitude 90.0°, longitude undefined (at the pole)',
    );
    await expect(walkLine(page, 'heading-line')).toHaveText(
      'Heading relative to the start ψ: 0.0°',
    );
    await expect(page.locator('.walk-moves .move-line').first()).not.toContainText('—');
    // On over it with the button: the far side at latitude 30°, half a turn round in longitude.
    const forward = page.getByRole('button', { name: /Forward/ });
    for (let k = 0; k < 4; k++) await forward.click();
    await expect(walkLine(page, 'globe-line')).toHaveText(
      'On the globe (not for the walker): latitude 30.0°, longitude 155.0°',
    );
    await expect(walkLine(page, 'distance-back')).toContainText('120.0°');
    await expect(walkLine(page, 'heading-line')).toHaveText(
      'Heading relative to the start ψ: 0.0°',
    );
    // A turn by key, a side step by button.
    await canvas.press('a');
    await expect(page.locator('.walk-lines')).toContainText('Turns made Σ: +90.0°');
    await page.getByRole('button', { name: /Step right/ }).click();
    await expect(page.locator('.walk-lines')).toContainText('Walked: 135.0° of arc');
    await expect(page.locator('body')).not.toContainText(/NaN|Infinity|undefined°/);
    expect(problems).toEqual([]);
  });

  test('the triangle of three right angles comes back facing the same way after only 270° of turns', async ({
    page,
  }) => {
    const problems = await open(page);
    // A step away first: the triangle too sets out from the start.
    await page.getByRole('button', { name: /Forward/ }).click();
    await page.getByRole('button', { name: 'Triangle of three right angles' }).click();
    await expect(page.locator('.walk-lines')).toContainText('Turns made Σ: +270.0°');
    await expect(walkLine(page, 'distance-back')).toHaveText(
      'Distance to the start: 0.0° (along the great circle)',
    );
    await expect(walkLine(page, 'heading-line')).toHaveText(
      'Heading relative to the start ψ: 0.0°',
    );
    // ψ − Σ = −270° ≡ +90°: the octant's area, 4π/8, its spherical excess 3·90° − 180°.
    await expect(walkLine(page, 'holonomy-line')).toContainText(
      'the turn the sphere added: +90.0°',
    );
    // The address holds the walk: reopened, the readouts are the same (the trail alone starts afresh).
    await expect(page).toHaveURL(/turned=270/);
    const readouts = await page.locator('.demo-readouts').innerText();
    await page.goto(page.url());
    await expect.poll(() => page.locator('.demo-readouts').innerText()).toBe(readouts);
    expect(problems).toEqual([]);
  });
});
