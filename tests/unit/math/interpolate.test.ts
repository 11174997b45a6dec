import fc from 'fast-check';
import type { quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  angle4D,
  angularVelocity,
  conjugate,
  createQuatSpline,
  dot4,
  hamilton,
  lerp4,
  nlerp,
  quatExp,
  quatFromAxisAngle,
  quatLength,
  quatPow,
  sampleQuatSpline,
  slerp,
  squad,
  squadControlPoint,
  type QuatSpline,
  type SplineKind,
} from '../../../src/math';
import reference from '../../fixtures/scipy-rotations.json';
import { allFinite, expectClose, expectSameRotation, q, RUNS, unitQuat } from './helpers';

const q4 = () => new Float64Array(4);
const v3 = () => new Float64Array(3);
const unitT = () => fc.double({ min: 0, max: 1, noNaN: true });
const negate = (a: ArrayLike<number>) => Float64Array.from(a, (c) => -c);

describe('slerp', () => {
  it('matches SciPy’s Slerp (short path)', () => {
    for (const row of reference.slerp) {
      expectSameRotation(slerp(q4(), row.a, row.b, row.t), row.quat, 1e-12);
    }
  });

  it('is a (a⁻¹ b)^t on the short arc, unit, at constant speed', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), unitT(), (a, b, t) => {
        const near = dot4(a, b) < 0 ? negate(b) : b;
        const result = slerp(q4(), a, b, t);
        expect(quatLength(result)).toBeCloseTo(1, 14);
        const power = hamilton(q4(), a, quatPow(q4(), hamilton(q4(), conjugate(q4(), a), near), t));
        expectClose(result, power, 1e-9);
        expect(angle4D(a, result)).toBeCloseTo(t * angle4D(a, near), 9);
      }),
      RUNS,
    );
  });

  it('on the direct path never negates: it can take the long arc', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), unitT(), (a, b, t) => {
        const result = slerp(q4(), a, b, t, 'direct');
        expect(quatLength(result)).toBeCloseTo(1, 14);
        expect(angle4D(a, result)).toBeCloseTo(t * angle4D(a, b), 7);
      }),
      RUNS,
    );
    const a = q(0, 0, 0, 1);
    const b = quatFromAxisAngle(q4(), [0, 0, 1], (3 * Math.PI) / 2); // dot < 0
    expect(dot4(a, b)).toBeLessThan(0);
    const half = slerp(q4(), a, b, 0.5, 'direct');
    expectClose(half, quatFromAxisAngle(q4(), [0, 0, 1], (3 * Math.PI) / 4), 1e-12);
    const short = slerp(q4(), a, b, 0.5);
    expectSameRotation(short, quatFromAxisAngle(q4(), [0, 0, 1], -Math.PI / 4), 1e-12);
  });

  describe('edge cases', () => {
    const a = quatFromAxisAngle(q4(), [1, 2, 3], 0.8);

    it('a == b gives a for every t', () => {
      for (const t of [0, 0.3, 0.5, 1, 1.5]) expectClose(slerp(q4(), a, a, t), a, 1e-15);
    });

    it('a == −b on the short path stays at a (it is one orientation)', () => {
      for (const t of [0, 0.5, 1]) expectSameRotation(slerp(q4(), a, negate(a), t), a, 1e-15);
    });

    it('a == −b on the direct path turns a full 360° through a unit perpendicular, no NaN', () => {
      const b = negate(a);
      for (const t of [0, 0.25, 0.5, 0.75, 1]) {
        const r = slerp(q4(), a, b, t, 'direct');
        expect(quatLength(r)).toBeCloseTo(1, 14);
        expect(angle4D(a, r)).toBeCloseTo(t * Math.PI, 12);
      }
      expectClose(slerp(q4(), a, b, 1, 'direct'), b, 1e-12);
    });

    it('a 180° rotation apart (a·b = 0) is fine', () => {
      const b = hamilton(q4(), quatFromAxisAngle(q4(), [0, 1, 0], Math.PI), a);
      expect(dot4(a, b)).toBeCloseTo(0, 15);
      const mid = slerp(q4(), a, b, 0.5);
      expect(angle4D(a, mid)).toBeCloseTo(Math.PI / 4, 14);
    });

    it('nearly equal keys stay unit and between the keys', () => {
      for (const gap of [1e-7, 1e-10, 1e-14]) {
        const b = hamilton(q4(), quatFromAxisAngle(q4(), [0, 0, 1], gap), a);
        const mid = slerp(q4(), a, b, 0.5);
        expect(quatLength(mid)).toBeCloseTo(1, 15);
        expect(allFinite(mid)).toBe(true);
        expectClose(mid, hamilton(q4(), quatFromAxisAngle(q4(), [0, 0, 1], gap / 2), a), 1e-15);
      }
    });

    it('nearly opposite keys on the direct path stay unit', () => {
      const b = negate(hamilton(q4(), quatFromAxisAngle(q4(), [0, 0, 1], 1e-9), a));
      const mid = slerp(q4(), a, b, 0.5, 'direct');
      expect(quatLength(mid)).toBeCloseTo(1, 14);
      expect(angle4D(a, mid)).toBeCloseTo(Math.PI / 2, 8);
    });
  });
});

