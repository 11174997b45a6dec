import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  AXIS_ORDERS,
  EULER_SEQUENCES,
  eulerFromMat3,
  eulerFromQuat,
  gimbalLockDistance,
  isProperEuler,
  mat3FromAxisIndex,
  mat3FromEuler,
  mat3FromQuat,
  oppositeReading,
  parseEulerSequence,
  quatFromEuler,
  quatFromEulerPartial,
  sameRotation,
  wrapAngle,
  type EulerSequence,
} from '../../../src/math';
import reference from '../../fixtures/scipy-rotations.json';
import {
  allFinite,
  angle,
  deg,
  expectClose,
  expectSameRotation,
  fromRows,
  matrixDistance,
  RUNS,
  unitQuat,
} from './helpers';

const sequence = () => fc.constantFrom(...EULER_SEQUENCES);
const v3 = () => new Float64Array(3);
const q4 = () => new Float64Array(4);
const m9 = () => new Float64Array(9);

function matrixProduct(...factors: Float64Array[]): Float64Array {
  return factors.reduce((a, b) => {
    const out = new Float64Array(9);
    for (let r = 0; r < 3; r++)
      for (let c = 0; c < 3; c++)
        for (let k = 0; k < 3; k++) out[3 * c + r]! += a[3 * k + r]! * b[3 * c + k]!;
    return out;
  });
}

const Rx = (a: number) => mat3FromAxisIndex(m9(), 0, a) as Float64Array;
const Ry = (a: number) => mat3FromAxisIndex(m9(), 1, a) as Float64Array;
const Rz = (a: number) => mat3FromAxisIndex(m9(), 2, a) as Float64Array;

describe('the 24 conventions', () => {
  it('are the 12 orders of the lecture (ZYX, not “ZYG”: erratum 1), intrinsic and extrinsic', () => {
    expect(AXIS_ORDERS).toHaveLength(12);
    expect(AXIS_ORDERS).toContain('ZYX');
    expect(new Set(EULER_SEQUENCES).size).toBe(24);
    for (const order of AXIS_ORDERS) {
      expect(order[0]).not.toBe(order[1]);
      expect(order[1]).not.toBe(order[2]);
      expect(EULER_SEQUENCES).toContain(order.toLowerCase());
    }
  });

  it('refuse an unknown string with a RangeError naming the valid ones', () => {
    for (const bad of ['ZYG', 'XXY', 'xYz', '', 'XYZW']) {
      expect(() => parseEulerSequence(bad)).toThrow(RangeError);
      expect(() => quatFromEuler(q4(), [0, 0, 0], bad as EulerSequence)).toThrow(/XYZ.*zyz/);
    }
  });
});

describe('elementary rotations', () => {
  it('are the site’s Rx, Ry, Rz (column vectors)', () => {
    const a = 0.7,
      c = Math.cos(a),
      s = Math.sin(a);
    expectClose(
      Rx(a),
      fromRows([
        [1, 0, 0],
        [0, c, -s],
        [0, s, c],
      ]),
      1e-15,
    );
    expectClose(
      Ry(a),
      fromRows([
        [c, 0, s],
        [0, 1, 0],
        [-s, 0, c],
      ]),
      1e-15,
    );
    expectClose(
      Rz(a),
      fromRows([
        [c, -s, 0],
        [s, c, 0],
        [0, 0, 1],
      ]),
      1e-15,
    );
  });
});

describe('against SciPy', () => {
  it('quatFromEuler and mat3FromEuler give SciPy’s from_euler for every convention', () => {
    for (const row of reference.euler) {
      const seq = parseEulerSequence(row.seq);
      expectSameRotation(quatFromEuler(q4(), row.angles, seq), row.quat, 1e-12);
      expectClose(mat3FromEuler(m9(), row.angles, seq), fromRows(row.matrix), 1e-12);
    }
  });

  it('eulerFromQuat and eulerFromMat3 give SciPy’s as_euler angles', () => {
    for (const row of reference.euler) {
      const seq = parseEulerSequence(row.seq);
      expectClose(eulerFromQuat(v3(), row.quat, seq), row.angles, 1e-10);
      expectClose(eulerFromMat3(v3(), fromRows(row.matrix), seq), row.angles, 1e-10);
    }
  });

  it('intrinsic XYZ (a, b, c) is Rx(a) Ry(b) Rz(c), extrinsic xyz (a, b, c) is Rz(c) Ry(b) Rx(a)', () => {
    const [a, b, c] = [0.3, -1.1, 2.5];
    expectClose(mat3FromEuler(m9(), [a, b, c], 'XYZ'), matrixProduct(Rx(a), Ry(b), Rz(c)), 1e-14);
    expectClose(mat3FromEuler(m9(), [a, b, c], 'xyz'), matrixProduct(Rz(c), Ry(b), Rx(a)), 1e-14);
  });
});

