/**
 * Slide 23 and the playground: Shoemake's arcball. Drags are scripted in pixels; the expected
 * rotation is computed here from the same ball mapping (the ball's centre and radius, which the
 * canvas publishes as data- attributes) and compared with the full-precision quaternion the canvas
 * publishes too (`data-quaternion`, gl-matrix order x, y, z, w).
 */
import { expect, test, type Page } from '@playwright/test';
import {
  arcballPoint,
  axisAngleFromQuat,
  conjugate,
  hamilton,
  normalizeQuat,
  rotateVec3,
} from '../../src/math';
import { openWatched } from './console';
import { distinctColours } from './pixels';
import { accessibilityViolations } from './a11y';

const SLIDE = './slides/arcball/';
const PLAYGROUND = './playground/';
const q4 = () => new Float64Array(4);
const v3 = () => new Float64Array(3);
const deg = (d: number) => (d * Math.PI) / 180;

interface BallInfo {
  readonly left: number;
  readonly top: number;
  readonly cx: number;
  readonly cy: number;
  readonly r: number;
  /** The camera's rotation from view to world coordinates. */
  readonly camera: Float64Array;
}

async function ballInfo(page: Page): Promise<BallInfo> {
  const canvas = page.locator('.stage-canvas');
  await expect(canvas).toHaveAttribute('data-ball-r', /^\d/);
  return canvas.evaluate((element: HTMLElement) => {
    const rect = element.getBoundingClientRect();
    const data = element.dataset;
    return {
      left: rect.left,
      top: rect.top,
      cx: Number(data.ballCx),
      cy: Number(data.ballCy),
      r: Number(data.ballR),
      camera: new Float64Array((data.camera ?? '').split(',').map(Number)),
    };
  });
}

/** The whole pixel nearest a point given in ball units (x right, y up, radius 1). */
function pixel(ball: BallInfo, x: number, y: number): { x: number; y: number } {
  return {
    x: Math.round(ball.left + ball.cx + x * ball.r),
    y: Math.round(ball.top + ball.cy - y * ball.r),
  };
}

/** The ball point under a pixel: Shoemake's mapping, as the page does it. */
function ballPointAt(ball: BallInfo, at: { x: number; y: number }): Float64Array {
  return arcballPoint(
    v3(),
    (at.x - ball.left - ball.cx) / ball.r,
    (ball.cy - (at.y - ball.top)) / ball.r,
  ) as Float64Array;
}

async function orientation(page: Page): Promise<Float64Array> {
  const text = await page.locator('.stage-canvas').getAttribute('data-quaternion');
  return new Float64Array((text ?? '').split(',').map(Number));
}

/** q = p1 p0* with the points as pure quaternions, carried to the world: (C q C*) start. */
function shoemake(
  start: Float64Array,
  camera: Float64Array,
  p0: Float64Array,
  p1: Float64Array,
): Float64Array {
  const turn = hamilton(q4(), [p1[0]!, p1[1]!, p1[2]!, 0], [-p0[0]!, -p0[1]!, -p0[2]!, 0]);
  normalizeQuat(turn, turn);
  const world = hamilton(q4(), hamilton(q4(), camera, turn), conjugate(q4(), camera));
  return normalizeQuat(q4(), hamilton(q4(), world, start)) as Float64Array;
}

function expectQuat(actual: Float64Array, expected: ArrayLike<number>, eps = 1e-6): void {
  expect(actual.length).toBe(4);
  for (let i = 0; i < 4; i++) expect(Math.abs(actual[i]! - expected[i]!)).toBeLessThan(eps);
}

/** The turn from `before` to `after` (after = d · before): its unit axis and angle. */
function turnBetween(before: Float64Array, after: Float64Array) {
  const delta = hamilton(q4(), after, conjugate(q4(), before));
  const axis = v3();
  const angle = axisAngleFromQuat(axis, delta);
  return { axis, angle };
}

function expectParallel(axis: Float64Array, expected: ArrayLike<number>, eps = 1e-6): void {
  const sign = axis[0]! * expected[0]! + axis[1]! * expected[1]! + axis[2]! * expected[2]! < 0;
  for (let i = 0; i < 3; i++)
    expect(Math.abs((sign ? -axis[i]! : axis[i]!) - expected[i]!)).toBeLessThan(eps);
}