describe('lerp4 and nlerp', () => {
  it('lerp4 is the raw straight line: its midpoint is shorter than 1 by cos(Ω/2)', () => {
    const a = q(0, 0, 0, 1);
    const b = quatFromAxisAngle(q4(), [1, 0, 0], Math.PI / 2); // 4D angle Ω = π/4
    const mid = lerp4(q4(), a, b, 0.5);
    expect(quatLength(mid)).toBeCloseTo(Math.cos(Math.PI / 8), 14);
    expectClose(lerp4(q4(), a, b, 0), a);
    expectClose(lerp4(q4(), a, b, 1), b);
  });

  it('nlerp follows slerp’s arc (same points, other speed), unit', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), unitT(), (a, b, t) => {
        const n = nlerp(q4(), a, b, t);
        expect(quatLength(n)).toBeCloseTo(1, 14);
        // The same point as slerp at the parameter that reaches it.
        const near = dot4(a, b) < 0 ? negate(b) : b;
        const omega = angle4D(a, near);
        if (omega > 1e-6) {
          const s = angle4D(a, n) / omega;
          expectClose(slerp(q4(), a, b, s), n, 1e-7);
        }
      }),
      RUNS,
    );
  });

  it('nlerp through zero (opposite keys on the direct path at t = ½) gives the identity', () => {
    const a = quatFromAxisAngle(q4(), [1, 0, 0], 1);
    expectClose(nlerp(q4(), a, negate(a), 0.5, 'direct'), [0, 0, 0, 1]);
  });
});

/** Keys spread over several axes, for the spline tests. */
function sampleKeys(): Float64Array[] {
  return [
    quatFromAxisAngle(q4(), [0, 0, 1], 0),
    quatFromAxisAngle(q4(), [1, 0, 0], 1.2),
    quatFromAxisAngle(q4(), [0, 1, 1], 2.0),
    quatFromAxisAngle(q4(), [1, -1, 0.5], 2.6),
    quatFromAxisAngle(q4(), [0.2, 1, 0], -1.0),
  ] as Float64Array[];
}

/** |ω(t + δ) − ω(t − δ)| / |ω(t − δ)|: tends to 0 with δ where ω is continuous at t. */
function relativeJump(spline: QuatSpline, time: number, kind: SplineKind, delta: number): number {
  const sample = (out: quat, t: number) => sampleQuatSpline(out, spline, t, kind);
  const left = angularVelocity(v3(), sample, time - delta, 1e-7);
  const right = angularVelocity(v3(), sample, time + delta, 1e-7);
  const jump = Math.hypot(left[0]! - right[0]!, left[1]! - right[1]!, left[2]! - right[2]!);
  return jump / Math.hypot(...left);
}