describe('properties over all 24 conventions', () => {
  it('angles → quaternion → angles → quaternion is the same rotation', () => {
    fc.assert(
      fc.property(sequence(), angle(), angle(), angle(), (seq, a, b, c) => {
        const r = quatFromEuler(q4(), [a, b, c], seq);
        const back = eulerFromQuat(v3(), r, seq);
        // Within 1e-7 of the lock the angles are read as locked, as SciPy does, which moves the
        // rebuilt rotation by up to about that much.
        expectSameRotation(quatFromEuler(q4(), back, seq), r, 1e-6);
      }),
      RUNS,
    );
  });

  it('quaternion → angles → matrix matches quaternion → matrix', () => {
    fc.assert(
      fc.property(sequence(), unitQuat(), (seq, r) => {
        const angles = eulerFromMat3(v3(), mat3FromQuat(m9(), r), seq);
        expect(
          matrixDistance(mat3FromEuler(m9(), angles, seq), mat3FromQuat(m9(), r)),
        ).toBeLessThan(1e-6);
      }),
      RUNS,
    );
  });

  it('returns angles in SciPy’s ranges', () => {
    fc.assert(
      fc.property(sequence(), unitQuat(), (seq, r) => {
        const [first, second, third] = eulerFromQuat(v3(), r, seq);
        expect(Math.abs(first!)).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(third!)).toBeLessThanOrEqual(Math.PI);
        if (isProperEuler(seq)) {
          expect(second).toBeGreaterThanOrEqual(0);
          expect(second).toBeLessThanOrEqual(Math.PI);
        } else {
          expect(Math.abs(second!)).toBeLessThanOrEqual(Math.PI / 2 + 1e-15);
        }
      }),
      RUNS,
    );
  });

  it('recovers the angles themselves when they are inside the ranges and away from lock', () => {
    fc.assert(
      fc.property(
        sequence(),
        fc.double({ min: -3.1, max: 3.1, noNaN: true }),
        fc.double({ min: 0.05, max: 1.5, noNaN: true }),
        fc.double({ min: -3.1, max: 3.1, noNaN: true }),
        (seq, a, b, c) => {
          const angles = [a, isProperEuler(seq) ? b + 0.05 : b - 0.05, c];
          const back = eulerFromQuat(v3(), quatFromEuler(q4(), angles, seq), seq);
          expectClose(back, angles, 1e-8);
        },
      ),
      RUNS,
    );
  });

  it('intrinsic ABC (a, b, c) ≡ extrinsic cba (c, b, a)', () => {
    fc.assert(
      fc.property(fc.constantFrom(...AXIS_ORDERS), angle(), angle(), angle(), (order, a, b, c) => {
        const reversed = [...order.toLowerCase()].reverse().join('') as EulerSequence;
        const intrinsic = quatFromEuler(q4(), [a, b, c], order);
        const extrinsic = quatFromEuler(q4(), [c, b, a], reversed);
        expectSameRotation(intrinsic, extrinsic, 1e-12);
      }),
      RUNS,
    );
  });

  it('gives unit quaternions and never NaN for finite angles, however large', () => {
    fc.assert(
      fc.property(
        sequence(),
        fc.tuple(
          fc.double({ min: -1e6, max: 1e6, noNaN: true }),
          fc.double({ min: -1e6, max: 1e6, noNaN: true }),
          fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        ),
        (seq, angles) => {
          const r = quatFromEuler(q4(), angles, seq);
          expect(Math.hypot(...r)).toBeCloseTo(1, 12);
          expect(allFinite(eulerFromQuat(v3(), r, seq))).toBe(true);
        },
      ),
      RUNS,
    );
  });
});