async function drag(page: Page, points: { x: number; y: number }[]): Promise<void> {
  const [first, ...rest] = points;
  if (!first) return;
  await page.mouse.move(first.x, first.y);
  await page.mouse.down();
  for (const point of rest) await page.mouse.move(point.x, point.y, { steps: 6 });
  await page.mouse.up();
}

async function open(page: Page, path: string): Promise<string[]> {
  const problems = await openWatched(page, path);
  await expect(page.locator('.stage-canvas')).toHaveAttribute('data-quaternion', /,/);
  return problems;
}

/** The view shows a drawn scene (SwiftShader on a loaded machine can take a while). */
async function expectDrawn(page: Page): Promise<void> {
  await expect
    .poll(() => distinctColours(page, page.locator('.stage-canvas')), { timeout: 60_000 })
    .toBeGreaterThan(12);
}

test.describe('arcball: dragging the ball', () => {
  test('a drag turns the model by Shoemake’s q = p1 p0*, and the link keeps it', async ({
    page,
    context,
  }) => {
    const problems = await open(page, SLIDE);
    await expectDrawn(page);
    const ball = await ballInfo(page);
    const start = await orientation(page);
    expectQuat(start, [0, 0, 0, 1], 1e-12);
    const from = pixel(ball, -0.3, 0.2);
    const to = pixel(ball, 0.25, -0.35);
    await drag(page, [from, pixel(ball, 0.6, 0.5), to]);
    const expected = shoemake(start, ball.camera, ballPointAt(ball, from), ballPointAt(ball, to));
    await expect.poll(async () => (await orientation(page))[3]).not.toBe(1);
    expectQuat(await orientation(page), expected);
    // The readout shows it, scalar first.
    const shown = [expected[3]!, expected[0]!, expected[1]!, expected[2]!].map((c) =>
      c.toFixed(4).replace('.', ',').replace('-', '−'),
    );
    expect(await page.locator('.quaternion-readout .value').allInnerTexts()).toEqual(shown);
    // A copy of the address opens on the same orientation and the same readouts.
    await expect.poll(() => new URL(page.url()).searchParams.get('q')).not.toBeNull();
    const side = await page.locator('.demo-side').innerText();
    const other = await context.newPage();
    await open(other, page.url());
    expectQuat(await orientation(other), expected);
    await expect.poll(() => other.locator('.demo-side').innerText()).toBe(side);
    expect(problems).toEqual([]);
  });

  test('a closed loop, p0 → p1 → p2 → p0 without letting go, comes back to the start', async ({
    page,
  }) => {
    const problems = await open(page, `${SLIDE}?q=0.2,-0.3,0.1,0.927362&model=airplane`);
    const ball = await ballInfo(page);
    const start = await orientation(page);
    const p0 = pixel(ball, 0.1, -0.2);
    await page.mouse.move(p0.x, p0.y);
    await page.mouse.down();
    for (const [x, y] of [
      [0.7, 0.3],
      [-0.5, 0.6],
      [1.4, -0.2],
    ] as const) {
      const p = pixel(ball, x, y);
      await page.mouse.move(p.x, p.y, { steps: 8 });
    }
    // Far from the start on the way…
    expect(turnBetween(start, await orientation(page)).angle).toBeGreaterThan(deg(20));
    await page.mouse.move(p0.x, p0.y, { steps: 8 });
    await page.mouse.up();
    // …and exactly back at it (the drag is always measured from where it began).
    expectQuat(await orientation(page), start, 1e-8);
    expect(problems).toEqual([]);
  });

  test('a drag from one rim to the other, over the front, turns a whole 360°: q becomes −q', async ({
    page,
  }) => {
    await open(page, `${SLIDE}?q=0,0,0.382683,0.92388`);
    const ball = await ballInfo(page);
    const start = await orientation(page);
    // Beyond the rim the point is taken to the silhouette: the two ends are opposite points.
    const from = pixel(ball, -1.1, 0);
    const to = pixel(ball, 1.1, 0);
    await drag(page, [from, pixel(ball, 0, 0), to]);
    const after = await orientation(page);
    expectQuat(after, shoemake(start, ball.camera, ballPointAt(ball, from), ballPointAt(ball, to)));
    // The same orientation, written with the other sign: a whole turn.
    const dot = after.reduce((sum, c, i) => sum + c * start[i]!, 0);
    expect(dot).toBeLessThan(-0.9999);
  });

  test('Esc during a drag puts the model back where the drag began', async ({ page }) => {
    await open(page, SLIDE);
    const ball = await ballInfo(page);
    const start = await orientation(page);
    const from = pixel(ball, 0, 0);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    const to = pixel(ball, 0.5, 0.3);
    await page.mouse.move(to.x, to.y, { steps: 4 });
    expect(turnBetween(start, await orientation(page)).angle).toBeGreaterThan(deg(30));
    await page.keyboard.press('Escape');
    expectQuat(await orientation(page), start, 1e-12);
    await page.mouse.up();
    expectQuat(await orientation(page), start, 1e-12);
  });

  test('a touch drag turns the model too', async ({ browser }) => {
    const context = await browser.newContext({ hasTouch: true });
    const page = await context.newPage();
    const problems = await open(page, SLIDE);
    const ball = await ballInfo(page);
    const start = await orientation(page);
    const from = pixel(ball, 0, 0.1);
    const to = pixel(ball, 0.4, 0.1);
    const cdp = await context.newCDPSession(page);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [to] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    const expected = shoemake(start, ball.camera, ballPointAt(ball, from), ballPointAt(ball, to));
    await expect.poll(async () => (await orientation(page))[3]).not.toBe(1);
    expectQuat(await orientation(page), expected);
    // The swipe stayed on the demo: no slide change.
    expect(new URL(page.url()).pathname).toContain('/slides/arcball/');
    expect(problems).toEqual([]);
    await context.close();
  });
});