describe('SQUAD and the spline', () => {
  it('a control point of evenly spaced keys on one great circle is the key itself', () => {
    const axis = [1, 2, -1];
    const prev = quatFromAxisAngle(q4(), axis, 0.2);
    const key = quatFromAxisAngle(q4(), axis, 0.7);
    const next = quatFromAxisAngle(q4(), axis, 1.2);
    expectClose(squadControlPoint(q4(), prev, key, next), key, 1e-14);
  });

  it('squad starts at q0 and ends at q1', () => {
    const [k0, k1, k2, k3] = sampleKeys() as [
      Float64Array,
      Float64Array,
      Float64Array,
      Float64Array,
    ];
    const s1 = squadControlPoint(q4(), k0, k1, k2);
    const s2 = squadControlPoint(q4(), k1, k2, k3);
    expectClose(squad(q4(), k1, s1, s2, k2, 0), k1, 1e-14);
    expectClose(squad(q4(), k1, s1, s2, k2, 1), k2, 1e-14);
  });

  for (const times of [undefined, [0, 0.5, 2, 2.4, 4]]) {
    const label = times ? 'uneven key times' : 'default key times';

    it(`passes through every key (${label})`, () => {
      const keys = sampleKeys();
      const spline = createQuatSpline(keys, times);
      keys.forEach((key, i) => {
        const t = times ? times[i]! : i;
        for (const kind of ['squad', 'slerp'] as const) {
          expectSameRotation(sampleQuatSpline(q4(), spline, t, kind), key, 1e-12);
        }
      });
    });

    it(`SQUAD’s angular velocity is continuous at inner keys, piecewise slerp’s jumps (${label})`, () => {
      const spline = createQuatSpline(sampleKeys(), times);
      for (let i = 1; i < spline.times.length - 1; i++) {
        const t = spline.times[i]!;
        // Continuous: the jump shrinks with δ, tenfold for δ ten times smaller.
        const smooth = relativeJump(spline, t, 'squad', 1e-4);
        const smoother = relativeJump(spline, t, 'squad', 1e-5);
        expect(smooth).toBeLessThan(1e-2);
        expect(smoother).toBeLessThan(1e-3);
        expect(smoother / smooth).toBeLessThan(0.2);
        // A jump: the same size however close to the key.
        const piecewise = relativeJump(spline, t, 'slerp', 1e-4);
        expect(piecewise).toBeGreaterThan(0.1);
        expect(relativeJump(spline, t, 'slerp', 1e-5) / piecewise).toBeGreaterThan(0.9);
      }
    });
  }

  it('aligns keys given with mixed signs, so each segment takes the short arc', () => {
    const keys = sampleKeys();
    const flipped = keys.map((k, i) => (i % 2 ? negate(k) : k));
    const a = createQuatSpline(keys);
    const b = createQuatSpline(flipped);
    for (let t = 0; t <= 4; t += 0.125) {
      expectSameRotation(sampleQuatSpline(q4(), b, t), sampleQuatSpline(q4(), a, t), 1e-12);
    }
  });

  it('clamps times outside the keys and refuses bad input', () => {
    const keys = sampleKeys();
    const spline = createQuatSpline(keys);
    expectSameRotation(sampleQuatSpline(q4(), spline, -5), keys[0]!, 1e-15);
    expectSameRotation(sampleQuatSpline(q4(), spline, 99), keys[4]!, 1e-12);
    expect(() => createQuatSpline(keys.slice(0, 1))).toThrow(RangeError);
    expect(() => createQuatSpline(keys, [0, 1, 1, 2, 3])).toThrow(RangeError);
    expect(() => createQuatSpline(keys, [0, 1, 2])).toThrow(RangeError);
    expect(() => createQuatSpline(keys, [0, 1, NaN, 2, 3])).toThrow(RangeError);
  });

  it('two keys make SQUAD the same as slerp', () => {
    const keys = sampleKeys().slice(1, 3);
    const spline = createQuatSpline(keys);
    for (const t of [0.1, 0.5, 0.9]) {
      expectClose(
        sampleQuatSpline(q4(), spline, t, 'squad'),
        sampleQuatSpline(q4(), spline, t, 'slerp'),
        1e-12,
      );
    }
  });
});

describe('angularVelocity', () => {
  it('recovers a constant angular velocity ω from q(t) = exp(t ω / 2) q0', () => {
    const omega = [0.4, -1.3, 0.7];
    const start = quatFromAxisAngle(q4(), [1, 1, 1], 1);
    const sample = (out: quat, t: number) => {
      quatExp(out, q((t * omega[0]!) / 2, (t * omega[1]!) / 2, (t * omega[2]!) / 2, 0));
      return hamilton(out, out, start);
    };
    expectClose(angularVelocity(v3(), sample, 0.3), omega, 1e-7);
  });

  it('is blind to the sign of the samples', () => {
    const sample = (out: quat, t: number) => {
      quatFromAxisAngle(out, [0, 0, 1], 2 * t);
      if (t > 0.5) for (let i = 0; i < 4; i++) out[i] = -out[i]!;
      return out;
    };
    expectClose(angularVelocity(v3(), sample, 0.5), [0, 0, 2], 1e-6);
  });
});
