import fc from 'fast-check';
import { describe, expect, expectTypeOf, it } from 'vitest';
import { EULER_SEQUENCES } from '../../../../src/math';
import {
  angle,
  boolean,
  choice,
  defineState,
  direction,
  integer,
  mergeSearch,
  number,
  quaternion,
  RESERVED_KEYS,
  subset,
  vector3,
} from '../../../../src/ui/demo/url-state';
import type { Notice, Values } from '../../../../src/ui/demo/url-state';
import { readUrl, writeUrl } from '../../../../src/ui/demo/url-state-dom';

const RUNS = { numRuns: 1000 };

const state = defineState({
  alpha: angle({ default: 0, min: -Math.PI, max: Math.PI }),
  spin: angle({ default: Math.PI / 2 }),
  t: number({ min: 0, max: 1, default: 0.5 }),
  speed: number({ min: -10, max: 10, default: 1, step: 0.01 }),
  count: integer({ min: 1, max: 12, default: 3 }),
  grid: boolean({ default: true }),
  seq: choice(EULER_SEQUENCES, 'ZYX'),
  q: quaternion({ default: [0, 0, 0, 1] }),
  axis: vector3({ default: [0, 0, 1], min: -1, max: 1 }),
  offset: vector3({ default: [0, 0, 0] }),
});
type S = typeof state.schema;

const kinds = (notices: Notice[]) => notices.map((n) => `${n.key}:${n.kind}`);

describe('types', () => {
  it('infers the values from the schema', () => {
    const { values } = state.parse('');
    expectTypeOf(values.alpha).toEqualTypeOf<number>();
    expectTypeOf(values.grid).toEqualTypeOf<boolean>();
    expectTypeOf(values.seq).toEqualTypeOf<(typeof EULER_SEQUENCES)[number]>();
    expectTypeOf(values.q).toEqualTypeOf<readonly [number, number, number, number]>();
    expectTypeOf(values.axis).toEqualTypeOf<readonly [number, number, number]>();
  });
});

