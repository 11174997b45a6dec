/**
 * The student's shader in a link: deflate-raw (CompressionStream) then base64url, so a link stays
 * short and survives being pasted anywhere. Decoding refuses anything that is not base64url, does
 * not inflate, inflates past the size limit (a "zip bomb" stops early) or is not UTF-8 text.
 */
import { MAX_LINK_CHARS, MAX_SOURCE_BYTES } from './limits';

export { MAX_LINK_CHARS };

export type DecodedSource =
  | { readonly ok: true; readonly source: string }
  | { readonly ok: false; readonly reason: 'format' | 'corrupt' | 'size' };

function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (const byte of bytes) binary += String.fromCharCode(byte);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array<ArrayBuffer> | null {
  if (!/^[A-Za-z0-9_-]*$/.test(text) || text.length % 4 === 1) return null;
  try {
    const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
    return Uint8Array.from(binary, (c) => c.charCodeAt(0));
  } catch {
    return null;
  }
}

async function readAll(
  stream: ReadableStream<Uint8Array>,
  limit: number,
): Promise<Uint8Array | 'size'> {
  const reader = stream.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > limit) {
      await reader.cancel();
      return 'size';
    }
    chunks.push(value);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const chunk of chunks) {
    out.set(chunk, at);
    at += chunk.length;
  }
  return out;
}

/** The source compressed and written in base64url (no padding). */
export async function encodeSource(source: string): Promise<string> {
  const input = new Blob([source]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  const bytes = await readAll(input, Infinity);
  return toBase64Url(bytes as Uint8Array);
}

/** The source a link carries, or why it cannot be read. Never throws. */
export async function decodeSource(text: string): Promise<DecodedSource> {
  if (text.length > MAX_LINK_CHARS) return { ok: false, reason: 'size' };
  const bytes = fromBase64Url(text);
  if (!bytes || bytes.length === 0) return { ok: false, reason: 'format' };
  try {
    const output = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate-raw'));
    const inflated = await readAll(output, MAX_SOURCE_BYTES);
    if (inflated === 'size') return { ok: false, reason: 'size' };
    const source = new TextDecoder('utf-8', { fatal: true }).decode(inflated);
    return { ok: true, source };
  } catch {
    return { ok: false, reason: 'corrupt' };
  }
}
