import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { AxisIndex, ElementaryRotation } from '../../../../src/math';
import {
  decodeSequence,
  encodeSequence,
  rotationSequence,
  type Sequence,
} from '../../../../src/ui/demo/sequence-state';
import { defineState } from '../../../../src/ui/demo/url-state';

const deg = (d: number) => (d * Math.PI) / 180;
const turn = (axis: AxisIndex, degrees: number): ElementaryRotation => ({
  axis,
  angleInRadians: deg(degrees),
});
const degreesOf = (steps: Sequence) =>
  steps.map((s) => [s.axis, Math.round(((s.angleInRadians * 180) / Math.PI) * 1e4) / 1e4]);

describe('encodeSequence / decodeSequence', () => {
  it('writes axis letters and degrees, I for no turns', () => {
    expect(encodeSequence([turn(0, 180), turn(1, -45.5)])).toBe('x180,y-45.5');
    expect(encodeSequence([])).toBe('I');
    expect(encodeSequence([turn(2, -0)])).toBe('z0');
    expect(encodeSequence([turn(2, 1 / 3)])).toBe('z0.3333');
  });

  it('reads what it writes, to 4 decimals of a degree', () => {
    const step = fc.record({
      axis: fc.constantFrom<AxisIndex>(0, 1, 2),
      angleInRadians: fc.double({ min: -deg(360), max: deg(360), noNaN: true }),
    });
    fc.assert(
      fc.property(fc.array(step, { maxLength: 3 }), (steps) => {
        const read = decodeSequence(encodeSequence(steps), 3, 360);
        expect(read.ok).toBe(true);
        if (!read.ok) return;
        expect(read.steps.map((s) => s.axis)).toEqual(steps.map((s) => s.axis));
        read.steps.forEach((s, i) => {
          expect(Math.abs(s.angleInRadians - (steps[i]?.angleInRadians ?? 0))).toBeLessThan(
            deg(0.00006),
          );
        });
      }),
    );
  });

  it('accepts upper case, spaces and an empty value', () => {
    const read = decodeSequence(' X90 , y -30 ', 3, 360);
    expect(read.ok && degreesOf(read.steps)).toEqual([
      [0, 90],
      [1, -30],
    ]);
    expect(decodeSequence('', 3, 360)).toEqual({ ok: true, steps: [], clamped: false });
    expect(decodeSequence('i', 3, 360)).toEqual({ ok: true, steps: [], clamped: false });
  });

  it('refuses other axes, missing angles, too many turns, NaN and Infinity', () => {
    for (const raw of ['w90', 'x', '90', 'x90,,y1', 'xNaN', 'x1e999', 'x1,y2,z3,x4', 'x0x10'])
      expect(decodeSequence(raw, 3, 360).ok, raw).toBe(false);
  });

  it('clamps angles beyond the limit and says so', () => {
    const read = decodeSequence('x720,y-1000', 3, 360);
    expect(read.ok && read.clamped).toBe(true);
    expect(read.ok && degreesOf(read.steps)).toEqual([
      [0, 360],
      [1, -360],
    ]);
  });
});

describe('rotationSequence in a state', () => {
  const state = defineState({
    A: rotationSequence({ default: [turn(0, 180), turn(1, 180)], maxSteps: 3, maxDegrees: 360 }),
  });

  it('leaves the default out of the address and writes anything else', () => {
    expect(state.serialize({ A: [turn(0, 180), turn(1, 180)] })).toBe('');
    expect(state.serialize({ A: [turn(2, 90)] })).toBe('A=z90');
    expect(state.serialize({ A: [] })).toBe('A=I');
  });

  it('reports a bad value with a notice in both languages and keeps the default', () => {
    const { values, notices } = state.parse('?A=q90');
    expect(degreesOf(values.A)).toEqual([
      [0, 180],
      [1, 180],
    ]);
    expect(notices).toHaveLength(1);
    expect(notices[0]?.kind).toBe('invalid');
    expect(notices[0]?.message.pt).toContain('"q90"');
    expect(notices[0]?.message.en).toContain('x180,y180');
  });

  it('reports a clamp', () => {
    const { values, notices } = state.parse('?A=z400');
    expect(degreesOf(values.A)).toEqual([[2, 360]]);
    expect(notices[0]?.kind).toBe('clamped');
  });

  it('refuses a default that is not a sequence', () => {
    expect(() =>
      rotationSequence({ default: [turn(0, 1), turn(0, 1)], maxSteps: 1, maxDegrees: 360 }),
    ).toThrow(RangeError);
  });
});
