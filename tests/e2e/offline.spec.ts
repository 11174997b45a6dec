/**
 * After one visit the whole lesson works with no network: the built site (dist-test/) is served by
 * a small static server of this test's own, the service worker installs, then the server is shut
 * down and slides still open, draw and load their lazy chunks. A new deployment (a changed sw.js)
 * is offered by the bar, and taking it reloads into the new version.
 */
import { createServer, type Server } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { openWatched } from './console';

test.use({ serviceWorkers: 'allow' });

const ROOT = join(import.meta.dirname, '..', '..', 'dist-test');
const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2',
  '.json': 'application/json',
  '.obj': 'text/plain',
};

/** A static host for dist-test/; `release` changes what sw.js says its version is. */
async function serve(): Promise<{
  origin: string;
  server: Server;
  release: (name: string) => void;
}> {
  let release = '';
  const server = createServer((request, response) => {
    void (async () => {
      const path = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
      let file = normalize(join(ROOT, path));
      if (!file.startsWith(ROOT)) return void response.writeHead(403).end();
      try {
        if ((await stat(file)).isDirectory()) {
          if (!path.endsWith('/'))
            return void response.writeHead(301, { Location: `${path}/` }).end();
          file = join(file, 'index.html');
        }
        let body: Buffer | string = await readFile(file);
        if (path === '/sw.js' && release) {
          body = body
            .toString()
            .replace(/const VERSION = "([^"]+)"/, `const VERSION = "$1-${release}"`);
        }
        response.writeHead(200, {
          'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
        });
        response.end(body);
      } catch {
        response.writeHead(404).end();
      }
    })();
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const address = server.address();
  const port = typeof address === 'object' && address ? address.port : 0;
  return { origin: `http://127.0.0.1:${port}`, server, release: (name) => (release = name) };
}

async function controlled(page: Page): Promise<void> {
  await page.evaluate(() => navigator.serviceWorker.ready);
  await expect
    .poll(() => page.evaluate(() => navigator.serviceWorker.controller !== null))
    .toBe(true);
}

test('after one visit every slide opens with the server gone', async ({ page }) => {
  const host = await serve();
  const problems = await openWatched(page, `${host.origin}/`);
  await controlled(page);
  host.server.closeAllConnections();
  await new Promise((resolve) => host.server.close(resolve));

  await page.goto(`${host.origin}/slides/gimbal-lock/?lang=en`);
  await expect(page.locator('h1 [data-lang="en"]')).toBeVisible();
  await expect(page.locator('.stage-canvas')).toBeVisible();
  await expect(page.locator('.slide-text [data-lang="en"] .katex').first()).toBeVisible();
  // Its scripts, style sheets and fonts came by the worker's static route, straight from the cache,
  // with no fetch event (Chromium 123+ reports where each came from).
  const sources = await page.evaluate(() =>
    performance
      .getEntriesByType('resource')
      .filter((entry) => new URL(entry.name).pathname.startsWith('/assets/'))
      .map((entry) => (entry as { workerFinalSourceType?: string }).workerFinalSourceType),
  );
  expect(sources.length).toBeGreaterThan(3);
  expect(new Set(sources)).toEqual(new Set(['cache']));
  // uPlot is a lazy chunk: it too was kept.
  await page.goto(`${host.origin}/slides/matrix-representation/`);
  await expect(page.locator('.demo-wide canvas, .plot canvas').first()).toBeVisible();
  // A page asked for with no query comes by a route too (one with a query comes through 'fetch').
  const navigationSource = () =>
    (performance.getEntriesByType('navigation')[0] as { workerFinalSourceType?: string })
      .workerFinalSourceType;
  expect(await page.evaluate(navigationSource)).toBe('cache');
  await page.goto(`${host.origin}/playground`);
  await expect(page.locator('.stage-canvas')).toBeVisible();
  expect(problems).toEqual([]);
});

test('a new deployment is offered, and taking it reloads into it', async ({ page }) => {
  const host = await serve();
  try {
    await page.goto(`${host.origin}/slides/rotations/`);
    await controlled(page);
    await expect(page.locator('.update-bar')).toHaveCount(0);
    const cacheBefore = await page.evaluate(() => caches.keys());

    host.release('next');
    await page.evaluate(() => navigator.serviceWorker.ready.then((r) => r.update()));
    const bar = page.locator('.update-bar');
    await expect(bar).toBeVisible();
    await expect(bar).toContainText('versão nova');
    await Promise.all([
      page.waitForEvent('load'),
      bar.getByRole('button', { name: 'Recarregar' }).click(),
    ]);
    await expect(page.locator('.stage-canvas')).toBeVisible();
    await expect(page.locator('.update-bar')).toHaveCount(0);
    const cacheAfter = await page.evaluate(() => caches.keys());
    expect(cacheAfter).toHaveLength(1);
    expect(cacheAfter[0]).toMatch(/-next$/);
    expect(cacheAfter).not.toEqual(cacheBefore);
  } finally {
    host.server.closeAllConnections();
    host.server.close();
  }
});
