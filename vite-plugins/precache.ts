/**
 * Writes the service worker into the build (`sw.js` at the site's root), with the list of every
 * file a visit may need, so the lesson works offline after one visit (`vite-plugins/service-worker.js`
 * says how). Source maps, the test harness and the service worker itself are left out. The version
 * is a hash of all the listed files' contents: any change in the build makes a new version, which
 * the open pages offer to load.
 */
import { createHash } from 'node:crypto';
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import type { Plugin, ResolvedConfig } from 'vite';

const TEMPLATE = resolve(import.meta.dirname, 'service-worker.js');

/** The files of the built site, relative to its root, in a stable order. */
export function precacheList(outDir: string): string[] {
  const walk = (dir: string): string[] =>
    readdirSync(dir).flatMap((name) => {
      const path = join(dir, name);
      return statSync(path).isDirectory()
        ? walk(path)
        : [relative(outDir, path).split('\\').join('/')];
    });
  return walk(outDir)
    .filter(
      (file) =>
        !file.endsWith('.map') &&
        file !== 'sw.js' &&
        !file.startsWith('tests/') &&
        !file.startsWith('assets/harness/'),
    )
    .sort();
}

/** The service worker's source for these files: the template with the list and version filled in. */
export function serviceWorkerSource(
  template: string,
  files: readonly string[],
  version: string,
): string {
  return template
    .replace("'__VERSION__'", JSON.stringify(version))
    .replace("JSON.parse('__FILES__')", JSON.stringify(files));
}

export function precacheServiceWorker(): Plugin {
  let config: ResolvedConfig;
  return {
    name: 'precache-service-worker',
    apply: 'build',
    configResolved(resolved) {
      config = resolved;
    },
    closeBundle() {
      const outDir = resolve(config.root, config.build.outDir);
      const files = precacheList(outDir);
      const hash = createHash('sha256');
      for (const file of files) hash.update(file).update(readFileSync(join(outDir, file)));
      const version = hash.digest('hex').slice(0, 16);
      writeFileSync(
        join(outDir, 'sw.js'),
        serviceWorkerSource(readFileSync(TEMPLATE, 'utf8'), files, version),
      );
    },
  };
}
