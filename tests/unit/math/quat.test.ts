import fc from 'fast-check';
import { quat as glQuat, mat3 as glMat3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  axisAngleFromQuat,
  canonical,
  composeRotations,
  conjugate,
  hamilton,
  inverse,
  mat3FromQuat,
  normalizeQuat,
  quatExp,
  quatFromAxisAngle,
  quatFromMat3,
  quatFromRotationVector,
  quatLength,
  quatLog,
  quatPow,
  rotateVec3,
  rotateVec3Sandwich,
  rotationVectorFromQuat,
  sameRotation,
} from '../../../src/math';
import reference from '../../fixtures/scipy-rotations.json';
import {
  anyQuat,
  expectClose,
  expectSameRotation,
  fromRows,
  q,
  RUNS,
  unitQuat,
  vec3Arb,
} from './helpers';

const I = q(1, 0, 0, 0),
  J = q(0, 1, 0, 0),
  K = q(0, 0, 1, 0),
  ONE = q(0, 0, 0, 1);
const MINUS_ONE = q(0, 0, 0, -1);
const out4 = () => new Float64Array(4);

describe('hamilton', () => {
  it('follows Hamilton’s rules i² = j² = k² = ijk = −1, ij = k = −ji, jk = i = −kj, ki = j = −ik', () => {
    expectClose(hamilton(out4(), I, I), MINUS_ONE);
    expectClose(hamilton(out4(), J, J), MINUS_ONE);
    expectClose(hamilton(out4(), K, K), MINUS_ONE);
    expectClose(hamilton(out4(), hamilton(out4(), I, J), K), MINUS_ONE);
    expectClose(hamilton(out4(), I, J), K);
    expectClose(hamilton(out4(), J, I), q(0, 0, -1, 0));
    expectClose(hamilton(out4(), J, K), I);
    expectClose(hamilton(out4(), K, J), q(-1, 0, 0, 0));
    expectClose(hamilton(out4(), K, I), J);
    expectClose(hamilton(out4(), I, K), q(0, -1, 0, 0));
  });

  it('agrees with gl-matrix’s quat.multiply and with ⟨p0q0 − p·q, p0q + q0p + p × q⟩', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, r) => {
        const expected = glQuat.multiply(new Float64Array(4), p, r);
        expectClose(hamilton(out4(), p, r), expected, 1e-12);
      }),
      RUNS,
    );
  });

  it('is associative but not commutative', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), anyQuat(), (a, b, c) => {
        const left = hamilton(out4(), hamilton(out4(), a, b), c);
        const right = hamilton(out4(), a, hamilton(out4(), b, c));
        expectClose(left, right, 1e-11);
      }),
      RUNS,
    );
    // ij = k and ji = −k are one rotation (q ≡ −q), so the example uses 90° turns.
    const x90 = quatFromAxisAngle(out4(), [1, 0, 0], Math.PI / 2);
    const y90 = quatFromAxisAngle(out4(), [0, 1, 0], Math.PI / 2);
    expect(sameRotation(hamilton(out4(), x90, y90), hamilton(out4(), y90, x90))).toBe(false);
  });

  it('multiplies lengths: |pq| = |p||q|', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (a, b) => {
        expect(quatLength(hamilton(out4(), a, b))).toBeCloseTo(quatLength(a) * quatLength(b), 10);
      }),
      RUNS,
    );
  });
});

describe('conjugate and inverse', () => {
  it('q q⁻¹ = q⁻¹ q = 1 for any non-zero quaternion', () => {
    fc.assert(
      fc.property(anyQuat(), (a) => {
        const inv = inverse(out4(), a);
        expectClose(hamilton(out4(), a, inv), ONE, 1e-12);
        expectClose(hamilton(out4(), inv, a), ONE, 1e-12);
      }),
      RUNS,
    );
  });

  it('conjugate is the inverse of a unit quaternion', () => {
    fc.assert(
      fc.property(unitQuat(), (a) => {
        expectClose(conjugate(out4(), a), inverse(out4(), a), 1e-12);
      }),
      RUNS,
    );
  });

  it('refuses to invert zero', () => {
    expect(() => inverse(out4(), q(0, 0, 0, 0))).toThrow(RangeError);
  });
});

describe('normalizeQuat', () => {
  it('makes any non-zero quaternion unit, and zero the identity', () => {
    fc.assert(
      fc.property(anyQuat(), (a) => {
        expect(quatLength(normalizeQuat(out4(), a))).toBeCloseTo(1, 14);
      }),
      RUNS,
    );
    expectClose(normalizeQuat(out4(), q(0, 0, 0, 0)), ONE);
  });
});