describe('gimbal lock', () => {
  const taitBryan = EULER_SEQUENCES.filter((s) => !isProperEuler(s));
  const proper = EULER_SEQUENCES.filter((s) => isProperEuler(s));

  const lockCases: [readonly EulerSequence[], number[][]][] = [
    [
      taitBryan,
      [
        [45, 90, 35],
        [35, -90, 20],
      ],
    ],
    [
      proper,
      [
        [15, 0, 60],
        [60, 180, 35],
      ],
    ],
  ];

  it('sets the third angle to 0 and still rebuilds the same rotation', () => {
    for (const [sequences, cases] of lockCases) {
      for (const seq of sequences) {
        for (const degrees of cases) {
          const angles = degrees.map(deg);
          const r = quatFromEuler(q4(), angles, seq);
          const back = eulerFromQuat(v3(), r, seq);
          expect(back[2]).toBe(0);
          expect(back[1]).toBeCloseTo(angles[1]!, 6);
          expectSameRotation(quatFromEuler(q4(), back, seq), r, 1e-9);
        }
      }
    }
  });

  it('puts the whole sum or difference in the first angle, as SciPy', () => {
    // XYZ at β = +90°: R depends on α + γ; at β = −90°, on α − γ.
    expectClose(
      eulerFromQuat(v3(), quatFromEuler(q4(), [deg(45), deg(90), deg(35)], 'XYZ'), 'XYZ'),
      [deg(80), deg(90), 0],
      1e-9,
    );
    expectClose(
      eulerFromQuat(v3(), quatFromEuler(q4(), [deg(35), deg(-90), deg(20)], 'XYZ'), 'XYZ'),
      [deg(15), deg(-90), 0],
      1e-9,
    );
    // ZXZ at β = 0: α + γ; at β = 180°: α − γ.
    expectClose(
      eulerFromQuat(v3(), quatFromEuler(q4(), [deg(15), 0, deg(60)], 'ZXZ'), 'ZXZ'),
      [deg(75), 0, 0],
      1e-9,
    );
    expectClose(
      eulerFromQuat(v3(), quatFromEuler(q4(), [deg(60), deg(180), deg(35)], 'ZXZ'), 'ZXZ'),
      [deg(25), deg(180), 0],
      1e-9,
    );
    // Extrinsic zxz at β = 180°: the first angle is γ's partner, γ − α... SciPy writes −(α − γ) there.
    const ext = eulerFromQuat(
      v3(),
      quatFromEuler(q4(), [deg(60), deg(180), deg(35)], 'zxz'),
      'zxz',
    );
    expect(ext[2]).toBe(0);
    expectSameRotation(
      quatFromEuler(q4(), ext, 'zxz'),
      quatFromEuler(q4(), [deg(60), deg(180), deg(35)], 'zxz'),
      1e-12,
    );
  });

  it('gimbalLockDistance is 1 far from lock and 0 at it', () => {
    expect(gimbalLockDistance([0.3, 0, 0.2], 'XYZ')).toBe(1);
    expect(gimbalLockDistance([0.3, Math.PI / 2, 0.2], 'XYZ')).toBeCloseTo(0, 15);
    expect(gimbalLockDistance([0.3, -Math.PI / 2, 0.2], 'zyx')).toBeCloseTo(0, 15);
    expect(gimbalLockDistance([0.3, Math.PI / 2, 0.2], 'ZXZ')).toBe(1);
    expect(gimbalLockDistance([0.3, 0, 0.2], 'ZXZ')).toBe(0);
    expect(gimbalLockDistance([0.3, Math.PI, 0.2], 'yzy')).toBeCloseTo(0, 15);
    expect(gimbalLockDistance([0, Math.PI / 3, 0], 'XYZ')).toBeCloseTo(0.5, 15);
  });
});