describe('parse', () => {
  it('reads the typographic minus the lesson prints (−45), in numbers and lists', () => {
    const { values, notices } = state.parse('?speed=%E2%88%922.5&axis=%E2%88%921,0,0');
    expect(values.speed).toBe(-2.5);
    expect(values.axis).toEqual([-1, 0, 0]);
    expect(notices).toEqual([]);
  });

  it('writes a long default in a notice with 6 significant digits', () => {
    const long = defineState({ x: number({ min: 0, max: 1, default: Math.SQRT1_2 }) });
    const [notice] = long.parse('?x=abc').notices;
    expect(notice?.message.en).toContain('Using the default (0.707107).');
  });

  it('gives the defaults for an empty query, with or without ?', () => {
    for (const search of ['', '?', '?&&', '#hash']) {
      const { values, notices } = state.parse(search);
      expect(values).toEqual(state.defaults);
      expect(notices).toEqual([]);
    }
  });

  it('reads every field type', () => {
    const { values, notices } = state.parse(
      '?alpha=90&spin=-45.5&t=0.25&speed=-2.5&count=7&grid=0&seq=xyz&q=0,0,1,0&axis=1,0,0&offset=1e3,-2,.5',
    );
    expect(notices).toEqual([]);
    expect(values.alpha).toBeCloseTo(Math.PI / 2, 15);
    expect(values.spin).toBeCloseTo((-45.5 * Math.PI) / 180, 15);
    expect(values).toMatchObject({
      t: 0.25,
      speed: -2.5,
      count: 7,
      grid: false,
      seq: 'xyz',
      q: [0, 0, 1, 0],
      axis: [1, 0, 0],
      offset: [1000, -2, 0.5],
    });
  });

  it('reads booleans as 1/0/true/false in any case', () => {
    for (const [raw, value] of [
      ['1', true],
      ['true', true],
      ['TRUE', true],
      ['0', false],
      ['False', false],
    ] as const) {
      expect(state.parse(`grid=${raw}`).values.grid).toBe(value);
    }
    const { values, notices } = state.parse('grid=yes');
    expect(values.grid).toBe(true);
    expect(kinds(notices)).toEqual(['grid:invalid']);
  });

  it('reads angle suffixes: deg, ° and rad', () => {
    expect(state.parse('alpha=90deg').values.alpha).toBeCloseTo(Math.PI / 2, 15);
    expect(state.parse('alpha=90%C2%B0').values.alpha).toBeCloseTo(Math.PI / 2, 15);
    expect(state.parse('alpha=1.5rad').values.alpha).toBe(1.5);
  });

  it('accepts ±180° exactly, without a notice', () => {
    for (const raw of ['180', '-180']) {
      const { values, notices } = state.parse(`alpha=${raw}`);
      expect(Math.abs(values.alpha)).toBe(Math.PI);
      expect(notices).toEqual([]);
    }
  });

  it('clamps out-of-range values and says so', () => {
    const { values, notices } = state.parse('alpha=200&t=-3&count=99&axis=2,-5,0.5');
    expect(values.alpha).toBe(Math.PI);
    expect(values.t).toBe(0);
    expect(values.count).toBe(12);
    expect(values.axis).toEqual([1, -1, 0.5]);
    expect(kinds(notices)).toEqual(['alpha:clamped', 't:clamped', 'count:clamped', 'axis:clamped']);
    const alpha = notices[0]!;
    expect(alpha.raw).toBe('200');
    expect(alpha.message.pt).toBe(
      'O valor "200" do parâmetro "alpha" está fora do intervalo (entre -180° e 180°) e foi ajustado para 180°.',
    );
    expect(alpha.message.en).toBe(
      'The value "200" of parameter "alpha" is out of range (between -180° and 180°) and was clamped to 180°.',
    );
  });

  it.each([
    'NaN',
    'Infinity',
    '-Infinity',
    '1e999',
    '',
    ' ',
    'abc',
    '0x10',
    '1,5',
    '1.2.3',
    '--1',
    '1e',
  ])('rejects %j for a number, keeping the default', (raw) => {
    const { values, notices } = state.parse(
      `t=${encodeURIComponent(raw)}&count=${encodeURIComponent(raw)}`,
    );
    expect(values.t).toBe(0.5);
    expect(values.count).toBe(3);
    expect(kinds(notices)).toEqual(['t:invalid', 'count:invalid']);
    expect(notices[0]!.raw).toBe(raw);
  });

  it('explains an invalid value in both languages', () => {
    const [notice] = state.parse('t=abc').notices;
    expect(notice!.message.pt).toBe(
      'O valor "abc" do parâmetro "t" não é válido: esperava um número entre 0 e 1. Usei o valor padrão (0.5).',
    );
    expect(notice!.message.en).toBe(
      'The value "abc" of parameter "t" is not valid: expected a number between 0 and 1. Using the default (0.5).',
    );
    expect(state.parse('t=').notices[0]!.message.pt).toMatch(/^O parâmetro "t" está vazio/);
    expect(state.parse('t=0,5').notices[0]!.message.pt).toContain(
      'Use ponto como separador decimal',
    );
    expect(state.parse('seq=XYZX').notices[0]!.message.en).toContain('one of: XYZ, XZY');
    expect(state.parse('seq=Zyx').notices[0]!.message.en).toContain('did you mean ZYX or zyx?');
  });

  it('rejects non-integers for an integer field', () => {
    expect(state.parse('count=2.5').values.count).toBe(3);
    expect(state.parse('count=2.0').values.count).toBe(2);
    expect(state.parse('count=1e1').values.count).toBe(10);
  });

  it('matches choices exactly', () => {
    expect(state.parse('seq=XYZ').values.seq).toBe('XYZ');
    expect(state.parse('seq=xyz').values.seq).toBe('xyz');
    const { values, notices } = state.parse('seq=XQZ');
    expect(values.seq).toBe('ZYX');
    expect(kinds(notices)).toEqual(['seq:invalid']);
  });

  it('normalizes quaternions, saying so unless |q| was already 1', () => {
    const { values, notices } = state.parse('q=1,1,1,1');
    expect(values.q).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(kinds(notices)).toEqual(['q:normalized']);
    expect(notices[0]!.message.pt).toBe(
      'O quatérnio "1,1,1,1" do parâmetro "q" não tinha norma 1 (tinha 2) e foi normalizado.',
    );
    const rounded = state.parse('q=0.7071068,0,0,0.7071068');
    expect(rounded.notices).toEqual([]);
    expect(Math.hypot(...rounded.values.q)).toBeCloseTo(1, 15);
    expect(state.parse('q=0,0,0,-2').values.q).toEqual([0, 0, 0, -1]);
    expect(state.parse('q=1e-320,0,0,0').values.q).toEqual([1, 0, 0, 0]);
  });

  it('rejects the zero quaternion and malformed ones', () => {
    for (const raw of [
      '0,0,0,0',
      '-0,0,0,0',
      '1,0,0',
      '1,0,0,0,0',
      '1,0,0,NaN',
      '1,0,0,1e999',
      '1;0;0;0',
    ]) {
      const { values, notices } = state.parse(`q=${raw}`);
      expect(values.q).toEqual([0, 0, 0, 1]);
      expect(kinds(notices)).toEqual(['q:invalid']);
    }
    expect(state.parse('q=0,0,0,0').notices[0]!.message.en).toContain(
      'The zero quaternion is not a rotation.',
    );
  });

  it('reports unknown keys, once each, and ignores the reserved ones silently', () => {
    const { values, notices } = state.parse('?foo=1&lang=en&embed=1&units=rad&foo=2&t=0.1&Alpha=3');
    expect(values.t).toBe(0.1);
    expect(kinds(notices)).toEqual(['foo:unknown', 'Alpha:unknown']);
    expect(notices[0]).toEqual({
      key: 'foo',
      kind: 'unknown',
      raw: '2',
      message: {
        pt: 'O parâmetro "foo" não é conhecido e foi ignorado.',
        en: 'The parameter "foo" is not known and was ignored.',
      },
    });
  });

  it('reports a site-wide key with a value the site does not know, as for any other key', () => {
    const { values, notices } = state.parse('?lang=xx&units=grad&embed=yes&t=0.1');
    expect(values.t).toBe(0.1);
    expect(kinds(notices)).toEqual(['lang:invalid', 'units:invalid', 'embed:invalid']);
    expect(notices[0]!.message).toEqual({
      pt: 'O valor "xx" do parâmetro "lang" não é válido: esperava pt (português) ou en (inglês). A página o ignora.',
      en: 'The value "xx" of parameter "lang" is not valid: expected pt (Portuguese) or en (English). The page ignores it.',
    });
    expect(kinds(state.parse('lang=&units=rad&lang=pt&embed=0').notices)).toEqual([]);
    expect(notices[1]!.message.en).toContain('expected deg (degrees) or rad (radians)');
  });

  it('keeps an angle without bounds within 1000 turns, and says so beyond', () => {
    const { values, notices } = state.parse('spin=1e308');
    expect(values.spin).toBe(2000 * Math.PI);
    expect(kinds(notices)).toEqual(['spin:clamped']);
    expect(notices[0]!.message.en).toContain('between -360000° and 360000°');
    // A huge number in a message is written as the site writes it, not as "1e+308".
    const quaternion = state.parse('q=1e308,0,0,1').notices[0]!.message;
    expect(quaternion.en).toContain('(it had 1·10³⁰⁸)');
  });

  it('does not mistake Object.prototype names for fields', () => {
    const { values, notices } = state.parse(
      'constructor=1&__proto__=2&toString=3&hasOwnProperty=4',
    );
    expect(values).toEqual(state.defaults);
    expect(notices.map((n) => n.kind)).toEqual(['unknown', 'unknown', 'unknown', 'unknown']);
  });

  it('lets the last of repeated keys win', () => {
    expect(state.parse('t=0.1&t=0.2').values.t).toBe(0.2);
    const { values, notices } = state.parse('t=0.1&t=oops');
    expect(values.t).toBe(0.5);
    expect(kinds(notices)).toEqual(['t:invalid']);
    expect(state.parse('t=oops&t=0.3').notices).toEqual([]);
  });

  it('reads -0 as 0 and + as a space', () => {
    expect(Object.is(state.parse('t=-0').values.t, 0)).toBe(true);
    expect(state.parse('speed=+2').values.speed).toBe(2);
    expect(state.parse('speed=%2B2').values.speed).toBe(2);
  });
});

