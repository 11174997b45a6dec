#!/usr/bin/env node
/**
 * Does taking WebGL off the main thread lift the Lighthouse score? An A/B on one slide's page:
 * lerp-slerp's built HTML (its text, styles and fonts, no script of the site) with a demo's GL
 * start added after the first paint, on the main thread (`offthread/main/`) or in a worker on the
 * canvas's OffscreenCanvas (`offthread/worker/`). The pages are written into dist/ (run
 * `vite build` first), then `lighthouse.mjs --paths` runs both; other flags (`--runs 3`) pass on.
 *
 *   npm run build && node bench/offthread.mjs --runs 3
 */
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const dist = resolve(here, '..', 'dist');
const source = readFileSync(resolve(dist, 'slides/lerp-slerp/index.html'), 'utf8')
  .replace(/<script type="module"[^>]*><\/script>/g, '')
  .replace(/<link rel="modulepreload"[^>]*>/g, '');
const out = resolve(dist, 'offthread');
for (const variant of ['main', 'worker']) {
  mkdirSync(resolve(out, variant), { recursive: true });
  const script = `<script type="module" src="/offthread/${variant}.js"></script>`;
  writeFileSync(resolve(out, variant, 'index.html'), source.replace('</head>', `${script}</head>`));
}
for (const file of readdirSync(resolve(here, 'offthread')))
  copyFileSync(resolve(here, 'offthread', file), resolve(out, file));

const run = spawnSync(
  process.execPath,
  [
    resolve(here, 'lighthouse.mjs'),
    '--paths',
    'offthread/main/,offthread/worker/',
    ...process.argv.slice(2),
  ],
  { stdio: 'inherit' },
);
process.exitCode = run.status ?? 1;