describe('composeRotations', () => {
  it('is the rotation q2 q1: q1 first, then q2', () => {
    const x90 = quatFromAxisAngle(out4(), [1, 0, 0], Math.PI / 2);
    const z90 = quatFromAxisAngle(out4(), [0, 0, 1], Math.PI / 2);
    const both = composeRotations(out4(), z90, x90);
    // x90 takes y to z; z90 leaves z alone.
    expectClose(rotateVec3(new Float64Array(3), both, [0, 1, 0]), [0, 0, 1], 1e-15);
  });

  it('stays unit within 1e-12 over 10⁶ small rotations (no drift)', () => {
    const a = quatFromAxisAngle(out4(), [0.3, -0.5, 0.8], 1e-3);
    const b = quatFromAxisAngle(out4(), [0.9, 0.1, -0.2], 7e-4);
    const orientation = q(0, 0, 0, 1);
    let worst = 0;
    for (let i = 0; i < 1_000_000; i++) {
      composeRotations(orientation, i % 2 ? a : b, orientation);
      worst = Math.max(worst, Math.abs(quatLength(orientation) - 1));
    }
    expect(worst).toBeLessThan(1e-12);
  });
});

describe('exp, log and pow', () => {
  it('exp(log q) = q for any non-zero quaternion', () => {
    fc.assert(
      fc.property(anyQuat(), (a) => {
        expectClose(quatExp(out4(), quatLog(out4(), a)), a, 1e-11);
      }),
      RUNS,
    );
  });

  it('log(exp v) = v for pure quaternions with |v| < π', () => {
    fc.assert(
      fc.property(vec3Arb(1.8), (v) => {
        const pure = q(v[0] as number, v[1] as number, v[2] as number, 0);
        expectClose(quatLog(out4(), quatExp(out4(), pure)), pure, 1e-10);
      }),
      RUNS,
    );
  });

  it('exp⟨0, a θ/2⟩ is the rotation by θ about a', () => {
    const theta = 1.234;
    const axis = [0, 0.6, 0.8];
    const half = q(0, (0.6 * theta) / 2, (0.8 * theta) / 2, 0);
    expectClose(quatExp(out4(), half), quatFromAxisAngle(out4(), axis, theta), 1e-15);
  });

  it('q^t splits q: q^t q^(1−t) = q, q^0 = 1, q^1 = q', () => {
    fc.assert(
      fc.property(unitQuat(), fc.double({ min: 0, max: 1, noNaN: true }), (a, t) => {
        const product = hamilton(out4(), quatPow(out4(), a, t), quatPow(out4(), a, 1 - t));
        expectClose(product, a, 1e-10);
      }),
      RUNS,
    );
    const a = quatFromAxisAngle(out4(), [1, 2, 3], 2);
    expectClose(quatPow(out4(), a, 0), ONE, 1e-15);
    expectClose(quatPow(out4(), a, 1), a, 1e-15);
  });

  it('log and exp of tiny vectors keep their digits', () => {
    const tiny = q(1e-9, -2e-9, 3e-9, 1);
    normalizeQuat(tiny, tiny);
    expectClose(quatLog(out4(), tiny), [1e-9, -2e-9, 3e-9, 0], 1e-15);
  });

  it('refuses the logarithm of zero', () => {
    expect(() => quatLog(out4(), q(0, 0, 0, 0))).toThrow(RangeError);
  });
});

describe('sameRotation and canonical', () => {
  it('q and −q are the same rotation', () => {
    fc.assert(
      fc.property(unitQuat(), (a) => {
        const negated = Float64Array.from(a, (c) => -c);
        expect(sameRotation(a, negated)).toBe(true);
        const c = canonical(out4(), negated);
        expect(c[3]).toBeGreaterThanOrEqual(0);
        expect(sameRotation(c, a)).toBe(true);
      }),
      RUNS,
    );
  });

  it('tells different rotations apart', () => {
    expect(sameRotation(quatFromAxisAngle(out4(), [1, 0, 0], 1e-6), ONE)).toBe(false);
  });

  it('picks the first non-zero vector component positive when w = 0 (as SciPy)', () => {
    expectClose(canonical(out4(), q(0, -1, 0, 0)), q(0, 1, 0, 0));
    expectClose(canonical(out4(), q(-0.6, 0.8, 0, 0)), q(0.6, -0.8, 0, 0));
  });
});