describe('serialize', () => {
  it('writes nothing for the defaults, and only the keys that differ, in schema order', () => {
    expect(state.serialize(state.defaults)).toBe('');
    expect(state.serialize({})).toBe('');
    expect(state.serialize({ ...state.defaults, seq: 'xyz', alpha: Math.PI / 6 })).toBe(
      'alpha=30&seq=xyz',
    );
  });

  it('writes canonical, short forms', () => {
    expect(
      state.serialize({
        alpha: 1,
        t: 0.1 + 0.2,
        speed: 0.1 + 0.2,
        count: 5,
        grid: false,
        q: [0, 0, Math.SQRT1_2, Math.SQRT1_2],
        axis: [-0, 1, 0],
      }),
    ).toBe(
      'alpha=57.2958&t=0.30000000000000004&speed=0.3&count=5&grid=0&q=0,0,0.707107,0.707107&axis=0,1,0',
    );
  });

  it('writes invalid values as the default (so never NaN)', () => {
    expect(
      state.serialize({
        alpha: NaN,
        t: Infinity,
        count: 2.5,
        q: [0, 0, 0, 0],
        axis: [NaN, 0, 0],
        seq: 'nope' as 'XYZ',
      }),
    ).toBe('');
  });

  it('normalizes a quaternion before writing it', () => {
    expect(state.serialize({ q: [0, 0, 0, 2] })).toBe('');
    expect(state.serialize({ q: [0, 0, 2, 0] })).toBe('q=0,0,1,0');
  });
});

