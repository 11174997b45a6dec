import { expect, test, type Page } from '@playwright/test';
import { openWatched } from './console';
import { distinctColours } from './pixels';
import type { GlHarness } from './harness/gl-harness';

const HARNESS = './tests/e2e/harness/gl.html';

async function open(page: Page): Promise<string[]> {
  const problems = await openWatched(page, HARNESS);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  return problems;
}

const harness = () => (window as unknown as { glHarness: GlHarness }).glHarness;

test.describe('the quaternion vertex shader', () => {
  test('quatRotate on the GPU matches rotateVec3 on 1000 random (q, v) pairs within 1e-5', async ({
    page,
  }) => {
    await open(page);
    const result = (await page.evaluate(`(${harness})().feedback(1000, 7)`)) as ReturnType<
      GlHarness['feedback']
    >;
    expect(result.count).toBe(1000);
    expect(result.glError).toBe(0);
    expect(result.maxError, JSON.stringify(result.worst)).toBeLessThanOrEqual(1e-5);
    // And the capture is not trivially zero: the worst case has a real rotated vector.
    expect(Math.hypot(...result.worst.got)).toBeGreaterThan(0);
  });

  test('draws the same image as the matrix shader for 20 random rotations', async ({ page }) => {
    await open(page);
    const { results, glError } = (await page.evaluate(
      `(${harness})().renderParity(20, 11)`,
    )) as ReturnType<GlHarness['renderParity']>;
    expect(glError).toBe(0);
    expect(results).toHaveLength(20);
    for (const [i, r] of results.entries()) {
      expect(r.covered, `rotation ${i}: the airplane must cover part of the image`).toBeGreaterThan(
        0.03,
      );
      expect(
        r.differing,
        `rotation ${i}: share of pixels differing by more than 1`,
      ).toBeLessThanOrEqual(0.001);
    }
  });

  const poses: [string, number[], number[]][] = [
    ['90° about Z', [0, 0, Math.SQRT1_2, Math.SQRT1_2], [0, 1, 0]],
    ['180° about X', [1, 0, 0, 0], [1, 0, 0]],
    ['120° about (1, 1, 1)', [0.5, 0.5, 0.5, 0.5], [0, 1, 0]],
  ];
  for (const [name, rotation, landsAt] of poses) {
    test(`after ${name}, the +X marker lands where the CPU predicts (±1 px)`, async ({ page }) => {
      await open(page);
      const result = (await page.evaluate(
        `(${harness})().markerPose(${JSON.stringify(rotation)})`,
      )) as ReturnType<GlHarness['markerPose']>;
      expect(result.glError).toBe(0);
      result.rotated.forEach((c, i) => expect(c).toBeCloseTo(landsAt[i]!, 12));
      expect(result.pixels, 'marker pixels found').toBeGreaterThan(20);
      expect(result.found).not.toBeNull();
      expect(Math.abs(result.found![0]! - result.expected[0]!)).toBeLessThanOrEqual(1);
      expect(Math.abs(result.found![1]! - result.expected[1]!)).toBeLessThanOrEqual(1);
    });
  }
});

test('the GLSL ES 1.00 twins compile on WebGL1 and draw what the 3.00 shaders draw', async ({
  page,
}) => {
  await open(page);
  const result = (await page.evaluate(`(${harness})().webgl1Twins()`)) as ReturnType<
    GlHarness['webgl1Twins']
  >;
  expect(result.webgl1).toBe(true);
  expect(result.linked, result.log).toBe(true);
  expect(result.covered).toBeGreaterThan(0.03);
  expect(result.matching).toBeGreaterThan(0.999);
});

test('the plot widget draws its series and describes them in text', async ({ page }) => {
  const problems = await open(page);
  const result = (await page.evaluate(`(${harness})().plot()`)) as Awaited<
    ReturnType<GlHarness['plot']>
  >;
  expect(result.canvases).toBe(1);
  expect(result.caption).toBe('Velocidade angular');
  expect(result.summary).toContain('slerp: de 0,50 a 2,00');
  await expect.poll(() => distinctColours(page, page.locator('#plot canvas'))).toBeGreaterThan(3);
  expect(problems).toEqual([]);
});

