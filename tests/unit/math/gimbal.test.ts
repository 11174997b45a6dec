import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  AXIS_ORDERS,
  circleAbout,
  gimbalFrames,
  hamilton,
  lockAngle,
  lockSign,
  mat3FromEuler,
  nearestLockBeta,
  quatFromAxisAngle,
  quatFromEuler,
  ringAxis,
  ringHeldAxis,
  sameRotation,
  sequenceAxes,
  type AxisOrder,
} from '../../../src/math';
import { angle, expectClose, RUNS } from './helpers';

const frames = () => [new Float64Array(4), new Float64Array(4), new Float64Array(4)] as const;
const order = () => fc.constantFrom(...AXIS_ORDERS);
const deg = (d: number) => (d * Math.PI) / 180;

describe('gimbalFrames', () => {
  it('ends in the intrinsic Euler rotation of the same order', () => {
    fc.assert(
      fc.property(order(), angle(), angle(), angle(), (seq, a, b, c) => {
        const f = gimbalFrames(frames(), [a, b, c], seq);
        expect(sameRotation(f[2], quatFromEuler(new Float64Array(4), [a, b, c], seq))).toBe(true);
        // The outer ring's frame is the first elementary rotation alone.
        expect(sameRotation(f[0], quatFromEuler(new Float64Array(4), [a, 0, 0], seq))).toBe(true);
      }),
      RUNS,
    );
  });
});

describe('ringAxis', () => {
  it('is the axis the ring turns the model about, in the world', () => {
    // Changing ring k's angle by δ turns the whole model by δ about ring k's axis (in the world).
    fc.assert(
      fc.property(
        order(),
        angle(),
        angle(),
        angle(),
        angle(),
        fc.constantFrom(0, 1, 2),
        (seq, a, b, c, delta, ring) => {
          const f = gimbalFrames(frames(), [a, b, c], seq);
          const axis = ringAxis(new Float64Array(3), f, seq, ring as 0 | 1 | 2);
          const moved = [a, b, c];
          moved[ring] = (moved[ring] as number) + delta;
          const after = gimbalFrames(frames(), moved as [number, number, number], seq)[2];
          const turned = hamilton(
            new Float64Array(4),
            quatFromAxisAngle(new Float64Array(4), axis, delta),
            f[2],
          );
          expect(sameRotation(after, turned, 1e-9)).toBe(true);
        },
      ),
      RUNS,
    );
  });

  it('starts as the coordinate axes of the sequence', () => {
    const f = gimbalFrames(frames(), [0, 0, 0], 'ZYX');
    expectClose(ringAxis(new Float64Array(3), f, 'ZYX', 0), [0, 0, 1]);
    expectClose(ringAxis(new Float64Array(3), f, 'ZYX', 1), [0, 1, 0]);
    expectClose(ringAxis(new Float64Array(3), f, 'ZYX', 2), [1, 0, 0]);
  });
});

describe('ringHeldAxis', () => {
  it('is never the ring’s own axis, and makes a Tait–Bryan gimbal’s rings perpendicular', () => {
    for (const seq of AXIS_ORDERS) {
      const axes = sequenceAxes(seq);
      for (const ring of [0, 1, 2] as const) expect(ringHeldAxis(seq, ring)).not.toBe(axes[ring]);
    }
    // XYZ: planes (X, Y), (Y, Z), (Z, X): normals Z, X, Y, all different.
    expect([0, 1, 2].map((k) => ringHeldAxis('XYZ', k as 0 | 1 | 2))).toEqual([1, 2, 0]);
  });
});

