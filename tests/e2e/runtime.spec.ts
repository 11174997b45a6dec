/**
 * The demo runtime (src/ui/demo/runtime.ts), through the smallest slide built on it
 * (tests/e2e/harness/example-slide/) and through every slide of the lesson: state set from outside
 * is validated as the address is, changes batch into one render per frame, the language re-renders,
 * and a demo mounted and disposed 20 times leaves nothing behind.
 */
import { expect, test, type Page } from '@playwright/test';
import { slides } from '../../src/slides/manifest';
import type { DemoTestHooks } from '../../src/ui/demo/runtime';
import { watchConsole } from './console';

const EXAMPLE = './harness/example-slide/';

interface TestWindow {
  demoTest?: DemoTestHooks;
  leaks?: () => Record<string, number>;
}

/** Waits for the page's demo and its test hooks. */
async function openDemo(page: Page, path: string): Promise<void> {
  await page.goto(path);
  await page.waitForFunction(() => (window as TestWindow).demoTest !== undefined);
}

test.describe('the example slide', () => {
  test('draws, and its slider, the address and the readout follow one state', async ({ page }) => {
    const problems = watchConsole(page);
    await openDemo(page, EXAMPLE);
    await expect(page.locator('.stage-canvas')).toBeVisible();
    const readout = page.locator('.demo-readouts');
    // θ = 30°: q0 = cos 15° = 0.9659, q3 = sin 15° = 0.2588.
    await expect(readout).toContainText('0,9659');
    await expect(readout).toContainText('0,2588');
    await page.locator('.demo-controls input[type=text]').fill('90');
    await page.locator('.demo-controls input[type=text]').press('Enter');
    await expect(readout).toContainText('0,7071');
    await expect(page).toHaveURL(/[?&]theta=90\b/);
    expect(problems).toEqual([]);
  });

  test('setState is validated as the address is; getState gives the address’s forms', async ({
    page,
  }) => {
    await openDemo(page, EXAMPLE);
    const result = await page.evaluate(() => {
      const hooks = (window as TestWindow).demoTest as DemoTestHooks;
      const fine = hooks.demo.setState({ theta: 120 });
      const after = hooks.demo.getState();
      const bad = hooks.demo.setState({ theta: 'abc' });
      const afterBad = hooks.demo.getState();
      const clamped = hooks.demo.setState({ theta: 400 });
      const afterClamped = hooks.demo.getState();
      const unknown = hooks.demo.setState({ phi: 1 });
      return {
        fine: fine.length,
        after,
        bad: bad.map((n) => n.kind),
        afterBad,
        clamped: clamped.map((n) => n.kind),
        afterClamped,
        unknown: unknown.map((n) => `${n.key}:${n.kind}`),
      };
    });
    expect(result.fine).toBe(0);
    expect(result.after).toEqual({ theta: '120' });
    expect(result.bad).toEqual(['invalid']);
    expect(result.afterBad).toEqual({ theta: '120' });
    expect(result.clamped).toEqual(['clamped']);
    expect(result.afterClamped).toEqual({ theta: '180' });
    expect(result.unknown).toEqual(['phi:unknown']);
    await expect(page.locator('.demo-controls input[type=text]')).toHaveValue('180,0');
    await expect(page).toHaveURL(/[?&]theta=180\b/);
  });

  test('changes made together render once, in the next frame; a language change renders again', async ({
    page,
  }) => {
    await openDemo(page, EXAMPLE);
    const writes = await page.evaluate(async () => {
      const hooks = (window as TestWindow).demoTest as DemoTestHooks;
      const readout = document.querySelector('.demo-readouts') as HTMLElement;
      let batches = 0;
      const observer = new MutationObserver(() => (batches += 1));
      observer.observe(readout, { subtree: true, childList: true, characterData: true });
      for (const theta of [10, 20, 40]) hooks.demo.setState({ theta });
      const before = batches;
      await new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 50)));
      observer.disconnect();
      return { before, after: batches, text: readout.textContent };
    });
    // Nothing is written in the same task; one render (one batch of mutations) for the three.
    expect(writes.before).toBe(0);
    expect(writes.after).toBe(1);
    expect(writes.text).toContain('0,9397'); // cos 20°, from θ = 40°
    await page.getByRole('button', { name: 'EN', exact: true }).click();
    await expect(page.locator('.demo-readouts')).toContainText('0.9397');
  });
});

test('a stage given to demo.view draws in the frame its demo renders, not the one after', async ({
  page,
}) => {
  // Each animation frame's time, and the frame of the first draw after drawnAt is set to −1.
  await page.addInitScript(() => {
    const seen = window as unknown as { frameTime: number; drawnAt: number };
    seen.drawnAt = 0;
    const request = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (callback) =>
      request((time) => {
        seen.frameTime = time;
        callback(time);
      });
    const clear = WebGL2RenderingContext.prototype.clear;
    WebGL2RenderingContext.prototype.clear = function (mask) {
      if (seen.drawnAt < 0) seen.drawnAt = seen.frameTime;
      return clear.call(this, mask);
    };
  });
  await openDemo(page, './slides/arcball/');
  await expect(page.locator('.stage-canvas')).toBeVisible();
  const frames = await page.evaluate(async () => {
    const seen = window as unknown as { frameTime: number; drawnAt: number };
    const twoFrames = () =>
      new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
    await twoFrames();
    let renderedAt = -1;
    const observer = new MutationObserver(() => {
      if (renderedAt < 0) renderedAt = seen.frameTime;
    });
    observer.observe(document.querySelector('.demo-readouts') as HTMLElement, {
      subtree: true,
      childList: true,
      characterData: true,
    });
    seen.drawnAt = -1;
    (window as TestWindow).demoTest?.demo.setState({ q: [0, 0, Math.SQRT1_2, Math.SQRT1_2] });
    await twoFrames();
    observer.disconnect();
    return { renderedAt, drawnAt: seen.drawnAt };
  });
  expect(frames.renderedAt).toBeGreaterThan(0);
  expect(frames.drawnAt).toBe(frames.renderedAt);
});

