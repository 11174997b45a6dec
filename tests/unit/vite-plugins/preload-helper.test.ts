import { afterEach, describe, expect, it } from 'vitest';
import { preloadHelperSource } from '../../../vite-plugins/preload-helper';

interface FakeLink {
  href: string;
  rel: string;
  onload: (() => void) | null;
  onerror: (() => void) | null;
  remove(): void;
}

/** A document with just what the helper touches: links made and appended to the head. */
function fakeDocument(): { head: FakeLink[] } {
  const head: FakeLink[] = [];
  const document = {
    createElement: () => {
      const link: FakeLink = {
        href: '',
        rel: '',
        onload: null,
        onerror: null,
        remove: () => head.splice(head.indexOf(link), 1),
      };
      return link;
    },
    head: { append: (link: FakeLink) => head.push(link) },
  };
  Object.assign(globalThis, { document });
  return { head };
}

type Preload = (load: () => Promise<string>, deps?: string[]) => Promise<string>;

async function helper(base: string): Promise<Preload> {
  const source = preloadHelperSource(base);
  const module = (await import(`data:text/javascript,${encodeURIComponent(source)}`)) as {
    __vitePreload: Preload;
  };
  return module.__vitePreload;
}

afterEach(() => {
  Reflect.deleteProperty(globalThis, 'document');
});

describe('the preload helper', () => {
  it('waits for the chunk’s style sheets, not its scripts, and links each once', async () => {
    const { head } = fakeDocument();
    const preload = await helper('/site/');
    let loaded = false;
    const load = () => {
      loaded = true;
      return Promise.resolve('module');
    };
    const first = preload(load, ['assets/chart.js', 'assets/chart.css']);
    const second = preload(load, ['assets/chart.css']);
    expect(head.map((l) => [l.rel, l.href])).toEqual([
      ['modulepreload', '/site/assets/chart.js'],
      ['stylesheet', '/site/assets/chart.css'],
    ]);
    await Promise.resolve();
    expect(loaded).toBe(false);
    head[1]?.onload?.();
    await expect(first).resolves.toBe('module');
    await expect(second).resolves.toBe('module');
  });

  it('loads a chunk with no dependencies at once', async () => {
    fakeDocument();
    const preload = await helper('/');
    await expect(preload(() => Promise.resolve('alone'))).resolves.toBe('alone');
  });

  it('rejects when a style sheet fails, and tries it again next time', async () => {
    const { head } = fakeDocument();
    const preload = await helper('/');
    const failed = preload(() => Promise.resolve('x'), ['assets/a.css']);
    head[0]?.onerror?.();
    await expect(failed).rejects.toThrow('Unable to load /assets/a.css');
    expect(head).toHaveLength(0);
    const again = preload(() => Promise.resolve('y'), ['assets/a.css']);
    expect(head).toHaveLength(1);
    head[0]?.onload?.();
    await expect(again).resolves.toBe('y');
  });
});