/* Arbitrary values within the schema's ranges. */
const scalar = (min: number, max: number) => fc.double({ min, max, noNaN: true });
const unitQuat = fc
  .tuple(scalar(-1, 1), scalar(-1, 1), scalar(-1, 1), scalar(-1, 1))
  .filter((q) => Math.hypot(...q) > 1e-3)
  .map((q) => {
    const n = Math.hypot(...q);
    return q.map((c) => c / n) as unknown as readonly [number, number, number, number];
  });
const vec = (limit: number) =>
  fc.tuple(scalar(-limit, limit), scalar(-limit, limit), scalar(-limit, limit));
const valuesArb: fc.Arbitrary<Values<S>> = fc.record({
  alpha: scalar(-Math.PI, Math.PI),
  spin: scalar(-6000, 6000), // within 1000 turns (2000π), the bound of an unbounded angle
  t: scalar(0, 1),
  speed: scalar(-10, 10),
  count: fc.integer({ min: 1, max: 12 }),
  grid: fc.boolean(),
  seq: fc.constantFrom(...EULER_SEQUENCES),
  q: unitQuat,
  axis: vec(1),
  offset: vec(1e6),
});

describe('round trip', () => {
  it('parse(serialize(v)) gives v back (exactly where the URL form is exact) with no notices', () => {
    fc.assert(
      fc.property(valuesArb, (v) => {
        const { values, notices } = state.parse(state.serialize(v));
        expect(notices).toEqual([]);
        // Angles: 4 decimals of a degree.
        expect(Math.abs(values.alpha - v.alpha)).toBeLessThanOrEqual(
          0.00005 * (Math.PI / 180) + 1e-15,
        );
        expect(Math.abs(values.spin - v.spin)).toBeLessThanOrEqual(
          0.00005 * (Math.PI / 180) + 1e-12,
        );
        // Unstepped numbers and vectors: exact (but -0 reads as 0).
        expect(values.t).toBe(v.t + 0);
        expect(values.offset).toEqual(v.offset.map((c) => c + 0));
        expect(values.axis).toEqual(v.axis.map((c) => c + 0));
        // step 0.01: two decimals.
        expect(Math.abs(values.speed - v.speed)).toBeLessThanOrEqual(0.005 + 1e-12);
        expect(values.count).toBe(v.count);
        expect(values.grid).toBe(v.grid);
        expect(values.seq).toBe(v.seq);
        // Quaternions: 6 decimals, then normalized.
        values.q.forEach((c, i) => expect(Math.abs(c - v.q[i]!)).toBeLessThan(2e-6));
        expect(Math.hypot(...values.q)).toBeCloseTo(1, 14);
      }),
      RUNS,
    );
  });

  it('serialize(parse(s)) is a fixed point: the URL does not drift', () => {
    // Quaternions are left out: renormalizing 6-decimal components can move the last digit once.
    const { q, ...rest } = state.schema;
    expect(q.type).toBe('quaternion');
    const noQuat = defineState(rest);
    fc.assert(
      fc.property(valuesArb, ({ q: _ignored, ...v }) => {
        const once = noQuat.serialize(v);
        const twice = noQuat.serialize(noQuat.parse(once).values);
        expect(twice).toBe(once);
      }),
      RUNS,
    );
  });
});