/**
 * Counts, from before any script runs, what a demo could leave behind: listeners on window and
 * document, animation frames asked for and neither run nor cancelled, and live WebGL objects.
 */
function countLeaks(): void {
  const add = EventTarget.prototype.addEventListener;
  const remove = EventTarget.prototype.removeEventListener;
  const keys = new WeakMap<EventTarget, Set<string>>();
  const keyOf = (type: string, listener: unknown, options: unknown) =>
    `${type}|${String(typeof options === 'boolean' ? options : ((options as { capture?: boolean })?.capture ?? false))}|${registry.get(listener as object) ?? register(listener as object)}`;
  const registry = new WeakMap<object, number>();
  let next = 0;
  const register = (listener: object) => {
    next += 1;
    registry.set(listener, next);
    return next;
  };
  EventTarget.prototype.addEventListener = function (type, listener, options) {
    if ((this === window || this === document) && listener) {
      const set = keys.get(this) ?? new Set();
      keys.set(this, set);
      const key = keyOf(type, listener, options);
      const once = typeof options === 'object' && options?.once;
      if (!set.has(key) && !once) set.add(key);
    }
    return add.call(this, type, listener, options);
  };
  EventTarget.prototype.removeEventListener = function (type, listener, options) {
    if ((this === window || this === document) && listener)
      keys.get(this)?.delete(keyOf(type, listener, options));
    return remove.call(this, type, listener, options);
  };
  const frames = new Set<number>();
  const request = window.requestAnimationFrame.bind(window);
  const cancel = window.cancelAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) => {
    const id = request((time) => {
      frames.delete(id);
      callback(time);
    });
    frames.add(id);
    return id;
  };
  window.cancelAnimationFrame = (id) => {
    frames.delete(id);
    cancel(id);
  };
  let gl = 0;
  const proto = WebGL2RenderingContext.prototype as unknown as Record<
    string,
    (...args: unknown[]) => unknown
  >;
  for (const kind of ['Buffer', 'VertexArray', 'Program', 'Shader', 'Texture', 'Framebuffer']) {
    const create = proto[`create${kind}`] as (...args: unknown[]) => unknown;
    const destroy = proto[`delete${kind}`] as (...args: unknown[]) => unknown;
    const live = new WeakSet<object>();
    proto[`create${kind}`] = function (this: unknown, ...args: unknown[]) {
      const made = create.apply(this, args);
      if (made) {
        live.add(made as object);
        gl += 1;
      }
      return made;
    };
    proto[`delete${kind}`] = function (this: unknown, ...args: unknown[]) {
      const target = args[0] as object | null;
      if (target && live.has(target)) {
        live.delete(target);
        gl -= 1;
      }
      return destroy.apply(this, args);
    };
  }
  (window as TestWindow).leaks = () => ({
    windowListeners: keys.get(window)?.size ?? 0,
    documentListeners: keys.get(document)?.size ?? 0,
    frames: frames.size,
    glObjects: gl,
    preferenceListeners: (window as TestWindow).demoTest?.preferenceListeners() ?? -1,
  });
}

/** Every page with a demo: the slides, and the playground (the arcball's demo). */
const PAGES = [
  ...slides.map((slide) => ({ name: slide.slug, path: `./slides/${slide.slug}/` })),
  { name: 'playground', path: './playground/' },
];

test.describe('mounted and disposed 20 times, a demo leaves nothing behind', () => {
  for (const { name, path } of PAGES) {
    test(name, async ({ page }) => {
      const problems = watchConsole(page);
      await page.addInitScript(countLeaks);
      await openDemo(page, path);
      const leaks = () => page.evaluate(() => (window as TestWindow).leaks?.());
      /**
       * What the page holds once the demo has settled: counted after two frames, and again after
       * two more until two counts agree (a chunk that lands late, a plot, asks for one more frame
       * of the live demo; what a disposed demo left behind stays and is counted).
       */
      const settled = async () => {
        // The exercise grades its starter on its own after mounting: the grader's GL objects
        // live until the verdict shows.
        if (name === 'exercise')
          await expect(page.locator('.exercise-grade .exercise-verdict')).toBeVisible();
        let count = await leaks();
        for (let i = 0; i < 10; i++) {
          await page.evaluate(
            () =>
              new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
          );
          const again = await leaks();
          if (JSON.stringify(again) === JSON.stringify(count)) break;
          count = again;
        }
        return count;
      };
      // The first remount counts what one mounted demo holds; twenty more must hold the same.
      await page.evaluate(() => (window as TestWindow).demoTest?.remount());
      const once = await settled();
      await page.evaluate(() => {
        for (let i = 0; i < 20; i++) (window as TestWindow).demoTest?.remount();
      });
      const after = await settled();
      expect(after).toEqual(once);
      await expect(page.locator('.stage-canvas, .no-webgl').first()).toBeVisible();
      expect(problems).toEqual([]);
    });
  }
});
