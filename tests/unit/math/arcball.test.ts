import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  arcballPoint,
  arcballRotation,
  constrainToAxis,
  nearestConstraintAxis,
  rotateVec3,
} from '../../../src/math';
import { expectClose, RUNS } from './helpers';

const v3 = () => new Float64Array(3);
const q4 = () => new Float64Array(4);
const screen = () => fc.double({ min: -2, max: 2, noNaN: true });

describe('arcballPoint', () => {
  it('lifts a point inside the disc onto the front of the unit ball', () => {
    expectClose(arcballPoint(v3(), 0, 0), [0, 0, 1]);
    expectClose(arcballPoint(v3(), 0.6, 0), [0.6, 0, 0.8], 1e-15);
    fc.assert(
      fc.property(screen(), screen(), (x, y) => {
        const p = arcballPoint(v3(), x, y);
        expect(Math.hypot(...p)).toBeCloseTo(1, 14);
        expect(p[2]).toBeGreaterThanOrEqual(0);
      }),
      RUNS,
    );
  });

  it('puts a point outside the disc on the silhouette, in its direction', () => {
    expectClose(arcballPoint(v3(), 3, 4), [0.6, 0.8, 0], 1e-15);
  });
});

describe('arcballRotation', () => {
  it('turns by twice the arc, about from × to, and takes from along the arc', () => {
    const from = arcballPoint(v3(), 0, 0);
    const to = arcballPoint(v3(), Math.sin(0.3), 0); // 0.3 rad along the ball toward +x
    const r = arcballRotation(q4(), from, to);
    const angle = 2 * Math.atan2(Math.hypot(r[0]!, r[1]!, r[2]!), r[3]!);
    expect(angle).toBeCloseTo(0.6, 14);
    expectClose(
      [r[0]!, r[1]!, r[2]!].map((c) => c / Math.sin(0.3)),
      [0, 1, 0],
      1e-14,
    );
    // Twice the arc: `from` lands beyond `to`, at 0.6 rad.
    expectClose(rotateVec3(v3(), r, from), [Math.sin(0.6), 0, Math.cos(0.6)], 1e-14);
  });

  it('is unit for any two ball points and the identity for no movement', () => {
    fc.assert(
      fc.property(screen(), screen(), screen(), screen(), (x0, y0, x1, y1) => {
        const r = arcballRotation(q4(), arcballPoint(v3(), x0, y0), arcballPoint(v3(), x1, y1));
        expect(Math.hypot(...r)).toBeCloseTo(1, 14);
      }),
      RUNS,
    );
    const p = arcballPoint(v3(), 0.2, -0.4);
    expectClose(arcballRotation(q4(), p, p), [0, 0, 0, 1], 1e-15);
  });
});

describe('axis constraints', () => {
  it('constrain a point to the great circle perpendicular to the axis, on the front', () => {
    fc.assert(
      fc.property(screen(), screen(), (x, y) => {
        const axis = [0.6, 0, 0.8];
        const c = constrainToAxis(v3(), arcballPoint(v3(), x, y), axis);
        expect(Math.hypot(...c)).toBeCloseTo(1, 12);
        expect(c[0]! * axis[0]! + c[2]! * axis[2]!).toBeCloseTo(0, 12);
        expect(c[2]).toBeGreaterThanOrEqual(-1e-15);
      }),
      RUNS,
    );
  });

  it('a drag between constrained points turns about the axis only', () => {
    const axis = [0, 1, 0];
    const a = constrainToAxis(v3(), arcballPoint(v3(), 0.1, 0.5), axis);
    const b = constrainToAxis(v3(), arcballPoint(v3(), 0.5, -0.2), axis);
    const r = arcballRotation(q4(), a, b);
    expect(Math.abs(r[0]!) + Math.abs(r[2]!)).toBeLessThan(1e-14);
  });

  it('pick some point of the circle when the point lies on the axis', () => {
    expectClose(constrainToAxis(v3(), [0, 0, 1], [0, 0, 1]), [1, 0, 0]);
    const c = constrainToAxis(v3(), [1, 0, 0], [1, 0, 0]);
    expect(c[0]).toBeCloseTo(0, 15);
    expect(Math.hypot(...c)).toBeCloseTo(1, 15);
  });

  it('choose the axis whose circle passes nearest', () => {
    const axes = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ];
    // Near the top of the ball: the circle about x passes through it.
    expect(nearestConstraintAxis(arcballPoint(v3(), 0.02, 0.9), axes)).toBe(0);
    // Near the right edge: the circle about y.
    expect(nearestConstraintAxis(arcballPoint(v3(), 0.9, 0.02), axes)).toBe(1);
    // Near the silhouette at 45°: the circle about the view axis z.
    expect(nearestConstraintAxis(arcballPoint(v3(), 0.7, 0.7), axes)).toBe(2);
  });
});
