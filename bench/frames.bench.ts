/**
 * Frame time on the GPU path the demos use: the airplane alone and the gimbal scene (three rings,
 * axes and the airplane) at 800×600, through the quaternion shader and the matrix shader in the same
 * run, in the test browser (Chromium on SwiftShader where there is no GPU).
 *
 * Like allocations.bench.ts it does its work when Vitest collects it: it builds the site with the
 * test harness (`vite build --mode test`), serves it, opens tests/e2e/harness/gl.html and calls
 * `glHarness.frameTimes`, then writes bench/results/frames.json for bench/report.mjs.
 *
 * It keeps the tests' flags (SwiftShader as the GPU driver: `--gpu driver` of the page benches, see
 * bench/chromium.mjs). It times WebGL frames alone, which run on SwiftShader in either mode.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { build, preview } from 'vite';
import { bench } from 'vitest';
import { launchChromium } from './chromium.mjs';

const root = resolve(import.meta.dirname, '..');
await build({ root, mode: 'test', logLevel: 'warn' });
const server = await preview({
  root,
  mode: 'test',
  preview: { port: 4175, strictPort: false },
  logLevel: 'warn',
});
const url = server.resolvedUrls?.local[0] ?? 'http://localhost:4175/';
const browser = await launchChromium([], 'driver');
const results: unknown[] = [];
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
  await page.goto(`${url}tests/e2e/harness/gl.html`);
  await page.locator('body[data-ready="true"]').waitFor();
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    return gl && info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  });
  // As the site draws ('auto': no multisampling on a software renderer), then with 4× MSAA forced.
  for (const antialias of ['auto', true]) {
    for (const scene of ['airplane', 'gimbal']) {
      const result = await page.evaluate(
        `window.glHarness.frameTimes(${JSON.stringify(scene)}, 200, 800, 600, ${JSON.stringify(antialias)})`,
      );
      results.push({
        ...(result as object),
        renderer,
        mode: antialias === 'auto' ? 'auto' : 'forced',
      });
    }
  }
} finally {
  await browser.close();
  await new Promise<void>((done) => server.httpServer.close(() => done()));
}

console.log('Frame time at 800×600 (ms, median over 20 batches of 10 frames per shader):');
type Row = {
  scene: string;
  antialias: boolean;
  triangles: number;
  quaternionMs: number;
  matrixMs: number;
};
for (const row of results as Row[]) {
  console.log(
    `  ${row.scene.padEnd(9)} ${row.antialias ? 'MSAA 4×' : 'no MSAA'}  ${String(row.triangles).padStart(5)} triangles  ` +
      `quaternion ${row.quaternionMs.toFixed(2)}  matrix ${row.matrixMs.toFixed(2)}  ` +
      `ratio ${(row.quaternionMs / row.matrixMs).toFixed(3)}`,
  );
}
mkdirSync(resolve(root, 'bench/results'), { recursive: true });
writeFileSync(resolve(root, 'bench/results/frames.json'), JSON.stringify(results, null, 2) + '\n');

bench('frame time (see the printed table)', () => {}, {
  iterations: 1,
  time: 0,
  warmupIterations: 0,
  warmupTime: 0,
});