test.describe('arcball: axis constraints', () => {
  test('world axes (the button): the drag turns about the world’s z only', async ({ page }) => {
    const problems = await open(page, SLIDE);
    await page.getByRole('radio', { name: /Eixos do mundo/ }).check({ force: true });
    await expect(page).toHaveURL(/axes=world/);
    const ball = await ballInfo(page);
    const start = await orientation(page);
    // Just below the centre: the world's z circle (the horizon, seen from 20° above) passes there.
    await drag(page, [pixel(ball, -0.1, -0.3), pixel(ball, 0.5, 0.4)]);
    await expect(page.locator('.stage-canvas')).toHaveAttribute('data-constraint', 'world:z');
    const { axis, angle } = turnBetween(start, await orientation(page));
    expect(angle).toBeGreaterThan(deg(20));
    expectParallel(axis, [0, 0, 1]);
    expect(problems).toEqual([]);
  });

  test('Shift (camera axes): a sideways drag turns about the screen’s vertical only', async ({
    page,
  }) => {
    await open(page, `${SLIDE}?q=0.1,0.2,0.3,0.927362`);
    const ball = await ballInfo(page);
    const start = await orientation(page);
    const frameLine = page.locator('.frame-line');
    await expect(frameLine).toHaveText(/^Arrasto livre/);
    const from = pixel(ball, -0.4, 0.05);
    await page.mouse.move(from.x, from.y);
    await page.keyboard.down('Shift');
    // The readout follows the key, which outranks the buttons.
    await expect(frameLine).toHaveText(
      /^Arrasto restrito aos eixos da câmera \(pela tecla segurada\)/,
    );
    await drag(page, [from, pixel(ball, 0.3, 0.45)]);
    await page.keyboard.up('Shift');
    await expect(frameLine).toHaveText(/^Arrasto livre/);
    await expect(page.locator('.stage-canvas')).toHaveAttribute('data-constraint', 'camera:y');
    const { axis, angle } = turnBetween(start, await orientation(page));
    expect(angle).toBeGreaterThan(deg(20));
    // The screen's vertical in world coordinates: C e_y.
    expectParallel(axis, rotateVec3(v3(), ball.camera, [0, 1, 0]));
  });

  test('Ctrl (object axes): the drag turns about one of the object’s own axes', async ({
    page,
  }) => {
    await open(page, `${SLIDE}?q=0.3,-0.1,0.2,0.927362`);
    const ball = await ballInfo(page);
    const start = await orientation(page);
    await page.keyboard.down('Control');
    await drag(page, [pixel(ball, 0.1, 0.5), pixel(ball, -0.3, -0.2)]);
    await page.keyboard.up('Control');
    const constraint = await page.locator('.stage-canvas').getAttribute('data-constraint');
    expect(constraint).toMatch(/^body:[xyz]$/);
    const index = 'xyz'.indexOf(constraint?.slice(-1) ?? '');
    const e = [0, 0, 0];
    e[index] = 1;
    const { axis, angle } = turnBetween(start, await orientation(page));
    expect(angle).toBeGreaterThan(deg(10));
    // The body's axis where the drag began: R_start e_i.
    expectParallel(axis, rotateVec3(v3(), start, e));
  });
});

