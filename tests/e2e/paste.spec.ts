/**
 * What the slides print pastes back: on a few slides, in both languages, the text of each readout
 * that shows a rotation is taken as displayed (innerText) and pasted into the representations
 * slide's paste box, which must accept it and land on that rotation (q ~ −q). Every format, for
 * random rotations, is in tests/unit/ui/paste-parse-readouts.test.ts; this checks the real pages.
 */
import { expect, test, type Page } from '@playwright/test';
import { quatFromEuler, type EulerSequence } from '../../src/math/euler';
import { normalizeQuat } from '../../src/math/quat';
import { watchConsole } from './console';
import { afterRender } from './frames';

type Quat = readonly [number, number, number, number];

const degrees = (seq: EulerSequence, ...angles: number[]): Quat =>
  Array.from(
    quatFromEuler(
      new Float64Array(4),
      angles.map((a) => (a * Math.PI) / 180),
      seq,
    ),
  ) as unknown as Quat;

const unit = (...q: number[]): Quat =>
  Array.from(normalizeQuat(new Float64Array(4), q)) as unknown as Quat;

interface Readout {
  /** CSS selector; `index` picks among its matches. */
  readonly selector: string;
  readonly index?: number;
  /** Only the match whose text contains this. */
  readonly containing?: string;
  /** The rotation it shows, [x, y, z, w], for the slide's default state. */
  readonly rotation: Quat;
  /** How far off the pasted rotation may be, per component: the readout's rounding. */
  readonly tolerance?: number;
}

const HALF_TURN_Z: Quat = [0, 0, 1, 0];

/** Slides, with the readouts that show one rotation and what it is in their default state. */
const SLIDES: Record<string, Readout[]> = {
  'euler-matrices': [
    { selector: '.demo-readouts .quaternion-terms', rotation: degrees('XYZ', 30, 40, -25) },
    { selector: '.demo-readouts .matrix-grid', rotation: degrees('XYZ', 30, 40, -25) },
  ],
  equivalences: [
    { selector: '.sequence-readout .matrix-grid', rotation: HALF_TURN_Z },
    { selector: '.quaternion-line', rotation: HALF_TURN_Z },
  ],
  'rotation-order': [
    { selector: '.convention-line', index: 0, rotation: degrees('ZYX', 90, -30, 45) },
    { selector: '.convention-line', index: 1, rotation: degrees('zyx', 90, -30, 45) },
    {
      selector: '.reading-pair .matrix-grid',
      index: 1,
      rotation: degrees('zyx', 90, -30, 45),
    },
  ],
  'yaw-pitch-roll': [
    {
      selector: '.demo-readouts .readout-line',
      containing: 'α =',
      rotation: degrees('ZYX', 30, -20, 15),
    },
    { selector: '.demo-readouts .quaternion-terms', rotation: degrees('ZYX', 30, -20, 15) },
  ],
  'quaternion-rotation': [
    { selector: '.composite', index: 0, rotation: unit(0.5, 0.5, -0.5, 0.5) },
    { selector: '.composite', index: 1, rotation: unit(0.5, 0.5, 0.5, 0.5) },
  ],
  'rotating-points': [
    // r = ⟨cos 60°, sin 60° a⟩, a = (0,300; 0,400; 0,866).
    {
      selector: '.formula-panel td',
      containing: '⟨0',
      index: 0,
      rotation: unit(0.2598, 0.3464, 0.75, 0.5),
    },
    { selector: '.readout-line', containing: ' a = (', rotation: unit(0.2598, 0.3464, 0.75, 0.5) },
  ],
  hyperspheres: [
    {
      selector: '.readout-line',
      containing: 'exp(s u)',
      rotation: [0, 0, Math.sin(Math.PI / 3), Math.cos(Math.PI / 3)],
    },
  ],
  'quaternion-to-axis-angle': [
    // θ = 10⁻⁴ rad: the digits that matter are in the sixth decimal.
    {
      selector: '.recovered-q',
      rotation: unit(0.000024, 0.00003, 0.000032, 1),
      tolerance: 1e-6,
    },
  ],
};

interface Copied {
  readonly where: string;
  readonly text: string;
  readonly rotation: Quat;
  readonly tolerance: number;
}

