import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_SEQUENCES,
  eulerFactors,
  evaluatePolynomial,
  formatPolynomial,
  mat3FromEuler,
  symbolicEuler,
  symbolicTranspose,
  type SymbolicMatrix,
} from '../../../src/math';
import { angle } from './helpers';

/** The symbolic matrix's value, column-major like the math library's mat3. */
function evaluate(m: SymbolicMatrix, angles: readonly number[]): number[] {
  const out: number[] = [];
  for (let c = 0; c < 3; c++)
    for (let r = 0; r < 3; r++) out.push(evaluatePolynomial(m[r]?.[c] ?? [], angles));
  return out;
}

describe('symbolicEuler', () => {
  it('evaluates to mat3FromEuler in all 24 conventions', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...EULER_SEQUENCES),
        fc.tuple(angle(), angle(), angle()),
        (seq, angles: [number, number, number]) => {
          const expected = mat3FromEuler(new Float64Array(9), angles, seq);
          const actual = evaluate(symbolicEuler(seq), angles);
          actual.forEach((v, i) => expect(v).toBeCloseTo(expected[i] as number, 12));
        },
      ),
      { numRuns: 200 },
    );
  });

  it('reads intrinsic sequences left to right and extrinsic ones right to left', () => {
    expect(eulerFactors('XYZ')).toEqual([
      { axis: 0, angle: 1 },
      { axis: 1, angle: 2 },
      { axis: 2, angle: 3 },
    ]);
    expect(eulerFactors('xyz')).toEqual([
      { axis: 2, angle: 3 },
      { axis: 1, angle: 2 },
      { axis: 0, angle: 1 },
    ]);
  });

  it('writes intrinsic XYZ as the textbook does, with like terms collected', () => {
    const m = symbolicEuler('XYZ');
    const rows = m.map((row) => row.map((p) => formatPolynomial(p)));
    expect(rows).toEqual([
      ['c₂c₃', '−c₂s₃', 's₂'],
      ['c₁s₃ + s₁s₂c₃', 'c₁c₃ − s₁s₂s₃', '−s₁c₂'],
      ['s₁s₃ − c₁s₂c₃', 's₁c₃ + c₁s₂s₃', 'c₁c₂'],
    ]);
  });

  it('gives the lecture’s row-vector matrix as the transpose of extrinsic xyz', () => {
    // The lecture's Rx·Ry·Rz with transposed factors: first row [c_y c_z, c_y s_z, −s_y].
    const lecture = symbolicTranspose(symbolicEuler('xyz'));
    const names = { 1: 'x', 2: 'y', 3: 'z' };
    expect(lecture[0]?.map((p) => formatPolynomial(p, names))).toEqual(['cycz', 'cysz', '−sy']);
    expect(lecture[1]?.map((p) => formatPolynomial(p, names))).toEqual([
      'sxsycz − cxsz',
      'cxcz + sxsysz',
      'sxcy',
    ]);
  });

  it('writes zero, one and coefficients other than ±1', () => {
    expect(formatPolynomial([])).toBe('0');
    expect(formatPolynomial([{ coefficient: 1, monomial: '' }])).toBe('1');
    expect(formatPolynomial([{ coefficient: -2, monomial: 'c1' }])).toBe('−2c₁');
    expect(formatPolynomial([{ coefficient: 3, monomial: '' }])).toBe('3');
  });
});
