import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { hamilton, quatFromAxisAngle } from '../../../../src/math';
import { compareOrders } from '../../../../src/slides/quaternion-rotation/commute';
import { RUNS, unitQuat } from '../../math/helpers';

const deg = (d: number) => (d * Math.PI) / 180;
const turn = (axis: [number, number, number], degrees: number) => {
  const n = Math.hypot(...axis);
  return quatFromAxisAngle(
    new Float64Array(4),
    axis.map((c) => c / n),
    deg(degrees),
  );
};
const X: [number, number, number] = [1, 0, 0];
/** Random unit quaternions, and turns by multiples of 90° about a few axes: all three cases. */
const quaternions = fc.oneof(
  unitQuat(),
  fc
    .tuple(
      fc.constantFrom<[number, number, number]>(
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, -1],
        [1, 1, 0],
        [-1, 1, 0],
      ),
      fc.integer({ min: -4, max: 4 }),
    )
    .map(([axis, quarters]) => turn(axis, 90 * quarters)),
);
const Y: [number, number, number] = [0, 1, 0];

describe('compareOrders: q₁q₂ against q₂q₁', () => {
  it('half turns about x and y: opposite quaternions (k and −k), the same rotation', () => {
    const q1 = turn(X, 180),
      q2 = turn(Y, 180);
    expect(compareOrders(q1, q2)).toEqual({
      kind: 'opposite',
      reason: 'perpendicular-half-turns',
    });
    // The case the slide got wrong: the rotations agree, the quaternions do not.
    const q12 = hamilton(new Float64Array(4), q1, q2);
    const q21 = hamilton(new Float64Array(4), q2, q1);
    expect(q12[2]).toBeCloseTo(1, 12);
    expect(q21[2]).toBeCloseTo(-1, 12);
  });

  it('half turns about any two perpendicular axes, either sign of angle', () => {
    expect(compareOrders(turn([1, 2, 2], 180), turn([2, 1, -2], -180)).kind).toBe('opposite');
  });

  it('the same axis, or opposite axes: equal quaternions', () => {
    expect(compareOrders(turn(X, 30), turn(X, 250))).toEqual({
      kind: 'equal',
      reason: 'same-axis',
    });
    expect(compareOrders(turn([1, 1, 0], 180), turn([-1, -1, 0], 180))).toEqual({
      kind: 'equal',
      reason: 'same-axis',
    });
  });

  it('a null turn (0° or 360°, q = ±1) commutes with anything', () => {
    for (const degrees of [0, 360, -360]) {
      expect(compareOrders(turn(X, degrees), turn(Y, 75))).toEqual({
        kind: 'equal',
        reason: 'null-turn',
      });
      expect(compareOrders(turn(Y, 75), turn(X, degrees))).toEqual({
        kind: 'equal',
        reason: 'null-turn',
      });
    }
  });

  it('different rotations otherwise: 90° about x and y, or half turns about axes 60° apart', () => {
    expect(compareOrders(turn(X, 90), turn(Y, 90))).toEqual({ kind: 'different' });
    expect(compareOrders(turn(X, 180), turn([1, Math.sqrt(3), 0], 180))).toEqual({
      kind: 'different',
    });
    // One half turn is not enough: both must be.
    expect(compareOrders(turn(X, 180), turn(Y, 90))).toEqual({ kind: 'different' });
  });

  it('agrees with the products themselves for any pair of unit quaternions', () => {
    const q12 = new Float64Array(4),
      q21 = new Float64Array(4);
    const eps = 1e-9;
    fc.assert(
      fc.property(quaternions, quaternions, (q1, q2) => {
        hamilton(q12, q1, q2);
        hamilton(q21, q2, q1);
        // |q₁q₂ − q₂q₁| = 2 |v₁ × v₂| and |q₁q₂ + q₂q₁| = 2 |⟨s₁s₂ − v₁·v₂, s₁v₂ + s₂v₁⟩|.
        const apart = Math.hypot(...q12.map((c, i) => c - (q21[i] as number)));
        const opposite = Math.hypot(...q12.map((c, i) => c + (q21[i] as number)));
        // Off the very edge of the tolerance, where rounding may go either way.
        fc.pre(Math.abs(apart - 2 * eps) > 1e-12 && Math.abs(opposite - 2 * eps) > 1e-12);
        const { kind } = compareOrders(q1, q2, eps);
        expect(kind === 'equal').toBe(apart < 2 * eps);
        expect(kind === 'opposite').toBe(opposite < 2 * eps);
      }),
      RUNS,
    );
  });
});
