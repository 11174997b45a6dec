import fc from 'fast-check';
import type { quat } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  AXIS_ORDERS,
  hamilton,
  quatFromAxisAngle,
  quatFromEuler,
  randomUnitQuat,
  rotateVec3,
  rotationAngleBetween,
  sameRotation,
  seededRandom,
  type EulerSequence,
} from '../../../../src/math';
import {
  closestToLock,
  eulerLerp,
  eulerPath,
  planeDistance,
  rotationLength,
  slerpAxis,
  slerpPath,
  sphericalLength,
  tracePoint,
  type AngleWrap,
} from '../../../../src/slides/euler-interpolation/paths';
import { unitQuat } from '../../math/helpers';

const deg = (d: number) => (d * Math.PI) / 180;
const ypr = (y: number, p: number, r: number) =>
  quatFromEuler(new Float64Array(4), [deg(y), deg(p), deg(r)], 'ZYX');
const q4 = () => new Float64Array(4);
const A = ypr(-25, 35, 0);
const B = ypr(-95, -10, -125);

describe('Euler interpolation', () => {
  it.each(AXIS_ORDERS.flatMap((seq) => [`${seq} short`, `${seq} raw`]))(
    '%s starts at A and ends at B',
    (name) => {
      const [seq, wrap] = name.split(' ') as [EulerSequence, AngleWrap];
      const path = eulerPath(eulerLerp(A, B, seq, wrap));
      expect(sameRotation(path(q4(), 0), A, 1e-9)).toBe(true);
      expect(sameRotation(path(q4(), 1), B, 1e-9)).toBe(true);
    },
  );

  it('takes the short way round across ±180°, or the numbers as they are', () => {
    const a = ypr(160, 10, 0);
    const b = ypr(-150, 30, 20);
    expect(eulerLerp(a, b, 'ZYX', 'short').delta[0]).toBeCloseTo(deg(50), 9);
    expect(eulerLerp(a, b, 'ZYX', 'raw').delta[0]).toBeCloseTo(deg(-310), 9);
    for (const seq of AXIS_ORDERS)
      for (const change of eulerLerp(a, b, seq, 'short').delta)
        expect(Math.abs(change)).toBeLessThanOrEqual(Math.PI);
  });

  it('gives a different middle for each sequence of the demo', () => {
    const shown = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'YXY', 'ZXZ'] as const;
    const noses = shown.map((seq) =>
      rotateVec3(
        new Float64Array(3),
        eulerPath(eulerLerp(A, B, seq, 'short'))(q4(), 0.5),
        [1, 0, 0],
      ),
    );
    const slerpNose = rotateVec3(new Float64Array(3), slerpPath(A, B)(q4(), 0.5), [1, 0, 0]);
    for (const [i, p] of [...noses, slerpNose].entries())
      for (const [j, r] of [...noses, slerpNose].entries())
        if (i < j)
          expect(Math.hypot(p[0]! - r[0]!, p[1]! - r[1]!, p[2]! - r[2]!)).toBeGreaterThan(0.01);
  });

  it('draws the same path for intrinsic XYZ and extrinsic zyx, and for XYX and XZX (short mode)', () => {
    const pairs: [EulerSequence, EulerSequence][] = [
      ['XYZ', 'zyx'],
      ['ZYX', 'xyz'],
      ['XYX', 'XZX'],
      ['YXY', 'YZY'],
      ['ZXZ', 'ZYZ'],
    ];
    for (const [one, other] of pairs) {
      const p = eulerPath(eulerLerp(A, B, one, 'short'));
      const r = eulerPath(eulerLerp(A, B, other, 'short'));
      for (let i = 0; i <= 16; i++)
        expect(sameRotation(p(q4(), i / 16), r(q4(), i / 16), 1e-9)).toBe(true);
    }
  });

  // What the slide's note says of XZX, YZY and ZYZ beside XYX, YXY and ZXZ.
  const samePath = (
    a: quat,
    b: quat,
    one: EulerSequence,
    other: EulerSequence,
    wrap: AngleWrap,
  ) => {
    const p = eulerPath(eulerLerp(a, b, one, wrap));
    const r = eulerPath(eulerLerp(a, b, other, wrap));
    return Array.from({ length: 17 }, (_, i) => i / 16).every((t) =>
      sameRotation(p(q4(), t), r(q4(), t), 1e-9),
    );
  };

  it('parts XYX from XZX when the numbers are interpolated as they are, but never zyx from XYZ', () => {
    // The starting example: XYX's first angle goes −31° → −100°, XZX's −121° → 170° (the long way).
    expect(samePath(A, B, 'XYX', 'XZX', 'raw')).toBe(false);
    expect(samePath(A, B, 'ZXZ', 'ZYZ', 'raw')).toBe(false);
    // About 6 in 10 random pairs part; the reversed extrinsic sequence never does.
    const random = seededRandom(7);
    let parted = 0;
    for (let k = 0; k < 200; k++) {
      const a = randomUnitQuat(q4(), random);
      const b = randomUnitQuat(q4(), random);
      if (!samePath(a, b, 'ZXZ', 'ZYZ', 'raw')) parted++;
      expect(samePath(a, b, 'XYZ', 'zyx', 'raw')).toBe(true);
      expect(samePath(a, b, 'ZXZ', 'ZYZ', 'short')).toBe(true);
    }
    expect(parted / 200).toBeGreaterThan(0.5);
    expect(parted / 200).toBeLessThan(0.7);
  });

  it('can part XYX from XZX in both modes when an end is at their lock (the identity)', () => {
    const identity = ypr(0, 0, 0);
    for (const wrap of ['short', 'raw'] as const) {
      // "Yaw only" and "Half a roll" start at the identity, where only a sum of outer angles counts.
      expect(samePath(identity, ypr(120, 0, 0), 'XYX', 'XZX', wrap)).toBe(false);
      expect(samePath(identity, ypr(0, 0, 170), 'ZXZ', 'ZYZ', wrap)).toBe(false);
    }
  });
});

