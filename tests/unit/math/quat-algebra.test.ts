import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  formatUnitProduct,
  hamilton,
  lectureComponent,
  productTerms,
  setLectureComponent,
  sumTerms,
  UNIT_INDICES,
  unitProduct,
  type UnitIndex,
} from '../../../src/math';
import { anyQuat, expectClose, RUNS } from './helpers';

/** The unit quaternion 1, i, j or k in gl-matrix order. */
const unit = (index: UnitIndex) => setLectureComponent(new Float64Array(4), index, 1);

describe('unitProduct', () => {
  it('is Hamilton’s table, row × column', () => {
    const table = UNIT_INDICES.map((a) =>
      UNIT_INDICES.map((b) => formatUnitProduct(unitProduct(a, b))),
    );
    expect(table).toEqual([
      ['1', 'i', 'j', 'k'],
      ['i', '−1', 'k', '−j'],
      ['j', '−k', '−1', 'i'],
      ['k', 'j', '−i', '−1'],
    ]);
  });

  it('agrees with the Hamilton product of the unit quaternions', () => {
    for (const a of UNIT_INDICES) {
      for (const b of UNIT_INDICES) {
        const { sign, unit: c } = unitProduct(a, b);
        const expected = Float64Array.from(unit(c), (x) => sign * x);
        expectClose(hamilton(new Float64Array(4), unit(a), unit(b)), expected, 0);
      }
    }
  });

  it('satisfies i² = j² = k² = ijk = −1', () => {
    const ij = unitProduct(1, 2);
    expect(ij).toEqual({ sign: 1, unit: 3 });
    const ijk = unitProduct(ij.unit, 3);
    expect(ij.sign * ijk.sign).toBe(-1);
    expect(ijk.unit).toBe(0);
    for (const u of [1, 2, 3] as const) expect(unitProduct(u, u)).toEqual({ sign: -1, unit: 0 });
  });
});

describe('productTerms', () => {
  it('has sixteen terms in the lecture’s order, and p1q3 carries ik = −j (erratum 4)', () => {
    const p = Float64Array.of(1, 2, 3, 4);
    const q = Float64Array.of(5, 6, 7, 8);
    const terms = productTerms(p, q);
    expect(terms.map((term) => `${term.a}${term.b}`)).toEqual(
      UNIT_INDICES.flatMap((a) => UNIT_INDICES.map((b) => `${a}${b}`)),
    );
    const p1q3 = terms[7]!;
    expect([p1q3.a, p1q3.b]).toEqual([1, 3]);
    expect(p1q3.product).toEqual({ sign: -1, unit: 2 });
    // p1 = 1 and q3 = 7 (gl-matrix index 2): the term is −7 j.
    expect(p1q3.coefficient).toBe(7);
    expect(p1q3.value).toBe(-7);
  });

  it('sums to the Hamilton product', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, q) => {
        const sum = sumTerms(new Float64Array(4), productTerms(p, q));
        expectClose(sum, hamilton(new Float64Array(4), p, q), 1e-12);
      }),
      RUNS,
    );
  });

  it('reads components scalar first', () => {
    const q = Float64Array.of(1, 2, 3, 4);
    expect(UNIT_INDICES.map((i) => lectureComponent(q, i))).toEqual([4, 1, 2, 3]);
  });
});
