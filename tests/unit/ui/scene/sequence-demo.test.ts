import { describe, expect, it } from 'vitest';
import type { AxisIndex } from '../../../../src/math';
import { currentTurn, turnCue } from '../../../../src/ui/scene/sequence-demo';

const turn = (axis: AxisIndex, degrees: number) => ({
  axis,
  angleInRadians: (degrees * Math.PI) / 180,
});

describe('currentTurn', () => {
  const steps = [turn(0, 90), turn(1, 90)];

  it('is the turn under way, or the next one at a whole step, and none at the end', () => {
    expect(currentTurn(steps, 0)).toBe(0);
    expect(currentTurn(steps, 0.5)).toBe(0);
    expect(currentTurn(steps, 1)).toBe(1);
    expect(currentTurn(steps, 1.999)).toBe(1);
    expect(currentTurn(steps, 2)).toBeNull();
    expect(currentTurn([], 0)).toBeNull();
  });
});

describe('turnCue', () => {
  it('names the world axis in the world reading and the moved body axis in the body reading', () => {
    const steps = [turn(0, 90), turn(1, -45)];
    const world = turnCue(steps, 'world', 1.5);
    expect(world?.label).toBe('y');
    expect(Array.from(world?.direction ?? [])).toEqual([0, 1, 0]);
    expect(world?.sense).toBe(-1);
    const body = turnCue(steps, 'body', 1.5);
    expect(body?.label).toBe('y′');
    // After Rx(90°) the body's y lies along the world's z.
    const [x = NaN, y = NaN, z = NaN] = Array.from(body?.direction ?? []);
    expect([x, y, z].map((c) => Math.round(c * 1e12) / 1e12 + 0)).toEqual([0, 0, 1]);
    expect(turnCue(steps, 'body', 2)).toBeNull();
  });
});
