import { describe, expect, it } from 'vitest';
import {
  axisAngleByAcos,
  axisAngleByAtan2,
  quatFromAxisAngleIn,
  relativeError,
} from '../../../../src/slides/quaternion-to-axis-angle/recover';

const AXIS = [0.48, 0.6, 0.64] as const;

describe('axis and angle back from a quaternion (erratum 5)', () => {
  it('both formulas agree at ordinary angles', () => {
    for (const theta of [0.3, 1, 2, 3]) {
      const q = quatFromAxisAngleIn(AXIS, theta, 'float64');
      for (const found of [axisAngleByAcos(q, 'float64'), axisAngleByAtan2(q, 'float64')]) {
        expect(relativeError(found.theta ?? NaN, theta)).toBeLessThan(1e-14);
        found.axis?.forEach((c, i) => expect(c).toBeCloseTo(AXIS[i] as number, 13));
      }
    }
  });

  it('acos loses about half the digits at θ = 10⁻⁴, atan2 none', () => {
    const q = quatFromAxisAngleIn(AXIS, 1e-4, 'float64');
    const acos = relativeError(axisAngleByAcos(q, 'float64').theta ?? NaN, 1e-4);
    const atan = relativeError(axisAngleByAtan2(q, 'float64').theta ?? NaN, 1e-4);
    expect(acos).toBeGreaterThan(1e-10);
    expect(atan).toBeLessThan(1e-15);
  });

  it('below 10⁻⁸ cos(θ/2) rounds to 1: acos gives θ = 0 and an axis v/0, with v ≠ 0; atan2 is exact', () => {
    const q = quatFromAxisAngleIn(AXIS, 1e-9, 'float64');
    expect(q[3]).toBe(1);
    // The vector part still holds sin(θ/2) ≈ θ/2: the division is v/0, not 0/0.
    expect(Math.hypot(q[0] as number, q[1] as number, q[2] as number)).toBeCloseTo(5e-10, 24);
    expect(axisAngleByAcos(q, 'float64')).toEqual({
      theta: 0,
      axis: null,
      reason: 'vector-over-zero',
    });
    const robust = axisAngleByAtan2(q, 'float64');
    expect(relativeError(robust.theta ?? NaN, 1e-9)).toBeLessThan(1e-15);
    robust.axis?.forEach((c, i) => expect(c).toBeCloseTo(AXIS[i] as number, 12));
  });

  it('in single precision acos already fails at θ = 10⁻³, atan2 keeps float32 precision', () => {
    const q = quatFromAxisAngleIn(AXIS, 1e-3, 'float32');
    expect(relativeError(axisAngleByAcos(q, 'float32').theta ?? NaN, 1e-3)).toBeGreaterThan(1e-2);
    expect(relativeError(axisAngleByAtan2(q, 'float32').theta ?? NaN, 1e-3)).toBeLessThan(1e-6);
  });

  it('q0 rounded above 1 is outside acos’s domain; atan2 does not mind', () => {
    const q = [1e-9, 0, 0, 1 + Number.EPSILON];
    expect(axisAngleByAcos(q, 'float64')).toEqual({
      theta: null,
      axis: null,
      reason: 'acos-domain',
    });
    expect(axisAngleByAtan2(q, 'float64').theta).toBeCloseTo(2e-9, 20);
  });

  it('the identity has any axis for atan2, and none for acos: only there is it 0/0', () => {
    expect(axisAngleByAtan2([0, 0, 0, 1], 'float64')).toEqual({ theta: 0, axis: [1, 0, 0] });
    expect(axisAngleByAcos([0, 0, 0, 1], 'float64')).toEqual({
      theta: 0,
      axis: null,
      reason: 'zero-over-zero',
    });
  });

  it('in single precision q0 already rounds to 1 at θ = 10⁻⁴: v/0 again, not 0/0', () => {
    const q = quatFromAxisAngleIn(AXIS, 1e-4, 'float32');
    expect(q[3]).toBe(1);
    expect(axisAngleByAcos(q, 'float32').reason).toBe('vector-over-zero');
  });
});
