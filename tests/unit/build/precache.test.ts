import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { precacheList, serviceWorkerSource } from '../../../build/precache';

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
      resolve(import.meta.dirname, '../../../build/service-worker.js'),
      'utf8',
    );
    const source = serviceWorkerSource(template, ['index.html', 'assets/it\'s "odd".js'], 'abc123');
    expect(source).toContain('const VERSION = "abc123"');
    expect(source).toContain('["index.html","assets/it\'s \\"odd\\".js"]');
    expect(source).not.toContain('__FILES__');
    expect(() => new Function(source)).not.toThrow();
  });
});
