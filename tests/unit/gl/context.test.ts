import { afterEach, describe, expect, it, vi } from 'vitest';

/** A page's window, enough for the listeners src/gl/context.ts adds when it loads. */
function fakeWindow(): EventTarget {
  const target = new EventTarget();
  vi.stubGlobal('window', target);
  return target;
}

function transition(type: 'pagehide' | 'pageshow', persisted: boolean): Event {
  const event = new Event(type);
  Object.defineProperty(event, 'persisted', { value: persisted });
  return event;
}

/** A context that counts the losses asked of it. */
function fakeContext(lost = false) {
  const loseContext = vi.fn();
  const gl = {
    isContextLost: () => lost,
    getExtension: (name: string) => (name === 'WEBGL_lose_context' ? { loseContext } : null),
  } as unknown as WebGL2RenderingContext;
  return { gl, loseContext };
}

describe('giving a context back', () => {
  afterEach(() => {
    vi.unstubAllGlobals();
    vi.resetModules();
  });

  it('asks for the loss while the page lives, and leaves it to the browser on unload', async () => {
    const page = fakeWindow();
    const { releaseContext } = await import('../../../src/gl/context');
    const live = fakeContext();
    releaseContext(live.gl);
    expect(live.loseContext).toHaveBeenCalledTimes(1);

    // Into the back/forward cache: the page may come back, so its contexts are given back now.
    page.dispatchEvent(transition('pagehide', true));
    const cached = fakeContext();
    releaseContext(cached.gl);
    expect(cached.loseContext).toHaveBeenCalledTimes(1);

    // A navigation away: the browser frees them with the document.
    page.dispatchEvent(transition('pagehide', false));
    const leaving = fakeContext();
    releaseContext(leaving.gl);
    expect(leaving.loseContext).not.toHaveBeenCalled();

    page.dispatchEvent(transition('pageshow', false));
    const back = fakeContext();
    releaseContext(back.gl);
    expect(back.loseContext).toHaveBeenCalledTimes(1);

    const alreadyLost = fakeContext(true);
    releaseContext(alreadyLost.gl);
    expect(alreadyLost.loseContext).not.toHaveBeenCalled();
  });

  it('knows it is unloading before a demo’s own pagehide handler runs', async () => {
    const page = fakeWindow();
    const { releaseContext } = await import('../../../src/gl/context');
    const { gl, loseContext } = fakeContext();
    page.addEventListener('pagehide', () => releaseContext(gl));
    page.dispatchEvent(transition('pagehide', false));
    expect(loseContext).not.toHaveBeenCalled();
  });
});