test.describe('the WebGL layer', () => {
  test('survives two context lose/restore cycles and draws again, with no console error', async ({
    page,
  }) => {
    const problems = await open(page);
    await page.evaluate(`(${harness})().startScene()`);
    const scene = (expression: string) => page.evaluate(`(${harness})().scene.${expression}`);
    await expect.poll(() => scene('frames()')).toBeGreaterThan(0);
    expect(await scene('centreDrawn()')).toBe(true);
    for (let cycle = 1; cycle <= 2; cycle++) {
      const before = (await scene('frames()')) as number;
      await scene('loseContext()');
      await expect.poll(() => scene('lost()')).toBe(true);
      await scene('restoreContext()');
      await expect.poll(() => scene('lost()')).toBe(false);
      await expect.poll(() => scene('frames()')).toBeGreaterThan(before);
      expect(await scene('setups()')).toBe(cycle + 1);
      expect(await scene('centreDrawn()')).toBe(true);
    }
    expect(problems).toEqual([]);
  });

  test('draws only on request: one frame for many requests, none while idle or off screen', async ({
    page,
  }) => {
    await open(page);
    await page.evaluate(`(${harness})().startScene()`);
    const scene = (expression: string) => page.evaluate(`(${harness})().scene.${expression}`);
    await expect.poll(() => scene('frames()')).toBeGreaterThan(0);
    await page.waitForTimeout(300);
    const idle = await scene('frames()');
    await page.waitForTimeout(700);
    expect(await scene('frames()'), 'no frame while nothing changes').toBe(idle);

    await page.evaluate(
      `(() => { const s = (${harness})().scene; for (let i = 0; i < 5; i++) s.request(); })()`,
    );
    await expect.poll(() => scene('frames()')).toBe((idle as number) + 1);
    await page.waitForTimeout(300);
    expect(await scene('frames()'), 'five requests, one frame').toBe((idle as number) + 1);

    await page.evaluate(() => window.scrollTo(0, 2500));
    await page.waitForTimeout(300);
    const hidden = await scene('frames()');
    await scene('request()');
    await page.waitForTimeout(400);
    expect(await scene('frames()'), 'nothing drawn off screen').toBe(hidden);
    await page.evaluate(() => window.scrollTo(0, 0));
    await expect.poll(() => scene('frames()')).toBe((hidden as number) + 1);
  });

  test('follows the canvas size and devicePixelRatio', async ({ browser }) => {
    const context = await browser.newContext({
      deviceScaleFactor: 2,
      viewport: { width: 800, height: 600 },
    });
    const page = await context.newPage();
    await open(page);
    await page.evaluate(`(${harness})().startScene()`);
    const scene = (expression: string) => page.evaluate(`(${harness})().scene.${expression}`);
    await expect.poll(() => scene('size()')).toEqual([640, 480]);
    await page.evaluate(() => {
      const canvas = document.getElementById('view') as HTMLCanvasElement;
      canvas.style.width = '200px';
      canvas.style.height = '100px';
    });
    await expect.poll(() => scene('size()')).toEqual([400, 200]);
    await context.close();
  });

  for (const deviceScaleFactor of [1, 1.5]) {
    test(`on a slide, makes the drawing buffer once, at the size its first frame draws (DPR ${deviceScaleFactor})`, async ({
      browser,
    }) => {
      // Reallocating a drawing buffer costs 50–180 ms of blocked main thread on SwiftShader.
      const context = await browser.newContext({
        deviceScaleFactor,
        viewport: { width: 1111, height: 777 },
      });
      const page = await context.newPage();
      await page.addInitScript(() => {
        const log: { made: boolean; resized: number; drawn: number } = {
          made: false,
          resized: 0,
          drawn: 0,
        };
        (window as unknown as { bufferLog: typeof log }).bufferLog = log;
        const proto = HTMLCanvasElement.prototype;
        for (const property of ['width', 'height'] as const) {
          const own = Object.getOwnPropertyDescriptor(proto, property)!;
          Object.defineProperty(proto, property, {
            ...own,
            set(this: HTMLCanvasElement, value: number) {
              if (this.dataset.hasContext && own.get!.call(this) !== value) log.resized++;
              own.set!.call(this, value);
            },
          });
        }
        const getContext = proto.getContext;
        proto.getContext = function (
          this: HTMLCanvasElement,
          ...args: Parameters<typeof getContext>
        ) {
          const gl = getContext.apply(this, args);
          if (gl && args[0] === 'webgl2') {
            this.dataset.hasContext = '1';
            log.made = true;
          }
          return gl;
        } as typeof getContext;
        for (const name of ['drawArrays', 'drawElements'] as const) {
          const draw = WebGL2RenderingContext.prototype[name] as (...a: unknown[]) => void;
          (WebGL2RenderingContext.prototype as unknown as Record<string, unknown>)[name] =
            function (this: WebGL2RenderingContext, ...a: unknown[]) {
              log.drawn++;
              draw.apply(this, a);
            };
        }
      });
      for (const slide of ['rotations', 'quaternion-product', 'matrix-representation']) {
        await page.goto(`./slides/${slide}/`);
        const log = () =>
          page.evaluate(
            () =>
              (
                window as unknown as {
                  bufferLog: { made: boolean; resized: number; drawn: number };
                }
              ).bufferLog,
          );
        await expect.poll(async () => (await log()).drawn, slide).toBeGreaterThan(0);
        await page.waitForTimeout(300);
        expect(await log(), slide).toMatchObject({ made: true, resized: 0 });
      }
      await context.close();
    });
  }

  test('a shader with a syntax error gives an error naming the shader and the line', async ({
    page,
  }) => {
    await open(page);
    const message = (await page.evaluate(`(${harness})().brokenShader()`)) as string;
    expect(message).toContain('The vertex shader "broken.vert" failed to compile');
    const lines = message.split('\n');
    const marked = lines.findIndex((l) => /^> +4 \| /.test(l));
    expect(marked, message).toBeGreaterThan(0);
    expect(lines[marked]).toContain('gl_Position = vec4(a_position, 1.0) +;');
    expect(lines[marked + 1]).toMatch(/^\s+\^ .*0:4/);
  });

  test('without WebGL2, the page says so where the demo would be', async ({ page }) => {
    await open(page);
    for (const language of ['pt', 'en'] as const) {
      const result = (await page.evaluate(`(${harness})().noWebGL('${language}')`)) as ReturnType<
        GlHarness['noWebGL']
      >;
      expect(result.context).toBe(false);
      expect(result.inPage).toBe(true);
      expect(result.text).toContain(language === 'pt' ? 'precisa de WebGL2' : 'needs WebGL2');
    }
  });
});
