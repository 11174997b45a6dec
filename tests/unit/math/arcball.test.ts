import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  arcballOrientation,
  arcballPoint,
  arcballRotation,
  arcPoint,
  conjugate,
  constrainToAxis,
  constraintArcPoint,
  constraintAxes,
  hamilton,
  nearestConstraintAxis,
  quatFromAxisAngle,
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

describe('arcballOrientation', () => {
  const camera = quatFromAxisAngle(q4(), [0.3, -0.5, 0.8], 1.1);

  it('turns the start by the drag, its axis carried from view into world coordinates', () => {
    const start = quatFromAxisAngle(q4(), [1, 2, 3], 0.7);
    const from = arcballPoint(v3(), 0.1, 0.2);
    const to = arcballPoint(v3(), -0.4, 0.5);
    const viewTurn = arcballRotation(q4(), from, to);
    // The same turn seen from the world: C r C*.
    const worldTurn = hamilton(q4(), hamilton(q4(), camera, viewTurn), conjugate(q4(), camera));
    expectClose(
      arcballOrientation(q4(), start, camera, from, to),
      hamilton(q4(), worldTurn, start),
      1e-14,
    );
    // The ball's point under the cursor at the start turns twice as far as the arc dragged.
    const world = rotateVec3(v3(), camera, from);
    const moved = rotateVec3(v3(), worldTurn, world);
    expect(Math.acos(Math.min(1, dot3(world, moved)))).toBeCloseTo(
      2 * Math.acos(dot3(from, to)),
      12,
    );
  });

  it('comes back to the start, exactly, when the drag comes back to where it began', () => {
    fc.assert(
      fc.property(screen(), screen(), screen(), screen(), (x0, y0, x1, y1) => {
        const start = quatFromAxisAngle(q4(), [x0, 1, y1], x1);
        const p0 = arcballPoint(v3(), x0, y0);
        const out = arcballOrientation(q4(), start, camera, p0, arcballPoint(v3(), x1, y1));
        expect(Math.hypot(...out)).toBeCloseTo(1, 14);
        // Back at p0 (the drag is always measured from its start): the start again.
        expectClose(arcballOrientation(q4(), start, camera, p0, p0), start, 1e-15);
      }),
      RUNS,
    );
  });

  it('turns 360° for a drag across the whole ball: q = −1 times the start', () => {
    const start = quatFromAxisAngle(q4(), [0, 0, 1], 0.4);
    const out = arcballOrientation(
      q4(),
      start,
      camera,
      arcballPoint(v3(), -1, 0),
      arcballPoint(v3(), 1, 0),
    );
    expectClose(
      out,
      Array.from(start, (c) => -c),
      1e-15,
    );
  });
});

describe('constraintAxes', () => {
  const camera = quatFromAxisAngle(q4(), [0.3, -0.5, 0.8], 1.1);
  const body = quatFromAxisAngle(q4(), [-1, 0.2, 0.4], 2.2);
  const axes = () => [v3(), v3(), v3()] as const;

  it('gives the screen axes for the camera frame', () => {
    const out = constraintAxes(axes(), 'camera', camera, body);
    expectClose(out[0], [1, 0, 0]);
    expectClose(out[1], [0, 1, 0]);
    expectClose(out[2], [0, 0, 1]);
  });

  it('gives the world axes and the body axes as the camera sees them', () => {
    const world = constraintAxes(axes(), 'world', camera, body);
    const own = constraintAxes(axes(), 'body', camera, body);
    for (let i = 0; i < 3; i++) {
      const e = [0, 0, 0];
      e[i] = 1;
      // Back to world coordinates with C: eᵢ, and R eᵢ.
      expectClose(rotateVec3(v3(), camera, world[i]!), e, 1e-14);
      expectClose(rotateVec3(v3(), camera, own[i]!), rotateVec3(v3(), body, e), 1e-14);
    }
  });
});

describe('arcPoint', () => {
  it('walks the shorter great circle from a to b at a steady pace', () => {
    const a = arcballPoint(v3(), 0.2, -0.3);
    const b = arcballPoint(v3(), -0.6, 0.5);
    const total = Math.acos(dot3(a, b));
    expectClose(arcPoint(v3(), a, b, 0), a, 1e-15);
    expectClose(arcPoint(v3(), a, b, 1), b, 1e-15);
    const mid = arcPoint(v3(), a, b, 0.25);
    expect(Math.hypot(...mid)).toBeCloseTo(1, 15);
    expect(Math.acos(dot3(a, mid))).toBeCloseTo(total / 4, 14);
    expect(Math.acos(dot3(mid, b))).toBeCloseTo((3 * total) / 4, 14);
  });

  it('lerps for equal points and turns half a circle for opposite ones', () => {
    const a = arcballPoint(v3(), 0.3, 0.1);
    expectClose(arcPoint(v3(), a, a, 0.4), a, 1e-15);
    const half = arcPoint(v3(), [1, 0, 0], [-1, 0, 0], 0.5);
    expect(Math.hypot(...half)).toBeCloseTo(1, 15);
    expect(half[0]).toBeCloseTo(0, 15);
    expectClose(arcPoint(v3(), [0, 0, 1], [0, 0, -1], 1), [0, 0, -1], 1e-15);
  });
});

describe('constraintArcPoint', () => {
  it('runs over the front half of the circle perpendicular to the axis', () => {
    fc.assert(
      fc.property(screen(), screen(), fc.double({ min: 0, max: 1, noNaN: true }), (x, y, t) => {
        const front = arcballPoint(v3(), x, y);
        const axis = [front[0], front[1], -front[2]];
        const p = constraintArcPoint(v3(), axis, t);
        expect(Math.hypot(...p)).toBeCloseTo(1, 14);
        expect(dot3(p, axis)).toBeCloseTo(0, 11);
        expect(p[2]).toBeGreaterThanOrEqual(-1e-15);
      }),
      RUNS,
    );
    // Its ends are on the silhouette, its middle as far to the front as the circle goes.
    const axis = [0, Math.SQRT1_2, Math.SQRT1_2];
    expect(constraintArcPoint(v3(), axis, 0)[2]).toBeCloseTo(0, 15);
    expect(constraintArcPoint(v3(), axis, 1)[2]).toBeCloseTo(0, 15);
    expectClose(constraintArcPoint(v3(), axis, 0.5), [0, -Math.SQRT1_2, Math.SQRT1_2], 1e-15);
  });

  it('is the silhouette for the view axis', () => {
    expectClose(constraintArcPoint(v3(), [0, 0, 1], 0.25), [0, 1, 0], 1e-15);
  });
});

function dot3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
}
