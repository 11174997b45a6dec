import { describe, expect, it } from 'vitest';
import { MAX_SOURCE_BYTES } from '../../../../src/slides/exercise/glsl-check';
import { decodeSource, encodeSource, MAX_LINK_CHARS } from '../../../../src/slides/exercise/share';
import { solutionSource, starterSource } from '../../../../src/slides/exercise/sources';

describe('the shader in a link', () => {
  it('round-trips through deflate-raw and base64url, shorter than the source', async () => {
    for (const source of [starterSource('pt'), solutionSource('en'), 'é ✓ 𝐪', '']) {
      const encoded = await encodeSource(source);
      expect(encoded).toMatch(/^[A-Za-z0-9_-]*$/);
      if (source.length > 100) expect(encoded.length).toBeLessThan(source.length);
      expect(await decodeSource(encoded)).toEqual({ ok: true, source });
    }
  });

  it('refuses text that is not base64url, bytes that do not inflate, and cut links', async () => {
    expect(await decodeSource('abc$def')).toEqual({ ok: false, reason: 'format' });
    expect(await decodeSource('')).toEqual({ ok: false, reason: 'format' });
    expect(await decodeSource('x')).toEqual({ ok: false, reason: 'format' });
    expect(await decodeSource('_____________w')).toMatchObject({ ok: false });
    const encoded = await encodeSource(solutionSource('pt'));
    expect(await decodeSource(encoded.slice(0, encoded.length / 2))).toMatchObject({ ok: false });
  });

  it('stops inflating past the size limit (a zip bomb) and refuses overlong links', async () => {
    const bomb = await encodeSource('a'.repeat(MAX_SOURCE_BYTES * 50));
    expect(bomb.length).toBeLessThan(MAX_LINK_CHARS);
    expect(await decodeSource(bomb)).toEqual({ ok: false, reason: 'size' });
    expect(await decodeSource('A'.repeat(MAX_LINK_CHARS + 1))).toEqual({
      ok: false,
      reason: 'size',
    });
  });
});