describe('quaternion URL form', () => {
  it('settles after one rewrite (renormalizing can move the 6th decimal once)', () => {
    const q = defineState({ q: quaternion({ default: [0, 0, 0, 1] }) });
    fc.assert(
      fc.property(unitQuat, (value) => {
        const once = q.serialize({ q: value });
        const twice = q.serialize(q.parse(once).values);
        expect(q.serialize(q.parse(twice).values)).toBe(twice);
      }),
      RUNS,
    );
  });

  it('writes more decimals when asked, and reads them back to within them', () => {
    const q = defineState({ q: quaternion({ default: [0, 0, 0, 1], decimals: 9 }) });
    const value = [0.1234567891234, -0.2, 0.3, Math.sqrt(1 - 0.1234567891234 ** 2 - 0.13)] as const;
    expect(q.serialize({ q: value }).split(',')[0]).toBe('q=0.123456789');
    const back = q.parse(q.serialize({ q: value })).values.q;
    back.forEach((c, i) => expect(Math.abs(c - value[i]!)).toBeLessThan(1e-9));
  });
});

describe('direction', () => {
  const axis = defineState({ a: direction({ default: [0, 0, 2] }) });
  it('normalizes what it reads, and says so when the length was not 1', () => {
    expect(axis.parse('a=0,3,4').values.a).toEqual([0, 0.6, 0.8]);
    expect(axis.parse('a=0,3,4').notices.map((n) => n.kind)).toEqual(['normalized']);
    expect(axis.parse('a=0,0.6,0.8').notices).toEqual([]);
    expect(axis.parse('').values.a).toEqual([0, 0, 1]);
  });

  it('refuses the zero vector and garbage, keeping the default', () => {
    for (const raw of ['0,0,0', '1,2', 'x,y,z', '1e999,0,0']) {
      const { values, notices } = axis.parse(`a=${raw}`);
      expect(values.a).toEqual([0, 0, 1]);
      expect(notices.map((n) => n.kind)).toEqual(['invalid']);
    }
    expect(() => direction({ default: [0, 0, 0] })).toThrow(RangeError);
  });

  it('writes a direction that reads back the same', () => {
    const written = axis.serialize({ a: [0.6, 0, 0.8] });
    expect(written).toBe('a=0.6,0,0.8');
    expect(axis.parse(written).values.a).toEqual([0.6, 0, 0.8]);
  });
});

