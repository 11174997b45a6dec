/**
 * Malformed query strings for the reliability drills: a page's real URL keys (its schema, read
 * from the test build's `window.urlStateTest`) with garbage values, garbage keys, repeated keys,
 * wrong separators and broken percent escapes. Deterministic: the same seed gives the same list.
 * The strings are raw (not re-encoded), so a broken escape reaches the page as it was written.
 */
import { seededRandom } from '../../src/math/random';

/** The page's fields: key → field type ('angle', 'quaternion', 'choice', 'text', …). */
export type SchemaKeys = Readonly<Record<string, string>>;

const XSS = '<img src=x onerror=alert(1)>';
const LONG = 'a1,'.repeat(3414); // about 10 KB

/** Values no field accepts (a page's own free 'text' field aside): each makes a notice. */
const SURELY_BAD = ['NaN', '1e999', '-Infinity', XSS, '%E0%A4%A', '\u{1F600}', 'undefined'];

const VALUES = [
  ...SURELY_BAD,
  '',
  ' ',
  '+',
  '-',
  '--1',
  '-0',
  '0x1F',
  '1e308',
  '-1e308',
  '1e-400',
  '9'.repeat(400),
  '12,5',
  '1.5.5',
  'π',
  '１２',
  '١٢',
  'ñ',
  '%',
  '%zz',
  '%C3%28',
  '%00',
  '%2C%2C',
  'null',
  'true',
  'maybe',
  '[1,2,3]',
  '{"a":1}',
  '1,2',
  '1,',
  ',,,',
  '0,0,0,0',
  '1,2,3,4,5',
  '1;2;3;4',
  '1 2 3',
  '1|2|3',
  'NaN,0,0,1',
  '1e999,0,0,1',
  '90rad',
  '1e3deg',
  '°',
  'XYZW',
  'QQQ',
  LONG,
  XSS.repeat(3),
];

const GARBAGE_KEYS = ['zzz', '', '%', '%zz', XSS, '__proto__', 'constructor', 'ü', 'a'.repeat(300)];
const RESERVED = ['lang', 'units', 'embed'];
const SEPARATORS = ['&', '&', '&', '&', '&&', ';', '&amp;', '?'];

function hash(text: string): number {
  let h = 2166136261;
  for (const char of text) h = Math.imul(h ^ char.codePointAt(0)!, 16777619);
  return h >>> 0;
}

/**
 * `count` query strings (with the leading `?`) for a page, each with at least one part that the
 * page must report: a garbage key or a value no field takes.
 */
export function malformedQueries(slug: string, keys: SchemaKeys, count: number): string[] {
  const random = seededRandom(hash(slug));
  const pick = <T>(list: readonly T[]): T => list[Math.floor(random() * list.length)]!;
  const names = Object.keys(keys);
  const strict = names.filter((key) => keys[key] !== 'text');
  const queries: string[] = [];
  for (let i = 0; i < count; i++) {
    const parts: string[] = [];
    // One very long value at most: a request line past 16 KB is refused by the server (431).
    let long = false;
    const value = () => {
      const picked = pick(VALUES);
      if (picked.length < 1000) return picked;
      if (long) return '1e999';
      long = true;
      return picked;
    };
    const length = 1 + Math.floor(random() * 6);
    for (let j = 0; j < length; j++) {
      const roll = random();
      const key =
        roll < 0.75 && names.length > 0
          ? pick(names)
          : roll < 0.9
            ? pick(GARBAGE_KEYS)
            : pick(RESERVED);
      const text = value();
      // Some parts have no '=' at all, or two.
      const shape = random();
      parts.push(shape < 0.08 ? key : shape < 0.14 ? `${key}==${text}` : `${key}=${text}`);
      // A repeated key: the same key again, later, with another value.
      if (random() < 0.15) parts.push(`${key}=${value()}`);
    }
    let query = '?';
    parts.forEach((part, index) => {
      query += (index === 0 ? '' : pick(SEPARATORS)) + part;
    });
    // The part that must be reported, last (the last occurrence of a key is the one read).
    const sure =
      strict.length > 0 && random() < 0.7
        ? `${pick(strict)}=${pick(SURELY_BAD)}`
        : `${pick(GARBAGE_KEYS.filter((k) => k !== ''))}=${value()}`;
    queries.push(`${query}&${sure}`);
  }
  return queries;
}
