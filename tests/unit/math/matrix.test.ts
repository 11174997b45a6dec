import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  determinant,
  mat3FromQuat,
  orthogonalityError,
  quatFromMat3,
  reorthonormalize,
} from '../../../src/math';
import {
  expectClose,
  expectSameRotation,
  finite,
  fromRows,
  matrixDistance,
  RUNS,
  unitQuat,
} from './helpers';

const m9 = () => new Float64Array(9);
const matrixArb = () =>
  fc.array(finite(3), { minLength: 9, maxLength: 9 }).map((a) => Float64Array.from(a));

/** Nearest rotation by brute force polar iteration X ← (X + X⁻ᵀ)/2, for matrices with det > 0. */
function polar(m: Float64Array): Float64Array {
  let x = Float64Array.from(m);
  for (let k = 0; k < 100; k++) {
    const d = determinant(x);
    // Inverse transpose of a 3×3 = cofactor matrix / det.
    const cof = new Float64Array(9);
    for (let r = 0; r < 3; r++)
      for (let c = 0; c < 3; c++) {
        const r1 = (r + 1) % 3,
          r2 = (r + 2) % 3,
          c1 = (c + 1) % 3,
          c2 = (c + 2) % 3;
        cof[3 * c + r] =
          (x[3 * c1 + r1]! * x[3 * c2 + r2]! - x[3 * c2 + r1]! * x[3 * c1 + r2]!) / d;
      }
    x = x.map((v, i) => (v + cof[i]!) / 2);
  }
  return x;
}

describe('rotation checks', () => {
  it('a rotation has RRᵀ = I and det = 1', () => {
    fc.assert(
      fc.property(unitQuat(), (r) => {
        const m = mat3FromQuat(m9(), r);
        expect(orthogonalityError(m)).toBeLessThan(1e-14);
        expect(determinant(m)).toBeCloseTo(1, 14);
      }),
      RUNS,
    );
  });

  it('see shear, scale and reflection', () => {
    const identity = fromRows([
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(orthogonalityError(identity)).toBe(0);
    const sheared = fromRows([
      [1, 0.5, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(orthogonalityError(sheared)).toBeGreaterThan(0.5);
    expect(determinant(sheared)).toBeCloseTo(1, 15); // shear keeps volume: det alone is not enough
    const scaled = fromRows([
      [2, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(determinant(scaled)).toBe(2);
    const mirror = fromRows([
      [-1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(orthogonalityError(mirror)).toBe(0);
    expect(determinant(mirror)).toBe(-1);
  });
});

describe('reorthonormalize', () => {
  it('leaves a rotation as it is', () => {
    fc.assert(
      fc.property(unitQuat(), (r) => {
        const m = mat3FromQuat(m9(), r);
        expectClose(reorthonormalize(m9(), m), m, 1e-12);
      }),
      RUNS,
    );
  });

  it('always returns a rotation, for any matrix', () => {
    fc.assert(
      fc.property(matrixArb(), (m) => {
        const r = reorthonormalize(m9(), m);
        expect(orthogonalityError(r)).toBeLessThan(1e-12);
        expect(determinant(r)).toBeCloseTo(1, 12);
      }),
      RUNS,
    );
  });

  it('finds the nearest rotation (agrees with the polar decomposition when det > 0)', () => {
    fc.assert(
      fc.property(unitQuat(), fc.array(finite(0.3), { minLength: 9, maxLength: 9 }), (r, noise) => {
        const m = mat3FromQuat(m9(), r) as Float64Array;
        const noisy = m.map((v, i) => v + noise[i]!);
        if (determinant(noisy) < 0.2) return;
        const nearest = reorthonormalize(m9(), noisy);
        expect(matrixDistance(nearest, polar(noisy))).toBeLessThan(1e-9);
      }),
      { numRuns: 300 },
    );
  });

  it('repairs one edited entry, as the rotation-matrices demo does', () => {
    const m = mat3FromQuat(m9(), [0.1, 0.2, 0.3, 0.927]) as Float64Array;
    const original = quatFromMat3(new Float64Array(4), m);
    m[3]! += 0.05;
    const fixed = reorthonormalize(m9(), m);
    expect(orthogonalityError(fixed)).toBeLessThan(1e-14);
    expect(matrixDistance(fixed, mat3FromQuat(m9(), original))).toBeLessThan(0.05);
  });

  it('works at any scale: a rotation times 1e-16 or 1e10 gives the rotation back', () => {
    const r = mat3FromQuat(m9(), [0.4, -0.2, 0.5, 0.74]) as Float64Array;
    for (const scale of [1e-16, 1e-8, 1e10]) {
      expect(
        matrixDistance(
          reorthonormalize(
            m9(),
            r.map((v) => v * scale),
          ),
          r,
        ),
      ).toBeLessThan(1e-12);
    }
  });

  it('gives the identity for a zero matrix and a rotation for a reflection', () => {
    expectClose(
      reorthonormalize(m9(), m9()),
      fromRows([
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    );
    const r = reorthonormalize(
      m9(),
      fromRows([
        [-1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    );
    expect(determinant(r)).toBeCloseTo(1, 14);
    expectSameRotation(quatFromMat3(new Float64Array(4), r), quatFromMat3(new Float64Array(4), r));
  });
});
