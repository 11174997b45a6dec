import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { mat3FromQuat } from '../../../../src/math';
import { ROTATION_TOLERANCE } from '../../../../src/math/matrix';
import { parseRotationText } from '../../../../src/ui/format/paste-parse';
import type { PasteResult } from '../../../../src/ui/format/paste-parse';

const RUNS = { numRuns: 1000 };
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

function expectKind<K extends PasteResult['kind']>(
  result: PasteResult,
  kind: K,
): Extract<PasteResult, { kind: K }> {
  expect(result.kind, JSON.stringify(result)).toBe(kind);
  return result as Extract<PasteResult, { kind: K }>;
}

describe('separators and styles', () => {
  it.each([
    ['JSON', '[[1,0,0],[0,1,0],[0,0,1]]'],
    ['numpy repr', 'array([[1., 0., 0.],\n       [0., 1., 0.],\n       [0., 0., 1.]])'],
    ['numpy str', '[[1. 0. 0.]\n [0. 1. 0.]\n [0. 0. 1.]]'],
    ['numpy with dtype', 'np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float32)'],
    ['Mathematica', '{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}'],
    ['MATLAB', '1 0 0; 0 1 0; 0 0 1'],
    ['MATLAB brackets', '[1 0 0; 0 1 0; 0 0 1]'],
    ['CSV lines', '1,0,0\n0,1,0\n0,0,1'],
    ['tabs and CRLF', '1\t0\t0\r\n0\t1\t0\r\n0\t0\t1\r\n'],
    ['exponents', '1e0 0e0 0 0 1.0E+00 0 0 0 10e-1'],
  ])('reads %s', (_name, text) => {
    const m = expectKind(parseRotationText(text), 'matrix3');
    expect(m.rowMajor).toEqual(IDENTITY);
    expect(m.isRotation).toBe(true);
  });

  it('reads signs, leading dots and the typographic minus', () => {
    const r = expectKind(parseRotationText('−0.5, +.25, -1.'), 'euler-or-rotation-vector');
    expect(r.values).toEqual([-0.5, 0.25, -1]);
  });

  it('reads a browser console typed array without counting its length', () => {
    const q = expectKind(parseRotationText('Float32Array(4) [0, 0, 0, 1]'), 'quaternion');
    expect(q.values).toEqual([0, 0, 0, 1]);
  });

  it('reads -0 as 0', () => {
    const r = expectKind(parseRotationText('-0 0 0'), 'euler-or-rotation-vector');
    expect(Object.is(r.values[0], 0)).toBe(true);
  });
});

