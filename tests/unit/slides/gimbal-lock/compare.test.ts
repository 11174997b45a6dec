import { describe, expect, it } from 'vitest';
import { AXIS_ORDERS, isProperEuler, lockAngle } from '../../../../src/math';
import { compareNudges } from '../../../../src/slides/gimbal-lock/compare';

const deg = (d: number) => (d * Math.PI) / 180;
const NUDGE = deg(20);

/** Every lock the demo can reach: β = ±90° for Tait–Bryan, 0 and ±180° for proper Euler. */
const lockBetas = (proper: boolean) => (proper ? [0, 180, -180] : [90, -90]).map(deg);

describe('compareNudges', () => {
  describe.each(AXIS_ORDERS)('%s', (order) => {
    for (const beta of lockBetas(isProperEuler(order))) {
      it(`at the lock β = ${Math.round((beta * 180) / Math.PI)}° turning α or γ gives the same pose`, () => {
        for (const [alpha, gamma] of [
          [30, 20],
          [-150, 75],
          [0, 0],
          [170, -170],
        ] as const) {
          const angles = [deg(alpha), beta, deg(gamma)] as const;
          expect(lockAngle(angles, order)).toBeLessThan(1e-9);
          const result = compareNudges({ gammaNudge: 0, apart: 1 }, angles, order, NUDGE);
          expect(Math.abs(result.gammaNudge)).toBeCloseTo(NUDGE, 12);
          expect(result.apart).toBeLessThan(1e-6);
        }
      });
    }
  });

  it('turns γ the other way exactly where α − γ counts (X-Y-Z at −90°, Z-X-Z at 180°)', () => {
    const result = { gammaNudge: 0, apart: 0 };
    expect(compareNudges(result, [0, deg(90), 0], 'XYZ', NUDGE).gammaNudge).toBe(NUDGE);
    expect(compareNudges(result, [0, deg(-90), 0], 'XYZ', NUDGE).gammaNudge).toBe(-NUDGE);
    expect(compareNudges(result, [0, 0, 0], 'ZXZ', NUDGE).gammaNudge).toBe(NUDGE);
    expect(compareNudges(result, [0, deg(180), 0], 'ZXZ', NUDGE).gammaNudge).toBe(-NUDGE);
  });

  it('away from the lock the two poses differ', () => {
    const result = compareNudges({ gammaNudge: 0, apart: 0 }, [0, deg(60), 0], 'XYZ', NUDGE);
    expect(result.apart).toBeGreaterThan(deg(5));
  });
});