async function copyReadouts(page: Page, slug: string, readouts: Readout[]): Promise<Copied[]> {
  await page.goto(`./slides/${slug}/`);
  await expect(page.locator('.stage-canvas')).toBeVisible();
  const copied: Copied[] = [];
  for (const [language, button] of [
    ['pt', 'button[lang="pt-BR"]'],
    ['en', 'button[lang="en"]'],
  ] as const) {
    await page.locator(button).click();
    await expect(page.locator('html')).toHaveAttribute('lang', language === 'pt' ? 'pt-BR' : 'en');
    for (const readout of readouts) {
      let matches = page.locator(readout.selector);
      if (readout.containing) matches = matches.filter({ hasText: readout.containing });
      const element = matches.nth(readout.index ?? 0);
      const text = await element.innerText();
      copied.push({
        where: `${slug} ${readout.selector} #${readout.index ?? 0} (${language})`,
        text,
        rotation: readout.rotation,
        tolerance: readout.tolerance ?? 3e-3,
      });
    }
  }
  return copied;
}

/** The representations slide's rotation, [x, y, z, w], from its address (6 decimals). */
function urlRotation(page: Page): number[] {
  const q = new URL(page.url()).searchParams.get('q');
  return q ? q.split(',').map(Number) : [];
}

/** The same from its quaternion fields (4 decimals), as the demo's render after a paste wrote them. */
async function fieldRotation(page: Page): Promise<number[]> {
  const [w, x, y, z] = await page
    .locator('.quaternion-fields input')
    .evaluateAll((inputs) =>
      inputs.map((input) =>
        Number((input as HTMLInputElement).value.replace('−', '-').replace(',', '.')),
      ),
    );
  return [x, y, z, w].map((c) => c ?? NaN);
}

const distance = (a: readonly number[], b: Quat) => {
  if (a.length !== 4) return Infinity;
  const sign = a.reduce((sum, c, i) => sum + c * (b[i] as number), 0) < 0 ? -1 : 1;
  return Math.max(...a.map((c, i) => Math.abs(sign * c - (b[i] as number))));
};

test('readouts copied off the slides, in both languages, paste back as their rotation', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const problems = watchConsole(page);
  const copied: Copied[] = [];
  for (const [slug, readouts] of Object.entries(SLIDES))
    copied.push(...(await copyReadouts(page, slug, readouts)));

  await page.goto('./slides/representations/');
  const box = page.locator('.paste-box');
  const read = page.locator('.paste button');
  const result = page.locator('.paste-result');
  for (const { where, text, rotation, tolerance } of copied) {
    // From a rotation none of them is (a quarter turn about x), so each paste has to move it.
    await box.fill('0,7071 0,7071 0 0');
    await read.click();
    await box.fill(text);
    await read.click();
    await expect(
      box,
      `${where}: ${JSON.stringify(text)} → ${await result.innerText()}`,
    ).not.toHaveAttribute('aria-invalid', 'true');
    if (tolerance >= 1e-4) {
      await afterRender(page);
      const shown = await fieldRotation(page);
      expect(
        distance(shown, rotation),
        `${where}: ${JSON.stringify(text)} read as ${shown.join(', ')}`,
      ).toBeLessThan(tolerance);
    } else {
      await expect
        .poll(() => distance(urlRotation(page), rotation), {
          message: `${where}: ${JSON.stringify(text)} read as ${urlRotation(page).join(', ')}`,
        })
        .toBeLessThan(tolerance);
    }
  }
  expect(problems).toEqual([]);
});

test('the paste box’s messages wrap: a long refusal or note never widens the page', async ({
  page,
}) => {
  await page.goto('./slides/representations/');
  const box = page.locator('.paste-box');
  const read = page.locator('.paste button');
  // A 4×4 with a huge translation: the note quotes it. And an unbroken word.
  for (const text of [
    `1 0 0 ${'9'.repeat(300)}\n0 1 0 0\n0 0 1 0\n0 0 0 1`,
    `1 0 0 ${'x'.repeat(400)}`,
  ]) {
    await box.fill(text);
    await read.click();
    await expect(page.locator('.paste-result')).not.toBeEmpty();
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    expect(width).toBeLessThanOrEqual(1280);
  }
});