describe('never throws, never NaN', () => {
  const anyChar = fc.integer({ min: 0, max: 0xffff }).map((c) => String.fromCharCode(c));
  const nasty = fc.oneof(
    fc.string(),
    fc.string({ unit: anyChar }),
    fc.constantFrom(
      'NaN',
      'Infinity',
      '-Infinity',
      '1e999',
      '-1e999',
      '',
      '%',
      '%zz',
      '%E0%A4%A',
      '0,0,0,0',
      '1,1,1,1',
      '-0',
      '1e-400',
      '180',
      'rad',
      '°',
    ),
    fc.double().map(String),
    fc.array(fc.double().map(String), { minLength: 1, maxLength: 5 }).map((a) => a.join(',')),
  );
  const key = fc.oneof(
    fc.constantFrom(...Object.keys(state.schema), ...RESERVED_KEYS, '__proto__', 'constructor', ''),
    fc.string(),
  );

  function checkSane(search: string) {
    const { values, notices } = state.parse(search);
    const numbers = [
      values.alpha,
      values.spin,
      values.t,
      values.speed,
      values.count,
      ...values.q,
      ...values.axis,
      ...values.offset,
    ];
    for (const x of numbers) expect(Number.isFinite(x)).toBe(true);
    expect(Math.abs(values.alpha)).toBeLessThanOrEqual(Math.PI);
    expect(values.t >= 0 && values.t <= 1).toBe(true);
    expect(Number.isInteger(values.count)).toBe(true);
    expect(typeof values.grid).toBe('boolean');
    expect(EULER_SEQUENCES).toContain(values.seq);
    expect(Math.hypot(...values.q)).toBeCloseTo(1, 12);
    for (const n of notices) {
      expect(n.message.pt.length).toBeGreaterThan(0);
      expect(n.message.en.length).toBeGreaterThan(0);
    }
    // And what it parsed serializes to something that parses without notices.
    expect(state.parse(state.serialize(values)).notices).toEqual([]);
  }

  it('survives arbitrary strings', () => {
    fc.assert(
      fc.property(
        fc.oneof(fc.string(), fc.string({ unit: anyChar }), fc.string({ unit: 'binary' })),
        checkSane,
      ),
      RUNS,
    );
  });

  it('survives arbitrary key/value pairs', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(key, nasty), { maxLength: 12 }), (pairs) => {
        checkSane(new URLSearchParams(pairs).toString());
        // Hand-built, without escaping: raw '&', '=', '%', '#' land in the query.
        checkSane(pairs.map(([k, v]) => `${k}=${v}`).join('&'));
      }),
      RUNS,
    );
  });

  it('survives non-string input from untyped callers', () => {
    expect(state.parse(undefined as unknown as string).values).toEqual(state.defaults);
  });
});

describe('defineState', () => {
  it('refuses reserved keys and invalid defaults (programming errors)', () => {
    expect(() => defineState({ lang: boolean({ default: true }) } as never)).toThrow(/reserved/);
    expect(() => number({ min: 0, max: 1, default: 2 })).toThrow(RangeError);
    expect(() => number({ min: 1, max: 0, default: 0 })).toThrow(RangeError);
    expect(() => integer({ min: 0, max: 5, default: 1.5 })).toThrow(RangeError);
    expect(() => choice(['a', 'b'], 'c' as 'a')).toThrow(RangeError);
    expect(() => quaternion({ default: [0, 0, 0, 0] })).toThrow(RangeError);
    expect(() => angle({ default: 4, max: Math.PI })).toThrow(RangeError);
  });

  it('normalizes a quaternion default', () => {
    expect(quaternion({ default: [0, 0, 0, 3] }).default).toEqual([0, 0, 0, 1]);
  });
});

describe('mergeSearch and writeUrl', () => {
  it('keeps the reserved keys of the current URL, drops the rest', () => {
    expect(mergeSearch('?lang=en&alpha=10&foo=1&embed=1', 'alpha=20')).toBe(
      '?lang=en&embed=1&alpha=20',
    );
    expect(mergeSearch('?alpha=10', '')).toBe('');
    expect(mergeSearch('', 'q=0,0,1,0')).toBe('?q=0,0,1,0');
  });

  it('replaces the URL through history.replaceState, keeping path and hash', () => {
    const calls: string[] = [];
    const win = {
      location: { href: 'https://example.org/slides/euler/?lang=en&alpha=10&units=rad#demo' },
      history: {
        state: { slide: 3 },
        replaceState(data: unknown, _unused: string, url?: string | URL | null) {
          expect(data).toEqual({ slide: 3 });
          calls.push(String(url));
        },
      },
    };
    expect(readUrl(state, win).values.alpha).toBeCloseTo(Math.PI / 18, 15);
    writeUrl(state, { ...state.defaults, seq: 'XYZ' }, win);
    expect(calls).toEqual(['/slides/euler/?lang=en&units=rad&seq=XYZ#demo']);
    // No call when nothing would change.
    win.location.href = `https://example.org${calls[0]!}`;
    writeUrl(state, { seq: 'XYZ' }, win);
    expect(calls).toHaveLength(1);
  });
});