describe('the lecture’s own numbers', () => {
  it('Rx(90°) Ry(90°) ≠ Ry(90°) Rx(90°), with the correct products (erratum 2)', () => {
    const xy = matrixProduct(Rx(deg(90)), Ry(deg(90)));
    const yx = matrixProduct(Ry(deg(90)), Rx(deg(90)));
    expectClose(
      xy,
      fromRows([
        [0, 0, 1],
        [1, 0, 0],
        [0, 1, 0],
      ]),
      1e-15,
    );
    expectClose(
      yx,
      fromRows([
        [0, 1, 0],
        [0, 0, -1],
        [-1, 0, 0],
      ]),
      1e-15,
    );
    // The same products as Euler conventions: intrinsic XY(Z = 0) and YX(Z = 0).
    expectClose(mat3FromEuler(m9(), [deg(90), deg(90), 0], 'XYZ'), xy, 1e-15);
    expectClose(mat3FromEuler(m9(), [deg(90), deg(90), 0], 'YXZ'), yx, 1e-15);
  });

  it('Ry(180°) Rx(180°) = Rz(180°)', () => {
    const product = matrixProduct(Ry(deg(180)), Rx(deg(180)));
    expectClose(product, Rz(deg(180)), 1e-15);
    expectClose(
      product,
      fromRows([
        [-1, 0, 0],
        [0, -1, 0],
        [0, 0, 1],
      ]),
      1e-15,
    );
    const viaEuler = quatFromEuler(q4(), [deg(180), deg(180), 0], 'YXZ');
    expect(sameRotation(viaEuler, quatFromEuler(q4(), [0, 0, deg(180)], 'XYZ'), 1e-15)).toBe(true);
  });

  it('Z-X-Z with β = 0 is Rz(α + γ)', () => {
    fc.assert(
      fc.property(angle(), angle(), (alpha, gamma) => {
        expectClose(mat3FromEuler(m9(), [alpha, 0, gamma], 'ZXZ'), Rz(alpha + gamma), 1e-14);
      }),
      RUNS,
    );
  });

  it('X-Y-Z with β = π/2 is the slide’s matrix, a function of α + γ only', () => {
    fc.assert(
      fc.property(angle(), angle(), (alpha, gamma) => {
        const s = Math.sin(alpha + gamma),
          c = Math.cos(alpha + gamma);
        const slide = fromRows([
          [0, 0, 1],
          [s, c, 0],
          [-c, s, 0],
        ]);
        expectClose(mat3FromEuler(m9(), [alpha, Math.PI / 2, gamma], 'XYZ'), slide, 1e-14);
      }),
      RUNS,
    );
  });
});

describe('wrapAngle', () => {
  it('moves any finite angle into [−π, π] without changing it modulo 2π', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e4, max: 1e4, noNaN: true }), (a) => {
        const w = wrapAngle(a);
        expect(Math.abs(w)).toBeLessThanOrEqual(Math.PI);
        expect(Math.cos(w)).toBeCloseTo(Math.cos(a), 9);
        expect(Math.sin(w)).toBeCloseTo(Math.sin(a), 9);
      }),
      RUNS,
    );
  });
});

describe('quatFromEulerPartial and oppositeReading', () => {
  it('ends at quatFromEuler and starts at the identity, in every convention', () => {
    fc.assert(
      fc.property(sequence(), fc.tuple(angle(), angle(), angle()), (seq, angles) => {
        const whole = quatFromEuler(q4(), angles, seq);
        expectSameRotation(quatFromEulerPartial(q4(), angles, seq, 3), whole);
        expectSameRotation(quatFromEulerPartial(q4(), angles, seq, 7), whole);
        expectSameRotation(quatFromEulerPartial(q4(), angles, seq, 0), [0, 0, 0, 1]);
      }),
      RUNS,
    );
  });

  it('after one and a half steps, has turned the first angle and half the second', () => {
    const angles = [deg(30), deg(50), deg(-70)] as const;
    const first = quatFromEuler(q4(), [angles[0], 0, 0], 'XYZ');
    const half = quatFromEuler(q4(), [angles[0], angles[1] / 2, 0], 'XYZ');
    expectSameRotation(quatFromEulerPartial(q4(), angles, 'XYZ', 1), first);
    expectSameRotation(quatFromEulerPartial(q4(), angles, 'XYZ', 1.5), half);
    // Extrinsic: the second turn is about the world's y, so it multiplies on the left.
    const worldHalf = quatFromEuler(q4(), [angles[0], angles[1] / 2, 0], 'xyz');
    expectSameRotation(quatFromEulerPartial(q4(), angles, 'xyz', 1.5), worldHalf);
  });

  it('reads intrinsic ABC (a, b, c) as extrinsic cba (c, b, a), and back', () => {
    expect(oppositeReading('XYZ')).toBe('zyx');
    expect(oppositeReading('zxz')).toBe('ZXZ');
    fc.assert(
      fc.property(sequence(), fc.tuple(angle(), angle(), angle()), (seq, [a, b, c]) => {
        const other = oppositeReading(seq);
        expect(oppositeReading(other)).toBe(seq);
        expectSameRotation(
          quatFromEuler(q4(), [c, b, a], other),
          quatFromEuler(q4(), [a, b, c], seq),
        );
      }),
      RUNS,
    );
  });
});