describe('rotating vectors', () => {
  it('matches SciPy’s Rotation.apply', () => {
    for (const row of reference.rotate) {
      expectClose(rotateVec3(new Float64Array(3), row.quat, row.v), row.rotated, 1e-12);
      expectClose(rotateVec3Sandwich(new Float64Array(3), row.quat, row.v), row.rotated, 1e-12);
    }
  });

  it('two-cross-product form = literal sandwich = matrix = gl-matrix', () => {
    fc.assert(
      fc.property(unitQuat(), vec3Arb(), (r, v) => {
        const fast = rotateVec3(new Float64Array(3), r, v);
        expectClose(rotateVec3Sandwich(new Float64Array(3), r, v), fast, 1e-11);
        const m = mat3FromQuat(new Float64Array(9), r);
        const viaMatrix = [0, 1, 2].map(
          (row) =>
            (m[row] as number) * v[0]! +
            (m[3 + row] as number) * v[1]! +
            (m[6 + row] as number) * v[2]!,
        );
        expectClose(viaMatrix, fast, 1e-11);
        const gl = new Float64Array(3);
        glVec3TransformQuat(gl, v, r);
        expectClose(gl, fast, 1e-11);
      }),
      RUNS,
    );
  });

  it('the sandwich works for non-unit quaternions too (λq gives the same rotation)', () => {
    const r = quatFromAxisAngle(out4(), [1, 1, 0], 1);
    const scaled = Float64Array.from(r, (c) => 3 * c);
    expectClose(
      rotateVec3Sandwich(new Float64Array(3), scaled, [1, 2, 3]),
      rotateVec3(new Float64Array(3), r, [1, 2, 3]),
      1e-14,
    );
  });

  it('keeps lengths', () => {
    fc.assert(
      fc.property(unitQuat(), vec3Arb(), (r, v) => {
        const turned = rotateVec3(new Float64Array(3), r, v);
        expect(Math.hypot(...turned)).toBeCloseTo(Math.hypot(...v), 10);
      }),
      RUNS,
    );
  });
});

function glVec3TransformQuat(out: Float64Array, v: ArrayLike<number>, r: ArrayLike<number>) {
  // gl-matrix's vec3.transformQuat, through its public API.
  const m = glMat3.fromQuat(new Float64Array(9), r as Float64Array);
  for (let row = 0; row < 3; row++) {
    out[row] = m[row]! * v[0]! + m[3 + row]! * v[1]! + m[6 + row]! * v[2]!;
  }
}

describe('axis–angle', () => {
  it('matches SciPy’s axis–angle values', () => {
    for (const row of reference.axisAngle) {
      expectSameRotation(quatFromAxisAngle(out4(), row.axis, row.angle), row.quat, 1e-12);
      const axis = new Float64Array(3);
      const angle = axisAngleFromQuat(axis, row.quat);
      const expectedAngle = row.angle > Math.PI ? 2 * Math.PI - row.angle : row.angle;
      expect(angle).toBeCloseTo(expectedAngle, 12);
      expectSameRotation(quatFromAxisAngle(out4(), axis, angle), row.quat, 1e-12);
    }
  });

  it('round-trips, with the angle in [0, π] and a unit axis', () => {
    fc.assert(
      fc.property(anyQuat(), (a) => {
        const axis = new Float64Array(3);
        const angle = axisAngleFromQuat(axis, a);
        expect(angle).toBeGreaterThanOrEqual(0);
        expect(angle).toBeLessThanOrEqual(Math.PI);
        expect(Math.hypot(...axis)).toBeCloseTo(1, 14);
        expectSameRotation(quatFromAxisAngle(out4(), axis, angle), normalizeQuat(out4(), a), 1e-12);
      }),
      RUNS,
    );
  });

  it('is exact near 0, where 2 acos(q0) loses half the digits (erratum 5)', () => {
    for (const tiny of [1e-4, 1e-8, 1e-12]) {
      const r = quatFromAxisAngle(out4(), [0, 0.6, 0.8], tiny);
      const axis = new Float64Array(3);
      expect(Math.abs(axisAngleFromQuat(axis, r) - tiny) / tiny).toBeLessThan(1e-12);
      expectClose(axis, [0, 0.6, 0.8], 1e-12);
      // What the lecture's formula gives, for contrast: no digits left at 1e-8.
      if (tiny <= 1e-8) expect(Math.abs(2 * Math.acos(r[3]!) - tiny) / tiny).toBeGreaterThan(1e-3);
    }
  });

  it('is exact near π', () => {
    for (const gap of [1e-6, 1e-10, 0]) {
      const r = quatFromAxisAngle(out4(), [1, -2, 2], Math.PI - gap);
      const axis = new Float64Array(3);
      expect(axisAngleFromQuat(axis, r)).toBeCloseTo(Math.PI - gap, 14);
      expectClose(axis, [1 / 3, -2 / 3, 2 / 3], 1e-12);
    }
  });

  it('gives axis (1, 0, 0) and angle 0 for the identity, and the identity for a zero axis', () => {
    const axis = new Float64Array(3);
    expect(axisAngleFromQuat(axis, ONE)).toBe(0);
    expectClose(axis, [1, 0, 0]);
    expect(axisAngleFromQuat(axis, MINUS_ONE)).toBe(0);
    expectClose(quatFromAxisAngle(out4(), [0, 0, 0], 2), ONE);
  });

  it('accepts axes of any length', () => {
    expectClose(
      quatFromAxisAngle(out4(), [0, 0, 5], 1),
      quatFromAxisAngle(out4(), [0, 0, 1], 1),
      1e-15,
    );
  });
});