describe('lockAngle', () => {
  it('is 0 at the lock of each of the slide’s cases and π/2 far from it', () => {
    expect(lockAngle([0.3, deg(90), 0.2], 'XYZ')).toBeCloseTo(0, 12);
    expect(lockAngle([0.3, deg(-90), 0.2], 'XYZ')).toBeCloseTo(0, 12);
    expect(lockAngle([0.3, 0, 0.2], 'XYZ')).toBeCloseTo(Math.PI / 2, 12);
    expect(lockAngle([0.3, 0, 0.2], 'ZXZ')).toBeCloseTo(0, 12);
    expect(lockAngle([0.3, Math.PI, 0.2], 'ZXZ')).toBeCloseTo(0, 12);
    expect(lockAngle([0.3, deg(90), 0.2], 'ZXZ')).toBeCloseTo(Math.PI / 2, 12);
  });

  it('is |π/2 − |β|| for Tait–Bryan orders and min(|β|, π − |β|) for proper Euler ones', () => {
    fc.assert(
      fc.property(order(), angle(), angle(), angle(), (seq, a, b, c) => {
        const proper = seq[0] === seq[2];
        const expected = proper
          ? Math.min(Math.abs(b), Math.PI - Math.abs(b))
          : Math.abs(Math.PI / 2 - Math.abs(b));
        expect(lockAngle([a, b, c], seq)).toBeCloseTo(expected, 9);
      }),
      RUNS,
    );
  });
});

describe('lockSign and nearestLockBeta', () => {
  it('at every lock, only α + γ (sign +1) or α − γ (sign −1) matters', () => {
    fc.assert(
      fc.property(order(), angle(), angle(), angle(), angle(), (seq, a, b, c, delta) => {
        const beta = nearestLockBeta(b, seq);
        expect(lockAngle([a, beta, c], seq)).toBeLessThan(1e-12);
        const sign = lockSign([a, beta, c], seq);
        const byAlpha = quatFromEuler(new Float64Array(4), [a + delta, beta, c], seq);
        const byGamma = quatFromEuler(new Float64Array(4), [a, beta, c + sign * delta], seq);
        expect(sameRotation(byAlpha, byGamma, 1e-9)).toBe(true);
      }),
      RUNS,
    );
  });

  it('names the slide’s signs', () => {
    expect(lockSign([0, deg(90), 0], 'XYZ')).toBe(1);
    expect(lockSign([0, deg(-90), 0], 'XYZ')).toBe(-1);
    expect(lockSign([0, 0, 0], 'ZXZ')).toBe(1);
    expect(lockSign([0, Math.PI, 0], 'ZXZ')).toBe(-1);
  });

  it('picks the nearest lock', () => {
    const cases: [AxisOrder, number, number][] = [
      ['XYZ', 0, Math.PI / 2],
      ['XYZ', -0.1, -Math.PI / 2],
      ['ZYX', 3, Math.PI / 2],
      ['ZXZ', 0.4, 0],
      ['ZXZ', 2, Math.PI],
      ['ZXZ', -2, -Math.PI],
    ];
    for (const [seq, b, lock] of cases) expect(nearestLockBeta(b, seq)).toBe(lock);
  });

  it('gives the slide’s locked matrices (column vectors)', () => {
    const [a, c] = [0.7, -0.3];
    const s = a + c;
    const rows = (m: ArrayLike<number>) =>
      [0, 1, 2].flatMap((r) => [m[r] as number, m[3 + r] as number, m[6 + r] as number]);
    // X-Y-Z at β = π/2: [[0, 0, 1], [sin s, cos s, 0], [−cos s, sin s, 0]].
    expectClose(rows(mat3FromEuler(new Float64Array(9), [a, Math.PI / 2, c], 'XYZ')), [
      0,
      0,
      1,
      Math.sin(s),
      Math.cos(s),
      0,
      -Math.cos(s),
      Math.sin(s),
      0,
    ]);
    // Z-X-Z at β = 0: Rz(α + γ).
    expectClose(rows(mat3FromEuler(new Float64Array(9), [a, 0, c], 'ZXZ')), [
      Math.cos(s),
      -Math.sin(s),
      0,
      Math.sin(s),
      Math.cos(s),
      0,
      0,
      0,
      1,
    ]);
  });
});

describe('circleAbout', () => {
  it('finds the centre on the axis and the radius of the turning point', () => {
    const centre = new Float64Array(3);
    expect(circleAbout(centre, [1, 2, 3], [0, 0, 1])).toBeCloseTo(Math.sqrt(5), 12);
    expectClose(centre, [0, 0, 3]);
    expect(circleAbout(centre, [0, 0, 2], [0, 0, 1])).toBe(0);
  });
});
