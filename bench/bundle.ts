/**
 * The math library as the site ships it: src/math bundled by rolldown (Vite's bundler) into one
 * module, whose internal calls are direct. Benchmarks import this, not the sources: under Vitest
 * each call across a source module goes through the module runner's namespace getters (about 20 ns
 * a call), which a bundle never pays and which would swamp a 5 ns function.
 */
import { mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'rolldown';
import type * as MathModule from '../src/math';

const root = resolve(import.meta.dirname, '..');
const file = resolve(root, 'bench/results/math.bundle.mjs');
mkdirSync(resolve(root, 'bench/results'), { recursive: true });
await build({
  input: resolve(root, 'src/math/index.ts'),
  output: { file, format: 'esm' },
  logLevel: 'silent',
});

const math: typeof MathModule = await import(/* @vite-ignore */ pathToFileURL(file).href);
export default math;