describe('rotation vectors', () => {
  it('round-trip', () => {
    fc.assert(
      fc.property(anyQuat(), (a) => {
        const rv = rotationVectorFromQuat(new Float64Array(3), a);
        expect(Math.hypot(...rv)).toBeLessThanOrEqual(Math.PI + 1e-12);
        expectSameRotation(quatFromRotationVector(out4(), rv), normalizeQuat(out4(), a), 1e-12);
      }),
      RUNS,
    );
  });

  it('are exact for tiny and zero rotations', () => {
    const rv = [1e-9, 2e-9, -2e-9];
    const r = quatFromRotationVector(out4(), rv);
    expectClose(r, [5e-10, 1e-9, -1e-9, 1], 1e-15);
    expectClose(rotationVectorFromQuat(new Float64Array(3), r), rv, 1e-15);
    expectClose(quatFromRotationVector(out4(), [0, 0, 0]), ONE);
  });
});

describe('matrices and quaternions', () => {
  it('match SciPy’s as_matrix and from_matrix', () => {
    for (const row of reference.euler) {
      const m = fromRows(row.matrix);
      expectClose(mat3FromQuat(new Float64Array(9), row.quat), m, 1e-12);
      expectSameRotation(quatFromMat3(out4(), m), row.quat, 1e-12);
    }
  });

  it('round-trip for every rotation', () => {
    fc.assert(
      fc.property(unitQuat(), (a) => {
        const back = quatFromMat3(out4(), mat3FromQuat(new Float64Array(9), a));
        expectSameRotation(back, a, 1e-12);
        expect(back[3]).toBeGreaterThanOrEqual(0);
      }),
      RUNS,
    );
  });

  it('handle 180° turns and every trace ≤ 0 case', () => {
    const axes = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [1, 1, 0],
      [0, -1, 1],
      [1, 1, 1],
      [-3, 1, 2],
    ];
    for (const axis of axes) {
      for (const angle of [Math.PI, Math.PI - 1e-9, (2 * Math.PI) / 3, 2]) {
        const r = quatFromAxisAngle(out4(), axis, angle);
        const m = mat3FromQuat(new Float64Array(9), r);
        expectSameRotation(quatFromMat3(out4(), m), r, 1e-12);
      }
    }
  });

  it('give the matrix that gl-matrix gives', () => {
    fc.assert(
      fc.property(unitQuat(), (a) => {
        expectClose(
          mat3FromQuat(new Float64Array(9), a),
          glMat3.fromQuat(new Float64Array(9), a),
          1e-12,
        );
      }),
      RUNS,
    );
  });

  it('mat3FromQuat and inverse work for quaternions of any size, tiny or huge', () => {
    const x90 = mat3FromQuat(new Float64Array(9), [Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
    for (const s of [1e-170, 1e155]) {
      expectClose(mat3FromQuat(new Float64Array(9), [s, 0, 0, s]), x90, 1e-15);
      const inv = inverse(out4(), [s, 0, 0, s]);
      expectClose(hamilton(out4(), inv, [s, 0, 0, s]), ONE, 1e-14);
    }
  });

  it('mat3FromQuat treats a non-unit quaternion as its normalized rotation, zero as identity', () => {
    const r = quatFromAxisAngle(out4(), [1, 2, 3], 1);
    expectClose(
      mat3FromQuat(
        new Float64Array(9),
        Float64Array.from(r, (c) => 2 * c),
      ),
      mat3FromQuat(new Float64Array(9), r),
      1e-14,
    );
    expectClose(mat3FromQuat(new Float64Array(9), q(0, 0, 0, 0)), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });
});
