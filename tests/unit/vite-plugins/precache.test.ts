import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { precacheList, serviceWorkerSource } from '../../../vite-plugins/precache';

describe('the service worker of the build', () => {
  it('precaches every file of the site but maps, the harness and itself', () => {
    const dir = mkdtempSync(join(tmpdir(), 'precache-'));
    for (const file of [
      'index.html',
      'sw.js',
      'boot.js',
      'assets/a-1.js',
      'assets/a-1.js.map',
      'assets/harness/gl-2.js',
      'slides/x/index.html',
      'tests/e2e/harness/gl.html',
    ]) {
      mkdirSync(join(dir, file, '..'), { recursive: true });
      writeFileSync(join(dir, file), file);
    }
    expect(precacheList(dir)).toEqual([
      'assets/a-1.js',
      'boot.js',
      'index.html',
      'slides/x/index.html',
    ]);
  });

  it('fills the template with the list and the version, as valid JavaScript', () => {
    const template = readFileSync(
      resolve(import.meta.dirname, '../../../vite-plugins/service-worker.js'),
      'utf8',
    );
    const source = serviceWorkerSource(template, ['index.html', 'assets/it\'s "odd".js'], 'abc123');
    expect(source).toContain('const VERSION = "abc123"');
    expect(source).toContain('["index.html","assets/it\'s \\"odd\\".js"]');
    expect(source).not.toContain('__FILES__');
    expect(() => new Function(source)).not.toThrow();
  });
});

describe('the service worker’s install', () => {
  const template = readFileSync(
    resolve(import.meta.dirname, '../../../vite-plugins/service-worker.js'),
    'utf8',
  );

  /** Runs the worker's source against a fake worker scope; returns its handlers and cache. */
  function load(files: string[], statusOf: (url: string) => number = () => 200) {
    const handlers = new Map<string, (event: unknown) => void>();
    const cache = new Map<string, Response>();
    /** The cache mode of each request the install made. */
    const asked: (RequestCache | undefined)[] = [];
    const scope = {
      registration: { scope: 'https://host.example/lesson/' },
      location: { origin: 'https://host.example' },
      addEventListener: (type: string, handler: (event: unknown) => void) =>
        handlers.set(type, handler),
    };
    const caches = {
      open: async () => ({
        put: async (url: string, response: Response) => void cache.set(url, response),
      }),
    };
    const fetch = async (url: string, init?: RequestInit) => {
      asked.push(init?.cache);
      return new Response(`body of ${url}`, {
        status: statusOf(url),
        headers: { 'Content-Type': 'text/javascript', Vary: 'Origin' },
      });
    };
    const source = serviceWorkerSource(template, files, 'v1');
    new Function('self', 'caches', 'fetch', source)(scope, caches, fetch);
    /** Dispatches 'install' and resolves when its waitUntil does; `addRoutes` as given. */
    const install = async (addRoutes?: (rules: unknown) => Promise<void>) => {
      let done: Promise<unknown> = Promise.resolve();
      handlers.get('install')?.({ waitUntil: (p: Promise<unknown>) => (done = p), addRoutes });
      await done;
    };
    return { cache, install, asked };
  }

  it('keeps every file without its Vary header, so a module script’s request finds it', async () => {
    const { cache, install, asked } = load(['assets/a-1.js', 'slides/x/index.html']);
    await install();
    // Revalidated with the server: a page's HTML has no hash, and a stale copy would point to the
    // previous version's files.
    expect(asked).toEqual(['no-cache', 'no-cache']);
    expect([...cache.keys()]).toEqual([
      'https://host.example/lesson/assets/a-1.js',
      'https://host.example/lesson/slides/x/',
    ]);
    const kept = cache.get('https://host.example/lesson/assets/a-1.js') as Response;
    expect(kept.headers.get('Vary')).toBeNull();
    expect(kept.headers.get('Content-Type')).toBe('text/javascript');
    expect(await kept.text()).toBe('body of https://host.example/lesson/assets/a-1.js');
  });

  it('fails when a file is missing, so a half-filled version never takes over', async () => {
    const { install } = load(['assets/a-1.js', 'assets/b-2.js'], (url) =>
      url.endsWith('b-2.js') ? 404 : 200,
    );
    await expect(install()).rejects.toThrow('b-2.js: 404');
  });

  it('routes what needs no rewriting to its own cache, and installs where routes are refused or absent', async () => {
    const routes: unknown[] = [];
    await load(['assets/a-1.js']).install(async (rules) => void routes.push(rules));
    const cache = { cacheName: 'lesson-v1' };
    expect(routes).toEqual([
      [
        { condition: { urlPattern: { pathname: '/lesson/assets/*' } }, source: cache },
        { condition: { urlPattern: { pathname: '/lesson/boot.js' } }, source: cache },
        {
          condition: { requestMode: 'navigate', urlPattern: { pathname: '/lesson/', search: '' } },
          source: cache,
        },
        {
          condition: {
            requestMode: 'navigate',
            urlPattern: { pathname: '/lesson/*/', search: '' },
          },
          source: cache,
        },
      ],
    ]);
    await expect(load(['assets/a-1.js']).install()).resolves.toBeUndefined();
    await expect(
      load(['assets/a-1.js']).install(() => Promise.reject(new TypeError('no cacheName'))),
    ).resolves.toBeUndefined();
    await expect(
      load(['assets/a-1.js']).install(() => {
        throw new TypeError('not in install');
      }),
    ).resolves.toBeUndefined();
  });
});