describe('3 and 4 numbers', () => {
  it('leaves 3 numbers to the caller', () => {
    expect(parseRotationText('(0.1, 0.2, 0.3)')).toEqual({
      kind: 'euler-or-rotation-vector',
      values: [0.1, 0.2, 0.3],
    });
  });

  it('calls an unlabelled quaternion ambiguous', () => {
    expect(parseRotationText('1 0 0 0')).toEqual({
      kind: 'quaternion',
      values: [1, 0, 0, 0],
      order: 'ambiguous',
    });
  });

  it('uses labels for the quaternion order', () => {
    expect(parseRotationText('w: 1, x: 0.5, y: 0.25, z: 0')).toEqual({
      kind: 'quaternion',
      values: [1, 0.5, 0.25, 0],
      order: 'wxyz',
    });
    expect(parseRotationText('q0=1 q1=2 q2=3 q3=4')).toEqual({
      kind: 'quaternion',
      values: [1, 2, 3, 4],
      order: 'wxyz',
    });
    expect(parseRotationText('Quaternion(x=2, y=3, z=4, w=1)')).toEqual({
      kind: 'quaternion',
      values: [2, 3, 4, 1],
      order: 'xyzw',
    });
    expect(parseRotationText('{"qx": 2, "qy": 3, "qz": 4, "qw": 1}'.replace(/"/g, ''))).toEqual({
      kind: 'quaternion',
      values: [2, 3, 4, 1],
      order: 'xyzw',
    });
    // Another order: put into x, y, z, w.
    expect(parseRotationText('X = 2\nW = 1\nZ = 4\nY = 3')).toEqual({
      kind: 'quaternion',
      values: [2, 3, 4, 1],
      order: 'xyzw',
    });
  });

  it('orders a labelled vector x, y, z', () => {
    expect(parseRotationText('z: 3, x: 1, y: 2')).toEqual({
      kind: 'euler-or-rotation-vector',
      values: [1, 2, 3],
      rotationVector: true,
    });
  });

  it('refuses partial, repeated or mismatched labels', () => {
    for (const text of [
      'w: 1, 0, 0, 0',
      'w=1 w=0 y=0 z=0',
      'x=1 y=2 w=3',
      'w: x: 1 y: 2 z: 3',
      'x=1 y=2 z=3 w=',
    ]) {
      const r = expectKind(parseRotationText(text), 'error');
      expect(r.message.pt.length).toBeGreaterThan(0);
      expect(r.message.en.length).toBeGreaterThan(0);
    }
  });
});

describe('matrices', () => {
  it('keeps rows as written and gives the column-major mat3', () => {
    const m = expectKind(parseRotationText('0 -1 0\n1 0 0\n0 0 1'), 'matrix3');
    expect(m.rowMajor).toEqual([0, -1, 0, 1, 0, 0, 0, 0, 1]);
    expect(m.columnMajor).toEqual([0, 1, 0, -1, 0, 0, 0, 0, 1]);
    expect(m.isRotation).toBe(true);
    expect(m.determinant).toBeCloseTo(1, 15);
    expect(m.orthogonalityError).toBe(0);
  });

  it('accepts rotations rounded to 4 decimals, not reflections or scalings', () => {
    expect(
      expectKind(parseRotationText('0.7071 -0.7071 0; 0.7071 0.7071 0; 0 0 1'), 'matrix3')
        .isRotation,
    ).toBe(true);
    const reflection = expectKind(parseRotationText('1 0 0; 0 1 0; 0 0 -1'), 'matrix3');
    expect(reflection.isRotation).toBe(false);
    expect(reflection.determinant).toBe(-1);
    expect(reflection.orthogonalityError).toBe(0);
    const scaled = expectKind(parseRotationText('2 0 0 0 2 0 0 0 2'), 'matrix3');
    expect(scaled.isRotation).toBe(false);
    expect(scaled.orthogonalityError).toBeGreaterThan(ROTATION_TOLERANCE);
  });

  it('recognizes every rotation matrix, written with 17 digits', () => {
    const component = fc.double({ min: -1, max: 1, noNaN: true });
    fc.assert(
      fc.property(fc.tuple(component, component, component, component), (q) => {
        fc.pre(Math.hypot(...q) > 1e-3);
        const m = mat3FromQuat(
          new Float64Array(9),
          q.map((c) => c / Math.hypot(...q)),
        );
        const rows = [0, 1, 2].map((r) => [m[r], m[r + 3], m[r + 6]].join(', '));
        const result = expectKind(parseRotationText(`[[${rows.join('], [')}]]`), 'matrix3');
        expect(result.isRotation).toBe(true);
        expect(result.columnMajor).toEqual(Array.from(m, (x) => x + 0)); // "-0" prints as "0"
      }),
      RUNS,
    );
  });

  it('reads a 4×4 affine matrix: rotation block and translation', () => {
    const r = expectKind(parseRotationText('0 -1 0 5\n1 0 0 6\n0 0 1 7\n0 0 0 1'), 'matrix4');
    expect(r.layout).toBe('column-vectors');
    expect(r.rotation.rowMajor).toEqual([0, -1, 0, 1, 0, 0, 0, 0, 1]);
    expect(r.rotation.isRotation).toBe(true);
    expect(r.translation).toEqual([5, 6, 7]);
    expect(r.hasTranslation).toBe(true);
    expect(r.note).toBeUndefined();
    const pure = expectKind(parseRotationText('1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1'), 'matrix4');
    expect(pure.hasTranslation).toBe(false);
    expect(pure.layout).toBe('column-vectors');
  });

  it('reads a flat column-major mat4 (translation in the last row) transposed', () => {
    // gl-matrix's mat4 of a quarter turn about z, then a translation (5, 6, 7), printed flat.
    const r = expectKind(
      parseRotationText('[0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]'),
      'matrix4',
    );
    expect(r.layout).toBe('row-vectors');
    expect(r.translation).toEqual([5, 6, 7]);
    expect(r.rotation.rowMajor).toEqual([0, -1, 0, 1, 0, 0, 0, 0, 1]);
    expect(r.rotation.columnMajor).toEqual([0, 1, 0, -1, 0, 0, 0, 0, 1]);
    expect(r.note?.en).toContain('transposed');
  });

  it('says when a 4×4 matrix is projective', () => {
    const r = expectKind(parseRotationText('1 0 0 1; 0 1 0 2; 0 0 1 3; 0 0 0.5 1'), 'matrix4');
    expect(r.layout).toBe('projective');
    expect(r.rotation.isRotation).toBe(true);
    expect(r.translation).toEqual([1, 2, 3]);
    expect(r.note?.pt).toContain('projetiva');
  });

  it('never reports NaN checks, even for overflowing entries', () => {
    const r = expectKind(
      parseRotationText('1e300 1e300 1e300 1e300 1e300 1e300 1e300 1e300 1e300'),
      'matrix3',
    );
    expect(r.isRotation).toBe(false);
    expect(Number.isNaN(r.orthogonalityError)).toBe(false);
    expect(Number.isNaN(r.determinant)).toBe(false);
  });
});

describe('errors', () => {
  it('counts the numbers it found', () => {
    expect(parseRotationText('1 2 3 4 5')).toEqual({
      kind: 'error',
      found: 5,
      message: {
        pt: 'Encontrei 5 números; esperava 3, 4, 9 ou 16.',
        en: 'Found 5 numbers; expected 3, 4, 9 or 16.',
      },
    });
    expect(parseRotationText('7')).toMatchObject({
      found: 1,
      message: {
        pt: 'Encontrei 1 número; esperava 3, 4, 9 ou 16.',
        en: 'Found 1 number; expected 3, 4, 9 or 16.',
      },
    });
    for (const text of ['', '   ', '[[]]', 'array([])']) {
      expect(parseRotationText(text)).toMatchObject({
        kind: 'error',
        found: 0,
        message: { en: 'Found no numbers; expected 3, 4, 9 or 16.' },
      });
    }
  });

  it('names an unreadable token and where it is', () => {
    const r = expectKind(parseRotationText('1 0 0 abc'), 'error');
    expect(r.token).toEqual({ text: 'abc', index: 6, line: 1, column: 7 });
    expect(r.found).toBe(3);
    expect(r.message.pt).toMatch(/^Não entendi "abc" \(coluna 7\)\./);
    expect(r.message.en).toMatch(/^Could not read "abc" \(column 7\)\./);
    const multi = expectKind(parseRotationText('1 0 0\n0 1 0\n0 0 1x'), 'error');
    expect(multi.token).toEqual({ text: '1x', index: 16, line: 3, column: 5 });
    expect(multi.message.en).toContain('(line 3, column 5)');
    expect(expectKind(parseRotationText('1.2.3 0 0'), 'error').token?.text).toBe('1.2.3');
    expect(expectKind(parseRotationText('1-2 0 0'), 'error').token?.text).toBe('1-2');
  });

  it('refuses non-finite numbers', () => {
    for (const [text, token] of [
      ['1e999 0 0', '1e999'],
      ['NaN 0 0', 'NaN'],
      ['0 -inf 0', '-inf'],
      ['0 0 Infinity', 'Infinity'],
    ]) {
      const r = expectKind(parseRotationText(text!), 'error');
      expect(r.token?.text).toBe(token);
      expect(r.message.en).toContain('is not a finite number');
    }
  });

  it('reads decimal commas, and says so when commas could be either', () => {
    // pt-BR readouts split by spaces or lines: "0,5 0,5" is two numbers, not 0, 5, 0, 5.
    expect(
      expectKind(parseRotationText('0,9035 0,1830 0,3415 0,1830'), 'quaternion').values,
    ).toEqual([0.9035, 0.183, 0.3415, 0.183]);
    expect(parseRotationText('0,5 0,5')).toMatchObject({ kind: 'error', found: 2 });
    // Decimal commas beside commas that separate.
    const mixed = expectKind(parseRotationText('0,5 0,5,0'), 'error');
    expect(mixed.message.pt).toContain('vírgulas decimais');
    expect(mixed.message.en).toContain('decimal commas');
    const count = expectKind(parseRotationText('0,5,0,25,0,125'), 'error');
    expect(count.message.en).toBe(
      'Found 6 numbers; expected 3, 4, 9 or 16. If the commas are decimal commas (0,5), separate the numbers with spaces or semicolons.',
    );
    // Commas followed by spaces are separators, as are commas everywhere.
    expect(parseRotationText('0, 5, 0, 5').kind).toBe('quaternion');
    expect(parseRotationText('0,5,0,5').kind).toBe('quaternion');
  });

  it('quotes the word as the reader typed it, decimal comma and all', () => {
    const r = expectKind(parseRotationText('0,5; 0,25x; 0,125'), 'error');
    expect(r.token).toEqual({ text: '0,25x', index: 5, line: 1, column: 6 });
    expect(r.message.pt).toMatch(/^Não entendi "0,25x" \(coluna 6\)\./);
    expect(r.message.en).toMatch(/^Could not read "0,25x" \(column 6\)\./);
  });

  it('reads decimal commas where semicolons split the numbers, as the pt-BR readouts write them', () => {
    const readout = expectKind(parseRotationText('(0,694; −0,329; 0,537; −0,350)'), 'quaternion');
    expect(readout.values).toEqual([0.694, -0.329, 0.537, -0.35]);
    const mixed = expectKind(parseRotationText('0,7071; 0; 0; 0,7071'), 'quaternion');
    expect(mixed.values).toEqual([0.7071, 0, 0, 0.7071]);
    expect(
      expectKind(parseRotationText('0,5; 0,25; 0,125'), 'euler-or-rotation-vector').values,
    ).toEqual([0.5, 0.25, 0.125]);
    // Commas that separate: MATLAB rows with commas, or commas and points together.
    const matlab = expectKind(parseRotationText('1,0,0;0,1,0;0,0,1'), 'matrix3');
    expect(matlab.rowMajor).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(expectKind(parseRotationText('0.5,0.5; 0.5,0.5'), 'quaternion').values).toEqual([
      0.5, 0.5, 0.5, 0.5,
    ]);
    expect(expectKind(parseRotationText('1, 0; 0, 1'), 'quaternion').values).toEqual([1, 0, 0, 1]);
  });
});

describe('never throws', () => {
  const anyChar = fc.integer({ min: 0, max: 0xffff }).map((c) => String.fromCharCode(c));
  const piece = fc.oneof(
    fc.double().map(String),
    fc.integer().map(String),
    fc.constantFrom(
      ',',
      ' ',
      ';',
      '\n',
      '[',
      ']',
      '{',
      '}',
      '(',
      ')',
      ':',
      '=',
      'w',
      'x:',
      'q0=',
      'array',
      'Float32Array(3)',
      '−',
      '1e999',
      'NaN',
      ',5',
    ),
    fc.string({ maxLength: 3 }),
  );
  const texts = fc.oneof(
    fc.string(),
    fc.string({ unit: anyChar }),
    fc.string({ unit: 'binary' }),
    fc.array(piece, { maxLength: 40 }).map((parts) => parts.join('')),
    fc.array(fc.double(), { maxLength: 20 }).map((xs) => xs.join(' ')),
  );

  it('returns a well-formed result for any text', () => {
    fc.assert(
      fc.property(texts, (text) => {
        const r = parseRotationText(text);
        switch (r.kind) {
          case 'error':
            expect(r.message.pt.length).toBeGreaterThan(0);
            expect(r.message.en.length).toBeGreaterThan(0);
            expect(Number.isInteger(r.found)).toBe(true);
            if (r.token)
              expect(text.slice(r.token.index, r.token.index + r.token.text.length)).toBe(
                r.token.text,
              );
            break;
          case 'euler-or-rotation-vector':
          case 'quaternion':
            for (const v of r.values) expect(Number.isFinite(v)).toBe(true);
            break;
          case 'matrix3':
            expect(r.rowMajor).toHaveLength(9);
            expect(Number.isNaN(r.determinant)).toBe(false);
            break;
          case 'matrix4':
            expect(r.rowMajor).toHaveLength(16);
            expect(r.rotation.rowMajor).toHaveLength(9);
            break;
        }
      }),
      RUNS,
    );
  });

  it('reads any list of 3, 4, 9 or 16 finite numbers, whatever the separators', () => {
    const separator = fc.constantFrom(', ', ',', ' ', ';', '\n', '; ', ',\n', '\t');
    fc.assert(
      fc.property(
        fc.constantFrom(3, 4, 9, 16).chain((n) =>
          fc.tuple(
            fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), {
              minLength: n,
              maxLength: n,
            }),
            separator,
          ),
        ),
        ([xs, sep]) => {
          const r = parseRotationText(`[${xs.join(sep)}]`);
          expect(r.kind).not.toBe('error');
          const read =
            r.kind === 'error' || r.kind === 'axis-angle'
              ? []
              : 'values' in r
                ? r.values
                : r.rowMajor;
          expect(read).toEqual(xs.map((x) => x + 0));
        },
      ),
      RUNS,
    );
  });

  it('survives non-string input from untyped callers', () => {
    expect(parseRotationText(undefined as unknown as string).kind).toBe('error');
  });
});