describe('subset', () => {
  const shown = defineState({ seqs: subset(['XYZ', 'ZYX', 'ZXZ'] as const, ['ZYX']) });

  it('reads comma-separated items in the list’s order, without repeats', () => {
    expect(shown.parse('seqs=ZXZ,XYZ,ZXZ').values.seqs).toEqual(['XYZ', 'ZXZ']);
    expect(shown.parse('seqs= XYZ , ZYX ').values.seqs).toEqual(['XYZ', 'ZYX']);
    expect(shown.parse('').values.seqs).toEqual(['ZYX']);
    // Empty is the empty set, not the default.
    expect(shown.parse('seqs=').values.seqs).toEqual([]);
    expect(shown.parse('seqs=').notices).toEqual([]);
  });

  it('refuses the whole value when one item is unknown, and hints at case', () => {
    const { values, notices } = shown.parse('seqs=XYZ,zyx');
    expect(values.seqs).toEqual(['ZYX']);
    expect(kinds(notices)).toEqual(['seqs:invalid']);
    expect(notices[0]?.message.en).toContain('did you mean ZYX');
    expect(kinds(shown.parse('seqs=QQQ').notices)).toEqual(['seqs:invalid']);
  });

  it('writes canonical values and nothing for the default', () => {
    expect(shown.serialize({ seqs: ['ZXZ', 'XYZ'] })).toBe('seqs=XYZ,ZXZ');
    expect(shown.serialize({ seqs: ['ZYX'] })).toBe('');
    expect(shown.serialize({ seqs: [] })).toBe('seqs=');
    const round = shown.serialize({ seqs: ['XYZ', 'ZYX', 'ZXZ'] });
    expect(shown.parse(round).values.seqs).toEqual(['XYZ', 'ZYX', 'ZXZ']);
    expect(() => subset(['a'] as const, ['b' as 'a'])).toThrow(RangeError);
  });
});

describe('quaternion({ unit: false })', () => {
  const free = defineState({
    p: quaternion({ default: [1, -1, 3, 2], unit: false, min: -100, max: 100 }),
  });

  it('keeps any quaternion as read, zero included, without a notice', () => {
    expect(free.parse('p=0,0,0,0')).toEqual({ values: { p: [0, 0, 0, 0] }, notices: [] });
    expect(free.parse('p=1,2,3,4').values.p).toEqual([1, 2, 3, 4]);
    expect(free.parse('p=-0,0.5,1e-3,-7').values.p).toEqual([0, 0.5, 0.001, -7]);
  });

  it('clamps each component and says so; rejects malformed values', () => {
    const { values, notices } = free.parse('p=1000,0,0,-1000');
    expect(values.p).toEqual([100, 0, 0, -100]);
    expect(kinds(notices)).toEqual(['p:clamped']);
    for (const raw of ['1,2,3', '1,2,3,x', '1,2,3,1e999']) {
      const parsed = free.parse(`p=${raw}`);
      expect(parsed.values.p).toEqual([1, -1, 3, 2]);
      expect(kinds(parsed.notices)).toEqual(['p:invalid']);
    }
  });

  it('writes components exactly, so a link gives back the same numbers', () => {
    fc.assert(
      fc.property(
        fc.tuple(...[0, 1, 2, 3].map(() => fc.double({ min: -100, max: 100, noNaN: true }))),
        (components) => {
          const p = components.map((c) => c + 0) as unknown as [number, number, number, number];
          expect(free.parse(free.serialize({ p })).values.p).toEqual(p);
        },
      ),
      RUNS,
    );
    expect(free.serialize({ p: [1, -1, 3, 2] })).toBe('');
  });
});
