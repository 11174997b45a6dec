/**
 * The browser the page benches run in: the end-to-end tests' own (tests/e2e/browser.mjs), with the
 * same flags but one, chosen by `--gpu` (see GPU_MODES).
 */
import { chromium } from '@playwright/test';
import { CHROMIUM_FLAGS, findChromium } from '../tests/e2e/browser.mjs';

/**
 * Two ways to run Chromium's graphics on a machine with no GPU (Chromium's docs/gpu/swiftshader.md
 * names both):
 *
 * - `fallback` (the default): how Chrome draws for a person on such a machine. The page's raster,
 *   its 2D canvases and the compositor run in software, and WebGL alone runs on SwiftShader.
 *   chrome://gpu reads "Compositing: Software only" and "WebGL: Software only". (Since Chrome 139
 *   that WebGL fallback is opt-in, `--enable-unsafe-swiftshader` or the EnableUnsafeSwiftShader
 *   policy, which the benches pass; without it such a machine gets no WebGL and the site's notice.)
 * - `driver`: the end-to-end tests' `--use-angle=swiftshader`. SwiftShader stands in for a GPU
 *   driver, so Chromium takes the paths of a machine with a GPU and runs all of them on the CPU:
 *   page tiles, 2D canvases, and compositing every frame, which headless Chromium then reads back.
 *   chrome://gpu reads "Compositing: Hardware accelerated". Chromium's docs present this as the way
 *   to exercise GPU code on bots without one: a person's browser takes these paths on a real GPU,
 *   where they cost little, never on SwiftShader.
 *
 * The tests keep `driver`, to exercise the GPU paths; the benches model the person, so they default
 * to `fallback`. Run them with `--gpu driver` to get the tests' setup.
 */
export const GPU_MODES = Object.freeze({
  fallback: Object.freeze(['--use-angle=swiftshader-webgl']),
  driver: Object.freeze(['--use-angle=swiftshader']),
});

/**
 * `--gpu fallback|driver` from argv (default `fallback`). An unknown mode stops the bench, and so
 * does a near miss (`--gpu=driver`, `--gpus`), which would otherwise measure the default unawares.
 */
export function gpuMode(argv = process.argv.slice(2)) {
  const stray = argv.find((arg) => arg.startsWith('--gpu') && arg !== '--gpu');
  if (stray) throw new Error(`Write the mode after a space: --gpu fallback|driver; got ${stray}`);
  const at = argv.indexOf('--gpu');
  const mode = at >= 0 ? argv[at + 1] : 'fallback';
  if (!mode || !Object.hasOwn(GPU_MODES, mode)) {
    throw new Error(`--gpu takes one of ${Object.keys(GPU_MODES).join(', ')}; got ${mode}`);
  }
  return mode;
}

/** The tests' flags with the graphics of `mode` (GPU_MODES) in place of theirs. */
export function benchFlags(mode = gpuMode()) {
  return [...CHROMIUM_FLAGS.filter((flag) => !flag.startsWith('--use-angle=')), ...GPU_MODES[mode]];
}

/** The executable's path; undefined means Playwright's own browser (Playwright finds it). */
export function chromiumPath() {
  return findChromium().executablePath;
}

/** An executable path for tools that need one (Lighthouse): Playwright's own when none is set. */
export function chromiumExecutable() {
  return chromiumPath() ?? chromium.executablePath();
}

export function launchChromium(extraArgs = [], mode = gpuMode()) {
  const executablePath = chromiumPath();
  return chromium.launch({
    ...(executablePath ? { executablePath } : {}),
    args: [...benchFlags(mode), ...extraArgs],
  });
}