describe('slerp', () => {
  it('keeps the nose in one plane perpendicular to its fixed axis', () => {
    const axis = new Float64Array(3);
    slerpAxis(axis, A, B);
    const points = tracePoint(slerpPath(A, B), [1, 0, 0], 257);
    const height = axis[0]! * points[0]! + axis[1]! * points[1]! + axis[2]! * points[2]!;
    expect(planeDistance(points, axis, height)).toBeLessThan(1e-12);
    // Here the nose is not perpendicular to the axis: a small circle, not a great one.
    expect(Math.abs(height)).toBeGreaterThan(0.1);
  });

  it('moves a nose perpendicular to its axis along a great circle (a plane through the origin)', () => {
    const greatCircleGap = (a: quat, b: quat) => {
      const axis = new Float64Array(3);
      slerpAxis(axis, a, b);
      return planeDistance(tracePoint(slerpPath(a, b), [1, 0, 0], 257), axis, 0);
    };
    // Yaw only: about Z, perpendicular to a level nose.
    expect(greatCircleGap(ypr(0, 0, 0), ypr(120, 0, 0))).toBeLessThan(1e-12);
    // Any orientation turned about one of its own axes perpendicular to the nose.
    fc.assert(
      fc.property(
        unitQuat(),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.01, max: 3, noNaN: true }),
        (a, tilt, angle) => {
          const b = hamilton(
            q4(),
            a,
            quatFromAxisAngle(q4(), [0, Math.cos(tilt), Math.sin(tilt)], angle),
          );
          expect(greatCircleGap(a, b)).toBeLessThan(1e-6);
        },
      ),
      { numRuns: 200 },
    );
    // Pitching over the top: a great circle of 40° through the pole.
    const a = ypr(20, -70, 0);
    const b = ypr(20, -110, 0);
    expect(greatCircleGap(a, b)).toBeLessThan(1e-12);
    expect(sphericalLength(tracePoint(slerpPath(a, b), [1, 0, 0], 257))).toBeCloseTo(deg(40), 9);
  });

  it('turns exactly the angle between its ends, and no Euler path turns less', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (a, b) => {
        const least = rotationAngleBetween(a, b);
        expect(rotationLength(slerpPath(a, b), 64)).toBeCloseTo(least, 9);
        for (const seq of ['XYZ', 'ZYX', 'ZXZ'] as const)
          expect(
            rotationLength(eulerPath(eulerLerp(a, b, seq, 'short')), 64),
          ).toBeGreaterThanOrEqual(least - 1e-9);
      }),
      { numRuns: 200 },
    );
  });
});

describe('lengths and the lock', () => {
  it('measures a quarter of a great circle as π/2', () => {
    const points = new Float64Array(3 * 91);
    for (let i = 0; i <= 90; i++) points.set([Math.cos(deg(i)), Math.sin(deg(i)), 0], 3 * i);
    expect(sphericalLength(points)).toBeCloseTo(Math.PI / 2, 12);
    // The radius does not matter: the length is the angle swept.
    expect(sphericalLength(points.map((c) => 3 * c))).toBeCloseTo(Math.PI / 2, 12);
  });

  it('says how close the middle angle comes to gimbal lock', () => {
    // ZYX (Tait–Bryan) locks at β = ±90°; ZXZ (proper) at β = 0 and 180°.
    const lerp = (seq: EulerSequence, from: number, change: number) => ({
      sequence: seq,
      start: Float64Array.of(0, deg(from), 0),
      delta: Float64Array.of(0, deg(change), 0),
    });
    expect(closestToLock(lerp('ZYX', 10, 30))).toBeCloseTo(Math.cos(deg(40)), 12);
    expect(closestToLock(lerp('ZYX', 80, 20))).toBe(0);
    expect(closestToLock(lerp('ZYX', -60, -10))).toBeCloseTo(Math.cos(deg(70)), 12);
    expect(closestToLock(lerp('ZXZ', 30, 100))).toBeCloseTo(Math.sin(deg(30)), 12);
    expect(closestToLock(lerp('ZXZ', 170, -160))).toBeCloseTo(Math.sin(deg(10)), 12);
    expect(closestToLock(lerp('ZXZ', 0, 40))).toBe(0);
  });

  it('finds the near-lock preset near the lock in ZYX', () => {
    const lerp = eulerLerp(ypr(20, -70, 0), ypr(-150, -70, -170), 'ZYX', 'short');
    expect(closestToLock(lerp)).toBeLessThan(0.4);
  });
});