test.describe('arcball: keyboard and buttons', () => {
  test('arrows turn 5° about the screen’s axes (1° with Shift), R resets, no pointer needed', async ({
    page,
  }) => {
    const problems = await open(page, SLIDE);
    const ball = await ballInfo(page);
    const up = rotateVec3(v3(), ball.camera, [0, 1, 0]);
    const right = rotateVec3(v3(), ball.camera, [1, 0, 0]);
    const identity = new Float64Array([0, 0, 0, 1]);
    await page.locator('.stage-canvas').focus();
    await page.keyboard.press('ArrowRight');
    let turn = turnBetween(identity, await orientation(page));
    expect(Math.abs(turn.angle - deg(5))).toBeLessThan(1e-6);
    expectParallel(turn.axis, up);
    await expect(page.locator('.axis-angle-line')).toContainText('θ = 5,0°');
    await page.keyboard.press('Shift+ArrowRight');
    turn = turnBetween(identity, await orientation(page));
    expect(Math.abs(turn.angle - deg(6))).toBeLessThan(1e-6);
    // The shell's ←/→ are the demo's here: still on this slide.
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    expect(new URL(page.url()).pathname).toContain('/slides/arcball/');
    await page.keyboard.press('r');
    expectQuat(await orientation(page), identity, 1e-12);
    await page.keyboard.press('ArrowDown');
    turn = turnBetween(identity, await orientation(page));
    expect(Math.abs(turn.angle - deg(5))).toBeLessThan(1e-6);
    expectParallel(turn.axis, right);
    // The same turns by buttons.
    await page.getByRole('button', { name: 'Recomeçar (R)' }).click();
    await page.getByRole('button', { name: 'Girar 5° no sentido anti-horário (Q)' }).click();
    turn = turnBetween(identity, await orientation(page));
    expect(Math.abs(turn.angle - deg(5))).toBeLessThan(1e-6);
    expectParallel(turn.axis, rotateVec3(v3(), ball.camera, [0, 0, 1]));
    expect(problems).toEqual([]);
  });

  test('the Euler sliders read the orientation and set it, in the chosen convention', async ({
    page,
  }) => {
    await open(page, `${SLIDE}?lang=en`);
    await page.getByLabel('Convention').selectOption('XYZ');
    await expect(page).toHaveURL(/seq=XYZ/);
    const beta = page.locator('.euler .angle-number').nth(1);
    await beta.fill('90');
    await beta.press('Enter');
    await expect(page.locator('.lock-note')).toContainText('Gimbal lock');
    await expect(page.locator('.axis-angle-line')).toContainText('θ = 90.0°');
    await beta.fill('30');
    await beta.press('Enter');
    await expect(page.locator('.lock-note')).toContainText('far from lining up');
  });
});

