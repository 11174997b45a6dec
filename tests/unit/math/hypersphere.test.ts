import { describe, expect, it } from 'vitest';
import {
  clipToBall,
  dot4,
  greatArcBetween,
  greatCirclePoint,
  hamilton,
  projectGreatArc,
  quatFromAxisAngle,
  scalarAtProjectedRadius,
  stereographicProjection,
  tangentAlongAxis,
} from '../../../src/math';
import { expectClose } from './helpers';

const deg = (d: number) => (d * Math.PI) / 180;
const q4 = () => new Float64Array(4);
const v3 = () => new Float64Array(3);
const axis = [2 / 3, 1 / 3, 2 / 3] as const;

describe('tangentAlongAxis', () => {
  it('walks exp(s u) q: the circle point at s is the rotation by 2s about u applied after q', () => {
    const q = quatFromAxisAngle(q4(), [0, 0, 1], deg(70));
    const tangent = tangentAlongAxis(q4(), q, axis);
    expect(dot4(tangent, q)).toBeCloseTo(0, 14);
    expect(Math.hypot(...tangent)).toBeCloseTo(1, 14);
    for (const s of [deg(10), deg(90), deg(180), deg(300)]) {
      const expected = hamilton(q4(), quatFromAxisAngle(q4(), axis, 2 * s), q);
      expectClose(greatCirclePoint(q4(), q, tangent, s), expected, 1e-14);
    }
  });

  it('reaches −q after 180° of 4D distance and q again after 360°', () => {
    const q = quatFromAxisAngle(q4(), axis, deg(140));
    const tangent = tangentAlongAxis(q4(), q, [1, 0, 0]);
    expectClose(greatCirclePoint(q4(), q, tangent, Math.PI), [-q[0]!, -q[1]!, -q[2]!, -q[3]!]);
    expectClose(greatCirclePoint(q4(), q, tangent, 2 * Math.PI), q);
  });
});

describe('greatArcBetween', () => {
  it('gives the angle and a tangent that lands on b', () => {
    const a = quatFromAxisAngle(q4(), [0, 0, 1], deg(40));
    const b = quatFromAxisAngle(q4(), axis, deg(200));
    const tangent = q4();
    const omega = greatArcBetween(tangent, a, b);
    expect(omega).toBeCloseTo(Math.acos(dot4(a, b)), 12);
    expectClose(greatCirclePoint(q4(), a, tangent, omega), b, 1e-12);
  });

  it('stays unit and perpendicular for b = a and b = −a (no NaN)', () => {
    const a = quatFromAxisAngle(q4(), axis, deg(30));
    for (const sign of [1, -1]) {
      const b = Float64Array.from(a, (c) => sign * c);
      const tangent = q4();
      const omega = greatArcBetween(tangent, a, b);
      expect(omega).toBeCloseTo(sign > 0 ? 0 : Math.PI, 12);
      expect(Math.hypot(...tangent)).toBeCloseTo(1, 12);
      expect(dot4(tangent, a)).toBeCloseTo(0, 12);
    }
  });
});

describe('projectGreatArc', () => {
  const radius = 2.5;
  const minimumW = scalarAtProjectedRadius(radius);

  it('keeps every point finite and inside the ball, cutting where the arc runs to −1', () => {
    // The circle 1 → i → −1 → −i projects to the X axis, through infinity at −1.
    const arc = projectGreatArc([0, 0, 0, 1], [1, 0, 0, 0], 0, 2 * Math.PI, radius);
    expect(arc.pieces).toHaveLength(2);
    expect(arc.cuts).toHaveLength(2);
    for (const piece of arc.pieces)
      for (let i = 0; i < piece.length; i += 3) {
        const r = Math.hypot(piece[i]!, piece[i + 1]!, piece[i + 2]!);
        expect(Number.isFinite(r)).toBe(true);
        expect(r).toBeLessThanOrEqual(radius + 1e-9);
        expect(Math.abs(piece[i + 1]!) + Math.abs(piece[i + 2]!)).toBeLessThan(1e-12);
      }
    for (const cut of arc.cuts) expect(Math.hypot(...cut)).toBeCloseTo(radius, 6);
    expect(arc.cuts.map((c) => Math.sign(c[0]))).toEqual([1, -1]);
  });

  it('is one uncut piece for a circle that stays near 1, matching the projection', () => {
    // The great circle of w = 0 (the 180° turns about axes in the XY plane) is the unit circle.
    const arc = projectGreatArc([1, 0, 0, 0], [0, 1, 0, 0], 0, Math.PI / 2, radius);
    expect(arc.pieces).toHaveLength(1);
    expect(arc.cuts).toHaveLength(0);
    const piece = arc.pieces[0]!;
    const end = stereographicProjection(v3(), [0, 1, 0, 0]);
    expectClose(piece.slice(-3), end, 1e-12);
    for (let i = 0; i < piece.length; i += 3)
      expect(Math.hypot(piece[i]!, piece[i + 1]!, piece[i + 2]!)).toBeCloseTo(1, 12);
  });

  it('finds the boundary crossing by bisection to w = (1 − R²)/(1 + R²)', () => {
    const q = quatFromAxisAngle(q4(), axis, deg(100));
    const tangent = tangentAlongAxis(q4(), q, [1, 0, 0]);
    const arc = projectGreatArc(q, tangent, 0, 2 * Math.PI, radius);
    expect(arc.cuts.length).toBeGreaterThan(0);
    expect(minimumW).toBeCloseTo(-0.724, 3);
    for (const cut of arc.cuts) expect(Math.hypot(...cut)).toBeCloseTo(radius, 6);
  });

  it('draws nothing for an arc wholly beyond the ball', () => {
    const nearMinusOne = quatFromAxisAngle(q4(), [0, 0, 1], deg(350));
    const tangent = tangentAlongAxis(q4(), nearMinusOne, [1, 0, 0]);
    const arc = projectGreatArc(nearMinusOne, tangent, 0, deg(5), radius);
    expect(arc.pieces).toHaveLength(0);
  });
});

describe('clipToBall', () => {
  it('pulls far points to the surface and reports their true distance', () => {
    const out = v3();
    expect(clipToBall(out, [0, 30, 40], 2)).toBe(50);
    expectClose(out, [0, 1.2, 1.6]);
    expect(clipToBall(out, [0.1, 0, 0], 2)).toBeCloseTo(0.1, 15);
    expectClose(out, [0.1, 0, 0]);
  });

  it('handles the projection of −1 itself (huge but finite)', () => {
    const far = stereographicProjection(v3(), [0, 0, 0, -1]);
    const out = v3();
    expect(Number.isFinite(clipToBall(out, far, 3))).toBe(true);
    expectClose(out, [3, 0, 0]);
  });
});