test.describe('arcball: the student’s OBJ file', () => {
  const OBJ = ['# a small pyramid', 'v -1 -1 0', 'v 1 -1 0', 'v 1 1 0', 'v -1 1 0', 'v 0 0 1.5']
    .concat(['f 1 4 3 2', 'f 1 2 5', 'f 2 3 5', 'f 3 4 5', 'f 4 1 5'])
    .join('\n');
  const status = (page: Page) => page.locator('.obj-status');

  test('a valid file loads from the picker and is drawn', async ({ page }) => {
    const problems = await open(page, SLIDE);
    await expectDrawn(page);
    const cube = await page.locator('.stage-canvas').screenshot();
    await page.locator('.file-input').setInputFiles({
      name: 'piramide.obj',
      mimeType: 'text/plain',
      buffer: Buffer.from(OBJ),
    });
    await expect(status(page)).toContainText('“piramide.obj”: 6 triângulos, 5 vértices');
    await expect(status(page)).not.toHaveClass(/bad/);
    await expect(page.getByRole('radio', { name: /Seu arquivo OBJ/ })).toBeChecked();
    await expect(page).toHaveURL(/model=obj/);
    await expectDrawn(page);
    // The pyramid, not the cube, is in the picture now.
    await expect
      .poll(async () => (await page.locator('.stage-canvas').screenshot()).equals(cube), {
        timeout: 30_000,
      })
      .toBe(false);
    // It turns like the others.
    const ball = await ballInfo(page);
    await drag(page, [pixel(ball, 0, 0), pixel(ball, 0.3, 0)]);
    expect((await orientation(page))[3]).toBeLessThan(1);
    // One triangle is written in the singular.
    await page.locator('.file-input').setInputFiles({
      name: 'um.obj',
      mimeType: 'text/plain',
      buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n'),
    });
    await expect(status(page)).toContainText('“um.obj”: 1 triângulo, 3 vértices');
    expect(problems).toEqual([]);
  });

  test('a file dropped on the picture loads', async ({ page }) => {
    const problems = await open(page, `${SLIDE}?lang=en`);
    await page.locator('.stage-canvas').evaluate((canvas, text) => {
      const data = new DataTransfer();
      data.items.add(new File([text], 'dropped.obj', { type: 'text/plain' }));
      for (const type of ['dragenter', 'dragover', 'drop'])
        canvas.dispatchEvent(
          new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }),
        );
    }, OBJ);
    await expect(status(page)).toContainText('“dropped.obj”: 6 triangles');
    expect(problems).toEqual([]);
  });

  test('a malformed file is refused with its line number, as text, with no console error', async ({
    page,
  }) => {
    const problems = await open(page, SLIDE);
    const name = '<img src=x onerror="window.hacked=1">.obj';
    await page.locator('.file-input').setInputFiles({
      name,
      mimeType: 'text/plain',
      buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n'),
    });
    await expect(status(page)).toContainText('Linha 5');
    await expect(status(page)).toContainText('índice 9');
    await expect(status(page)).toHaveClass(/bad/);
    // The name is shown as text, never parsed as markup.
    await expect(status(page)).toContainText('<img src=x');
    await expect(page.locator('.obj-status img')).toHaveCount(0);
    expect(await page.evaluate(() => 'hacked' in window)).toBe(false);
    // Not OBJ at all.
    await page.locator('.file-input').setInputFiles({
      name: 'notes.obj',
      mimeType: 'text/plain',
      buffer: Buffer.from('v 0 0 0\nhello world\n'),
    });
    await expect(status(page)).toContainText('Linha 2: “hello world” não é uma instrução OBJ');
    // The cube is still there, still chosen.
    await expect(page.getByRole('radio', { name: /Cubo/ })).toBeChecked();
    expect(problems).toEqual([]);
  });

  test('a file over 10 MB or 200 000 triangles is refused', async ({ page }) => {
    const problems = await open(page, `${SLIDE}?lang=en`);
    await page.locator('.file-input').setInputFiles({
      name: 'huge.obj',
      mimeType: 'text/plain',
      buffer: Buffer.alloc(10 * 1024 * 1024 + 1, '#'),
    });
    await expect(status(page)).toContainText('the limit is 10 MB');
    const faces = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' + 'f 1 2 3\n'.repeat(200_001);
    await page.locator('.file-input').setInputFiles({
      name: 'many.obj',
      mimeType: 'text/plain',
      buffer: Buffer.from(faces),
    });
    await expect(status(page)).toContainText('Line 200004: the model goes past 200,000 triangles');
    await expect(status(page)).toHaveClass(/bad/);
    expect(problems).toEqual([]);
  });

  test('a link that showed a file says the file must be opened again', async ({ page }) => {
    const problems = await open(page, `${SLIDE}?model=obj&lang=en`);
    await expect(status(page)).toContainText('files do not travel in links');
    await expect(page.getByRole('radio', { name: /Cube/ })).toBeChecked();
    expect(problems).toEqual([]);
  });
});

test.describe('playground', () => {
  test('renders the arcball at full size, responds, and speaks both languages', async ({
    page,
  }) => {
    const problems = await open(page, PLAYGROUND);
    await expectDrawn(page);
    await expect(page.locator('h1 [data-lang="pt"]')).toHaveText('Playground: o arcball');
    await expect(page).toHaveTitle(/^Playground: o arcball/);
    const ball = await ballInfo(page);
    expect(ball.r).toBeGreaterThan(200);
    const start = await orientation(page);
    const from = pixel(ball, 0.2, -0.1);
    const to = pixel(ball, -0.3, 0.3);
    await drag(page, [from, to]);
    expectQuat(
      await orientation(page),
      shoemake(start, ball.camera, ballPointAt(ball, from), ballPointAt(ball, to)),
    );
    await expect.poll(() => new URL(page.url()).searchParams.get('q')).not.toBeNull();
    // The way back to the slide carries the orientation.
    const back = page.locator('.page-link');
    await expect(back).toHaveText(/Voltar ao slide/);
    await back.hover();
    await expect(back).toHaveAttribute('href', /\.\.\/slides\/arcball\/\?q=/);
    await page.getByRole('button', { name: 'EN', exact: true }).click();
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(page).toHaveTitle(/^Playground: the arcball/);
    await expect(page.locator('.demo-controls')).not.toContainText(/[ãõçê]/);
    await expect(back).toHaveText(/Back to the slide/);
    await back.click();
    await page.waitForURL('**/slides/arcball/**');
    expectQuat(
      await orientation(page),
      shoemake(start, ball.camera, ballPointAt(ball, from), ballPointAt(ball, to)),
    );
    expect(problems).toEqual([]);
  });

  test('a refused dropped file is said over the figure, in view, until closed or a good file comes', async ({
    page,
  }) => {
    const problems = await open(page, `${PLAYGROUND}?lang=en`);
    const drop = (name: string, text: string) =>
      page.locator('.stage-canvas').evaluate(
        (canvas, { name, text }) => {
          const data = new DataTransfer();
          data.items.add(new File([text], name, { type: 'text/plain' }));
          for (const type of ['dragenter', 'dragover', 'drop'])
            canvas.dispatchEvent(
              new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }),
            );
        },
        { name, text },
      );
    const refusal = page.locator('.figure-refusal');
    const inView = async () => {
      const box = await refusal.boundingBox();
      const viewport = page.viewportSize();
      expect(box).not.toBeNull();
      expect(viewport).toEqual({ width: 1280, height: 800 });
      if (!box || !viewport) return;
      expect(box.x).toBeGreaterThanOrEqual(0);
      expect(box.y).toBeGreaterThanOrEqual(0);
      expect(box.x + box.width).toBeLessThanOrEqual(viewport.width);
      expect(box.y + box.height).toBeLessThanOrEqual(viewport.height);
    };
    await expect(refusal).toBeHidden();
    await drop('notes.obj', 'hello world\n');
    await expect(refusal).toBeVisible();
    await expect(refusal).toContainText(
      '“notes.obj” refused. Line 1: “hello world” is not an OBJ statement',
    );
    await inView();
    expect(await accessibilityViolations(page)).toEqual([]);
    // In the page's language, whichever it is switched to.
    await page.getByRole('button', { name: 'PT', exact: true }).click();
    await expect(refusal).toContainText(
      '“notes.obj” recusado. Linha 1: “hello world” não é uma instrução OBJ',
    );
    await inView();
    // Closed, it stays closed; the next refusal shows again, a good file takes it away.
    await refusal.getByRole('button', { name: 'Fechar' }).click();
    await expect(refusal).toBeHidden();
    await drop('empty.obj', '# nothing\n');
    await expect(refusal).toContainText('“empty.obj” recusado');
    await drop('square.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n');
    await expect(page.locator('.obj-status')).toContainText('“square.obj”: 2 triângulos');
    await expect(refusal).toBeHidden();
    expect(problems).toEqual([]);
  });

  test('is linked from the title page and from the slide', async ({ page }) => {
    const problems = await openWatched(page, './');
    await page.getByRole('link', { name: 'O arcball em tamanho grande' }).click();
    await page.waitForURL('**/playground/');
    await expect(page.locator('.stage-canvas')).toBeVisible();
    await page.goto(SLIDE);
    await page.getByRole('link', { name: /Abrir no playground/ }).click();
    await page.waitForURL('**/playground/**');
    await expect(page.locator('.stage-canvas')).toBeVisible();
    expect(problems).toEqual([]);
  });

  test('has no accessibility violations (axe-core), in both languages', async ({ page }) => {
    for (const lang of ['pt', 'en']) {
      await open(page, `${PLAYGROUND}?lang=${lang}`);
      expect(await accessibilityViolations(page)).toEqual([]);
    }
  });
});
